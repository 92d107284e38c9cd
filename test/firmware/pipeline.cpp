// The pipeline firmware: MPU6050Gravity on bare metal, printing the output
// contract over UART0 at 115200 baud. `make demo` runs it in the simulator;
// `make upload` flashes it to a UNO.
//
// Output: comment lines start with '#'; then a CSV header and one row per
// 10 samples (50 rows a second at the default 500 Hz):
//   t_ms,roll,pitch,yaw,alpha,beta,mu,x_sum,y_sum,z_sum,lin_x,lin_y,lin_z,
//   vel_x,vel_y,vel_z,pos_x,pos_y,pos_z,flags,samples,dropped,errors
// angles in centi-degrees, accelerations in mg, velocity mm/s, position mm,
// flags the MG_* bits of pipeline.h (decimal). Each processed sample also
// writes 1 to GPIOR0 (a marker for `build/mpusim --markers`).
#include <avr/interrupt.h>
#include <avr/sleep.h>
#include <util/delay.h>

#include "MPU6050Gravity.h"
#include "fw_support.h"

#ifndef PIPELINE_MODE
#define PIPELINE_MODE GcMode::Exact
#endif
// Accelerometer rejection threshold in mg (0: off); default: the library's.
#ifndef PIPELINE_DECIMATE
#define PIPELINE_DECIMATE 10
#endif

static MPU6050Gravity imu;

static void field(int32_t v)
{
    fw_put_i32(v);
    fw_putc(',');
}

static void printRow(const MotionResult &r)
{
    field((int32_t)r.t_ms);
    field(r.roll_cdeg);
    field(r.pitch_cdeg);
    field(r.yaw_cdeg);
    field(r.alpha_cdeg);
    field(r.beta_cdeg);
    field(r.mu_cdeg);
    field(r.xSum_mg);
    field(r.ySum_mg);
    field(r.zSum_mg);
    field(r.linX_mg);
    field(r.linY_mg);
    field(r.linZ_mg);
    field(r.velX_mm_s);
    field(r.velY_mm_s);
    field(r.velZ_mm_s);
    field(r.posX_mm);
    field(r.posY_mm);
    field(r.posZ_mm);
    field(r.flags);
    field((int32_t)imu.processedSamples());
    field((int32_t)imu.droppedSamples());
    fw_put_u32(imu.errorCount());
    fw_newline();
}

int main(void)
{
    fw_uart_begin(115200);
    fw_uart_buffered(true);
    sei();

    PipelineConfig cfg;
    cfg.mode = PIPELINE_MODE;
#ifdef PIPELINE_REJECT_MG
    cfg.estimator.rejectThreshold_mg = PIPELINE_REJECT_MG;
#endif
    fw_puts_P(PSTR("# MPU6050Gravity pipeline, mode "));
    fw_puts_P(cfg.mode == GcMode::Paper ? PSTR("paper\n") : PSTR("exact\n"));
    MpuStatus st;
    while ((st = imu.begin(cfg)) != MpuStatus::Ok) {
        fw_puts_P(PSTR("# begin failed: "));
        fw_puts_P(mpuStatusName(st));
        fw_newline();
        _delay_ms(100);
    }
    fw_puts_P(PSTR("t_ms,roll,pitch,yaw,alpha,beta,mu,x_sum,y_sum,z_sum,lin_x,lin_y,lin_z,"
                   "vel_x,vel_y,vel_z,pos_x,pos_y,pos_z,flags,samples,dropped,errors\n"));
    uint8_t n = 0;
    set_sleep_mode(SLEEP_MODE_IDLE);
    for (;;) {
        if (imu.update()) {
            // GPIOR0 marks each processed sample (build/mpusim --markers):
            // the tests take the simulated time of every sample from it.
            fw_mark(1);
            if (++n >= PIPELINE_DECIMATE) {
                n = 0;
                printRow(imu.result());
            }
        } else {
            // Nothing to do until the next interrupt (data-ready, TWI, UART).
            sleep_mode();
        }
    }
}
