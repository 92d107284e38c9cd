// FIFO at the register level.
//  1. accel + gyro (12 bytes a sample) at 1 kHz: count after a 50 ms window
//     " case=1 frame=12 ticks=T count=C"; then the first frame, decoded in
//     register order: " f_ax= f_ay= f_az= f_gx= f_gy= f_gz="
//  2. accel + temp + gyro (14 bytes) at 200 Hz over 200 ms: " case=2 ..."
//  3. overflow: accel + gyro at 1 kHz, no overflow after 40 ms
//     (" case=3 early_count= early_oflow="), then 150 ms more:
//     " late_count= late_oflow= again_oflow="; then FIFO_RESET:
//     " reset_count="
// Timer1 at 16 us per tick times the windows.
#include <avr/interrupt.h>

#include "drv_check.h"
#include "fw_support.h"
#include "mpu6050gravity/mpu6050.h"

static MPU6050Device imu;

// Wait until TCNT1 >= ticks (Timer1 counts by hardware; the guard bounds it).
static void waitTicks(uint16_t ticks)
{
    for (uint32_t g = 0; TCNT1 < ticks && g < 4000000UL; ++g) {
    }
}

static int16_t be16(const uint8_t *b) { return (int16_t)((uint16_t)(b[0] << 8) | b[1]); }

static void windowCount(uint8_t caseNo, uint8_t sources, uint16_t ticks)
{
    drv_ok(imu.fifoBegin(sources), "fifoBegin");
    TCNT1 = 0;
    waitTicks(ticks);
    uint16_t count = 0;
    drv_ok(imu.readFifoCount(count), "count");
    const uint16_t t = TCNT1;
    fw_kv("case", caseNo);
    fw_kv("frame", imu.fifoFrameSize());
    fw_kv("ticks", t);
    fw_kv("count", count);
    fw_newline();
}

int main()
{
    fw_uart_begin(1000000);
    sei();
    TCCR1A = 0;
    TCCR1B = _BV(CS12);   // 16 us per tick
    Mpu6050Config c;
    c.dlpf = 1;
    c.sampleRateDivider = 0;   // 1 kHz
    drv_ok(imu.begin(c), "begin");

    windowCount(1, MPU6050_FIFO_ACCEL | MPU6050_FIFO_GYRO, 3125);   // 50 ms
    uint8_t f[14];
    drv_ok(imu.readFifo(f, 12), "read");
    fw_kv("f_ax", be16(f));
    fw_kv("f_ay", be16(f + 2));
    fw_kv("f_az", be16(f + 4));
    fw_kv("f_gx", be16(f + 6));
    fw_kv("f_gy", be16(f + 8));
    fw_kv("f_gz", be16(f + 10));
    fw_newline();

    drv_ok(imu.setSampleRateDivider(4), "div");   // 200 Hz
    windowCount(2, MPU6050_FIFO_ACCEL | MPU6050_FIFO_TEMP | MPU6050_FIFO_GYRO, 12500);   // 200 ms
    drv_ok(imu.readFifo(f, 14), "read2");
    fw_kv("f_az", be16(f + 4));
    fw_kv("f_temp", be16(f + 6));
    fw_kv("f_gz", be16(f + 12));
    fw_newline();

    drv_ok(imu.setSampleRateDivider(0), "div0");
    drv_ok(imu.fifoBegin(MPU6050_FIFO_ACCEL | MPU6050_FIFO_GYRO), "fifoBegin3");
    TCNT1 = 0;
    waitTicks(2500);   // 40 ms: about 480 bytes
    uint16_t count = 0;
    bool oflow = true;
    drv_ok(imu.readFifoCount(count), "count3");
    drv_ok(imu.readFifoOverflow(oflow), "oflow3");
    fw_kv("case", 3);
    fw_kv("early_count", count);
    fw_kv("early_oflow", oflow);
    TCNT1 = 0;
    waitTicks(9375);   // 150 ms more: 1024 bytes are full after about 85 ms
    drv_ok(imu.readFifoCount(count), "count4");
    drv_ok(imu.readFifoOverflow(oflow), "oflow4");
    fw_kv("late_count", count);
    fw_kv("late_oflow", oflow);
    drv_ok(imu.readFifoOverflow(oflow), "oflow5");   // INT_STATUS was cleared by the read
    fw_kv("again_oflow", oflow);
    drv_ok(imu.fifoReset(), "reset");
    drv_ok(imu.readFifoCount(count), "count5");
    fw_kv("reset_count", count);
    fw_newline();
    fw_puts("done=1");
    fw_newline();
    fw_stop();
}
