// Load firmware: MPU6050Gravity at 1 kHz (SMPLRT_DIV 0, DLPF 1..6) on bare
// metal, a CSV row every 20 results (50 Hz) over UART0 at 1 Mbaud, idle sleep
// between interrupts. test/load/ runs it with `build/mpusim --load` and
// checks that every sample the sensor made after begin() was processed.
//
// Build-time settings (mk/load.mk builds the variants):
//   LOAD_DLPF         CONFIG.DLPF_CFG, 1..6 (1 kHz gyro output rate, RM 4.3) [1]
//   LOAD_FIFO         1: PipelineConfig::useFifo [0]
//   LOAD_BLOCK_MS     the loop blocks (busy wait, interrupts on) this long ... [0: never]
//   LOAD_BLOCK_EVERY_MS  ... once every this many ms of the clock [1000]
//   LOAD_RUN_MS       run length after begin(), ms of the clock [60000]
//
// Output: '#' comment lines, the CSV header of test/firmware/pipeline.cpp,
// rows, then at the end (after the sensor was put to sleep, so it makes no
// more samples, and the last ones were drained):
//   # end drdy=N processed=N dropped=N errors=N stale=N
// drdy: data-ready pulses since begin() enabled them (the sensor's samples
// after that instant); processed, dropped: processedSamples(),
// droppedSamples(). A final row follows it.
// Markers (GPIOR0, `mpusim --markers`): 4 right after begin() returned,
// 1 after each sample taken, 3 before each row, 5 when the sensor sleeps,
// 6 before the end line.
#include <avr/interrupt.h>
#include <avr/sleep.h>
#include <util/delay.h>

#include "MPU6050Gravity.h"
#include "fw_support.h"

#ifndef LOAD_DLPF
#define LOAD_DLPF 1
#endif
#ifndef LOAD_FIFO
#define LOAD_FIFO 0
#endif
#ifndef LOAD_BLOCK_MS
#define LOAD_BLOCK_MS 0
#endif
#ifndef LOAD_BLOCK_EVERY_MS
#define LOAD_BLOCK_EVERY_MS 1000
#endif
#ifndef LOAD_RUN_MS
#define LOAD_RUN_MS 60000
#endif
// 1 kHz / 20 = 50 rows a second.
#ifndef LOAD_DECIMATE
#define LOAD_DECIMATE 20
#endif

static MPU6050Gravity imu;

static volatile uint32_t clockMs;

ISR(TIMER1_COMPA_vect) { clockMs = clockMs + 1; }

// The pipeline's clock: Timer1 CTC at 1 ms, TCNT1 counts 0.5 us (clk/8,
// ATmega328P 15.11.2); a compare flag not yet serviced adds its millisecond.
extern "C" unsigned long micros(void)
{
    const uint8_t sreg = SREG;
    cli();
    uint32_t ms = clockMs;
    const uint16_t t = TCNT1;
    if ((TIFR1 & _BV(OCF1A)) && t < 1000u) ++ms;
    SREG = sreg;
    return ms * 1000u + (t >> 1);
}

static uint32_t millisNow()
{
    const uint8_t sreg = SREG;
    cli();
    const uint32_t ms = clockMs;
    SREG = sreg;
    return ms;
}

static void clockBegin()
{
    TCCR1A = 0;
    TCCR1B = _BV(WGM12) | _BV(CS11);
    OCR1A = 1999;
    TCNT1 = 0;
    TIFR1 = _BV(OCF1A);
    TIMSK1 = _BV(OCIE1A);
}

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
    field(imu.errorCount());
    const PipelineFaults &f = imu.faults();
    field(f.lost);
    field(f.recoveries);
    field(f.resets);
    field(f.badId);
    field(f.freezes);
    field(f.repeats);
    field(f.outliers);
    field(f.noInt);
    field(f.polled);
    field(f.stale);
    fw_put_u32(f.timeouts);
    fw_newline();
}

// One update(); prints a row every LOAD_DECIMATE results. true: a result.
static bool step(uint8_t &n)
{
    const uint32_t before = imu.processedSamples();
    if (!imu.update()) return false;
    if (imu.processedSamples() != before) fw_mark(1);
    if (++n >= LOAD_DECIMATE) {
        n = 0;
        fw_mark(3);
        printRow(imu.result());
    }
    return true;
}

int main(void)
{
    fw_uart_begin(1000000);
    fw_uart_buffered(true);
    clockBegin();
    sei();

    PipelineConfig cfg;
    cfg.sensor.dlpf = LOAD_DLPF;
    cfg.sensor.sampleRateDivider = 0;
#if LOAD_FIFO
    cfg.useFifo = true;
#endif
    fw_puts_P(PSTR("# MPU6050Gravity load: 1 kHz"));
    fw_kv(" dlpf", LOAD_DLPF);
    fw_kv(" fifo", LOAD_FIFO);
    fw_kv(" block_ms", LOAD_BLOCK_MS);
    fw_kv(" every_ms", LOAD_BLOCK_EVERY_MS);
    fw_newline();
    const MpuStatus st = imu.begin(cfg);
    fw_mark(4);
    if (st != MpuStatus::Ok) {
        fw_puts_P(PSTR("# begin failed: "));
        fw_puts_P(mpuStatusName(st));
        fw_newline();
        while (fw_uart_pending()) {
        }
        fw_stop();
    }
    fw_puts_P(PSTR("t_ms,roll,pitch,yaw,alpha,beta,mu,x_sum,y_sum,z_sum,lin_x,lin_y,lin_z,"
                   "vel_x,vel_y,vel_z,pos_x,pos_y,pos_z,flags,samples,dropped,errors,"
                   "lost,recoveries,resets,badid,freezes,repeats,outliers,noint,polled,stale,timeouts\n"));
    const uint32_t start = millisNow();
    uint32_t nextBlock = start + LOAD_BLOCK_EVERY_MS;
    uint8_t n = 0;
    set_sleep_mode(SLEEP_MODE_IDLE);
    for (;;) {
        const uint32_t now = millisNow();
        if (now - start >= LOAD_RUN_MS) break;
#if LOAD_BLOCK_MS
        if ((int32_t)(now - nextBlock) >= 0) {
            nextBlock += LOAD_BLOCK_EVERY_MS;
            // The sketch is busy: nothing calls update() meanwhile.
            _delay_ms(LOAD_BLOCK_MS);
        }
#else
        (void)nextBlock;
#endif
        if (!step(n)) sleep_mode();
    }
    // End: right after a sample (most of a period before the next pulse),
    // put the sensor to sleep (PWR_MGMT_1.SLEEP, RM 4.28: no more samples),
    // then take what is still queued.
    const uint32_t last = imu.processedSamples();
    while (imu.processedSamples() == last) {
        if (!step(n)) sleep_mode();
    }
    const MpuStatus ss = imu.device().setSleep(true);
    fw_mark(5);
    // 2 ms: the last burst or FIFO frames, and less than the 3 periods after
    // which the fault rules would start probing the sleeping part.
    const uint32_t stopAt = millisNow() + 2;
    while ((int32_t)(millisNow() - stopAt) < 0) {
        if (!step(n)) sleep_mode();
    }
    fw_mark(6);
    if (ss != MpuStatus::Ok) {
        fw_puts_P(PSTR("# sleep failed: "));
        fw_puts_P(mpuStatusName(ss));
        fw_newline();
    }
    fw_puts_P(PSTR("# end"));
    fw_kv(" drdy", imu.device().dataReadyCount());
    fw_kv(" processed", (int32_t)imu.processedSamples());
    fw_kv(" dropped", (int32_t)imu.droppedSamples());
    fw_kv(" errors", imu.errorCount());
    fw_kv(" stale", imu.faults().stale);
    fw_newline();
    printRow(imu.result());
    while (fw_uart_pending()) {
    }
    fw_stop();
}
