// Load firmware: MPU6050Gravity at 1 kHz (SMPLRT_DIV 0, DLPF 1..6) on bare
// metal, a CSV row every 20 results (50 Hz) over UART0 at 1 Mbaud, idle sleep
// between interrupts. test/load/ runs it with `build/mpusim --load` and
// checks that every sample the sensor made after begin() was processed.
//
// Build-time settings (mk/load.mk builds the variants):
//   LOAD_DLPF         CONFIG.DLPF_CFG, 1..6 (1 kHz gyro output rate, RM 4.3) [1]
//   LOAD_DIVIDER      SMPLRT_DIV: 1 kHz / (1 + divider) (RM 4.2) [0]
//   LOAD_BUS_100K     1: Mpu6050Config::busClock = Standard100kHz [0: 400 kHz]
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
#include "pipeline_io.h"

#ifndef LOAD_DLPF
#define LOAD_DLPF 1
#endif
#ifndef LOAD_DIVIDER
#define LOAD_DIVIDER 0
#endif
#ifndef LOAD_BUS_100K
#define LOAD_BUS_100K 0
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

// One update(); prints a row every LOAD_DECIMATE results. true: a result.
static bool step(uint8_t &n)
{
    const uint32_t before = imu.processedSamples();
    if (!imu.update()) return false;
    if (imu.processedSamples() != before) fw_mark(1);
    if (++n >= LOAD_DECIMATE) {
        n = 0;
        fw_mark(3);
        fw_print_row(imu.result(), imu);
    }
    return true;
}

// step(), or sleep until update() has work (sleepIdle() also sleeps
// through a read's own TWI interrupts).
static void stepOrSleep(uint8_t &n)
{
    if (!step(n)) imu.sleepIdle();
}

int main(void)
{
    fw_uart_begin(1000000);
    fw_uart_buffered(true);
    fw_clock_begin();
    sei();

    PipelineConfig cfg;
    cfg.sensor.dlpf = LOAD_DLPF;
    cfg.sensor.sampleRateDivider = LOAD_DIVIDER;
#if LOAD_BUS_100K
    cfg.sensor.busClock = TwiClock::Standard100kHz;
#endif
#if LOAD_FIFO
    cfg.useFifo = true;
#endif
    fw_puts_P(PSTR("# MPU6050Gravity load:"));
    fw_kv(" divider", LOAD_DIVIDER);
    fw_kv(" bus_100k", LOAD_BUS_100K);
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
    fw_print_header();
    const uint32_t start = fw_millis();
    uint32_t nextBlock = start + LOAD_BLOCK_EVERY_MS;
    uint8_t n = 0;
    for (;;) {
        const uint32_t now = fw_millis();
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
        stepOrSleep(n);
    }
    // End: right after a sample (most of a period before the next pulse),
    // put the sensor to sleep (PWR_MGMT_1.SLEEP, RM 4.28: no more samples),
    // then take what is still queued. The sample: one whose burst has just
    // started (readPending(): a pulse came), taken with no row to print: a
    // sample taken late (after a row's printing, 0.5 ms) put
    // the blocking PWR_MGMT_1 write on the bus as the next pulse came, and
    // that pulse's sample was not read (counted as dropped), once the
    // simulator timed the bus.
    // (FIFO mode: its reads start in update(), and the FIFO holds a sample
    // that comes meanwhile.)
#if !LOAD_FIFO
    do {
        stepOrSleep(n);
    } while (n != 0);   // a row just printed: the next 19 results print none
    while (imu.device().readPending()) {
        stepOrSleep(n);
    }
    const uint32_t waitFrom = fw_millis();
    while (!imu.device().readPending() && fw_millis() - waitFrom < 100) {
    }   // bounded: a run whose pulses stopped ends, and fails on its counts
#endif
    const uint32_t last = imu.processedSamples();
    while (imu.processedSamples() == last) {
        stepOrSleep(n);
    }
    const MpuStatus ss = imu.device().setSleep(true);
    fw_mark(5);
    // 2 ms: the last burst or FIFO frames, and less than the 3 periods after
    // which the fault rules would start probing the sleeping part.
    // sleepIdle(), not sleep_mode(): a read that ends between update() and
    // sleep_mode() leaves the loop asleep until the next 1 ms tick, which
    // 2 ms leave no room for (measured with sleep_mode(): a FIFO frame read
    // started after the window).
    const uint32_t stopAt = fw_millis() + 2;
    while ((int32_t)(fw_millis() - stopAt) < 0) {
        stepOrSleep(n);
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
    fw_print_row(imu.result(), imu);
    while (fw_uart_pending()) {
    }
    fw_stop();
}
