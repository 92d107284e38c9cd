// The pipeline firmware: MPU6050Gravity on bare metal, printing the output
// contract over UART0 (USART1 when built for the ATmega32U4) at 115200 baud. `make demo` runs it in the simulator;
// `make upload` flashes it to a UNO.
//
// Output: comment lines start with '#' (one says which axis the start-up
// calibration found up: "# calibration up=+Z", +X..-Z or none); then a CSV
// header and one row per
// 10 results (50 rows a second at the default 500 Hz):
//   t_ms,roll,pitch,yaw,alpha,beta,mu,x_sum,y_sum,z_sum,lin_x,lin_y,lin_z,
//   vel_x,vel_y,vel_z,pos_x,pos_y,pos_z,flags,samples,dropped,errors,
//   lost,recoveries,resets,badid,freezes,repeats,outliers,noint,polled,stale,timeouts
// angles in centi-degrees, accelerations in mg, velocity mm/s, position mm,
// flags the MG_* bits of pipeline.h (decimal), then the counters of
// MPU6050Gravity (processedSamples, droppedSamples, errorCount and the
// PipelineFaults fields). Markers for `build/mpusim --markers` (GPIOR0):
// 1 after each sample taken from the sensor (so the n-th 1 is the instant
// of sample n), 3 just before each row is printed.
//
// Timer1 ticks every millisecond (CTC, OCR1A): it is the pipeline's clock
// (micros() below, which the library uses when a program links one, as every
// Arduino sketch does) and it wakes the idle loop, so update() runs even
// when no data-ready interrupt comes. Built with -DPIPELINE_WATCHDOG the
// watchdog (reset mode, 2 s: begin() with its calibration takes about
// 1.2 s) is kicked from the main loop.
#include <avr/interrupt.h>
#include <avr/sleep.h>
#include <avr/wdt.h>
#include <util/delay.h>

#include "MPU6050Gravity.h"
#include "fw_support.h"
#include "pipeline_io.h"

// Build-time settings, for the variants that include this file:
//   PIPELINE_MODE       GcMode::Exact or GcMode::Paper [Exact]
//   PIPELINE_DECIMATE   results per CSV row [10: 50 rows a second at 500 Hz]
//   PIPELINE_DIVIDER    SMPLRT_DIV [the library's default]
//   PIPELINE_REJECT_MG  accelerometer rejection threshold, 0 = off [the library's]
//   PIPELINE_WATCHDOG   defined: the watchdog in reset mode
//   PIPELINE_FIFO       defined: FIFO mode (PipelineConfig::useFifo)
//   PIPELINE_STILL_DPS  PipelineConfig::calibrationStill_dps [the library's]
//   PIPELINE_BLOCK_MS   defined: the loop blocks for this long after each row
//                       (longer than the 4-sample queue: samples are lost)
//   PIPELINE_RESULT_ALWAYS defined: the loop also calls result() whenever
//                       update() returns false (a sketch printing on a timer)
//   PIPELINE_POKE       defined: the loop also calls imu.device().pollSample()
//                       (a sketch using the driver beside the pipeline: it
//                       takes the driver's pending error first)
#ifndef PIPELINE_MODE
#define PIPELINE_MODE GcMode::Exact
#endif
#ifndef PIPELINE_DECIMATE
#define PIPELINE_DECIMATE 10
#endif

static MPU6050Gravity imu;

int main(void)
{
    fw_uart_begin(115200);
    fw_uart_buffered(true);
#ifdef PIPELINE_WATCHDOG
    wdt_enable(WDTO_2S);
#else
    wdt_disable();
#endif
    fw_clock_begin();
    sei();

    PipelineConfig cfg;
    cfg.mode = PIPELINE_MODE;
#ifdef PIPELINE_DIVIDER
    cfg.sensor.sampleRateDivider = PIPELINE_DIVIDER;   // SMPLRT_DIV: 0 = 1 kHz at DLPF 1..6
#endif
#ifdef PIPELINE_REJECT_MG
    cfg.estimator.rejectThreshold_mg = PIPELINE_REJECT_MG;
#endif
#ifdef PIPELINE_FIFO
    cfg.useFifo = true;
#endif
#ifdef PIPELINE_STILL_DPS
    cfg.calibrationStill_dps = PIPELINE_STILL_DPS;
#endif
    fw_puts_P(PSTR("# MPU6050Gravity pipeline, mode "));
    fw_puts_P(cfg.mode == GcMode::Paper ? PSTR("paper\n") : PSTR("exact\n"));
    MpuStatus st;
    while ((st = imu.begin(cfg)) != MpuStatus::Ok) {
        fw_puts_P(PSTR("# begin failed: "));
        fw_puts_P(mpuStatusName(st));
        fw_newline();
        wdt_reset();
        _delay_ms(100);
    }
    // The axis begin()'s calibration found up (MPU6050Gravity::calibrationUp()).
    static const char kAxes[] PROGMEM = "+X\0-X\0+Y\0-Y\0+Z\0-Z\0auto\0none";
    const char *axis = kAxes;
    for (uint8_t i = static_cast<uint8_t>(imu.calibrationUp()); i > 0; --i) axis += strlen_P(axis) + 1;
    fw_puts_P(PSTR("# calibration up="));
    fw_puts_P(axis);
    fw_newline();
    fw_print_header();
    uint8_t n = 0;
    set_sleep_mode(SLEEP_MODE_IDLE);
    for (;;) {
        wdt_reset();
        // A burst is shifting and nothing is queued: nothing for update()
        // to do until the next interrupt (the burst's 19 TWI interrupts
        // would otherwise each wake the loop into a full update() call).
        if (imu.device().readPending() && imu.device().queuedSamples() == 0) {
            sleep_mode();
            continue;
        }
        const uint32_t before = imu.processedSamples();
#ifdef PIPELINE_POKE
        Mpu6050Raw poked;
        (void)imu.device().pollSample(poked);
#endif
        if (imu.update()) {
            // GPIOR0 marks each sample taken (build/mpusim --markers): the
            // tests take the simulated time of every sample from it.
            if (imu.processedSamples() != before) fw_mark(1);
            if (++n >= PIPELINE_DECIMATE) {
                n = 0;
                fw_mark(3);
                fw_print_row(imu.result(), imu);
#ifdef PIPELINE_BLOCK_MS
                _delay_ms(PIPELINE_BLOCK_MS);
#endif
            }
        } else {
#ifdef PIPELINE_RESULT_ALWAYS
            (void)imu.result();
#endif
            // Nothing to do until the next interrupt (data-ready, TWI, UART,
            // the 1 ms clock).
            sleep_mode();
        }
    }
}
