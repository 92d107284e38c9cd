// FIFO at the register level.
//  1. accel + gyro (12 bytes a sample) at 1 kHz: count after a 50 ms window
//     " case=1 frame=12 ticks=T count=C"; then the first frame, decoded in
//     register order: " f_ax= f_ay= f_az= f_gx= f_gy= f_gz="
//  2. accel + temp + gyro (14 bytes) at 200 Hz over 200 ms: " case=2 ..."
//  3. overflow: accel + gyro at 1 kHz, no overflow after 40 ms
//     (" case=3 early_count= early_oflow="), then 150 ms more:
//     " late_count= late_oflow= again_oflow="; then FIFO_RESET:
//     " reset_count="
//  4. the reads without waiting for the bus (startFifoCountRead,
//     startFifoRead, fifoReadResult): " case=4 notready= nullbuf= zerolen=
//     nothing= start= again= pending= result= acount= bcount= once=
//     fresult= f_ay= f_az= autoread=" (status names)
//  5. the part stops answering (the scenario's 'absent' fault from 1.5 s):
//     " case=5 waited= start= result= after=" (status names)
// Timer1 at 16 us per tick times the windows.
#include <avr/interrupt.h>

#include "drv_check.h"
#include "fw_support.h"
#include "mpu6050gravity/mpu6050.h"

static MPU6050Device imu;
MPU6050_DATA_READY_ISR(imu)   // enableDataReadyInterrupt() refuses a pin without a handler (NoHandler)

// Wait until TCNT1 >= ticks (Timer1 counts by hardware; the guard bounds it).
static void waitTicks(uint16_t ticks)
{
    for (uint32_t g = 0; TCNT1 < ticks && g < 4000000UL; ++g) {
    }
}

static int16_t be16(const uint8_t *b) { return (int16_t)((uint16_t)(b[0] << 8) | b[1]); }

static void kvStatus(const char *key, MpuStatus st)
{
    fw_puts(" ");
    fw_puts(key);
    fw_puts("=");
    fw_puts_P(mpuStatusName(st));
}

// fifoReadResult() until the read ends (bounded); the number of NoData
// answers in *polls.
static MpuStatus waitRead(uint16_t *polls)
{
    MpuStatus r = MpuStatus::NoData;
    uint16_t n = 0;
    while ((r = imu.fifoReadResult()) == MpuStatus::NoData && n < 60000u) ++n;
    *polls = n;
    return r;
}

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
    drv_start();
    Mpu6050Config c = drv_config_1khz();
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

    // 4. Without waiting for the bus.
    drv_ok(imu.fifoReset(), "reset4");
    TCNT1 = 0;
    waitTicks(625);   // 10 ms: about 10 frames
    uint8_t cb[2] = {0, 0};
    MPU6050Device idle;   // never begun
    fw_kv("case", 4);
    kvStatus("notready", idle.startFifoCountRead(cb));
    kvStatus("nullbuf", imu.startFifoRead(nullptr, 12));
    kvStatus("zerolen", imu.startFifoRead(f, 0));
    kvStatus("nothing", imu.fifoReadResult());   // nothing started
    const MpuStatus s1 = imu.startFifoCountRead(cb);
    const MpuStatus s2 = imu.startFifoCountRead(cb);   // the first one still on the bus
    const bool pending = imu.readPending();
    uint16_t polls = 0;
    const MpuStatus r1 = waitRead(&polls);
    kvStatus("start", s1);
    kvStatus("again", s2);
    fw_kv("pending", pending && polls > 0);
    kvStatus("result", r1);
    fw_kv("acount", (uint16_t)be16(cb));
    drv_ok(imu.readFifoCount(count), "count6");   // the blocking read, just after
    fw_kv("bcount", count);
    kvStatus("once", imu.fifoReadResult());   // Ok is reported once
    drv_ok(imu.startFifoRead(f, 12), "startread");
    kvStatus("fresult", waitRead(&polls));
    fw_kv("f_ay", be16(f + 2));
    fw_kv("f_az", be16(f + 4));
    drv_ok(imu.enableDataReadyInterrupt(MpuIntMode::AutoRead), "auto");
    kvStatus("autoread", imu.startFifoCountRead(cb));   // the interrupt owns the reads
    drv_ok(imu.disableDataReadyInterrupt(), "noauto");
    fw_newline();

    // 5. The part stops answering: wait for the first failing blocking read
    // (bounded: 400 reads of about 10 us each ... then 100 ms apart), then
    // an async read must end with the bus error, reported once.
    fw_kv("case", 5);
    uint16_t waited = 0;
    while (imu.readFifoCount(count) == MpuStatus::Ok && waited < 2000u) {
        TCNT1 = 0;
        waitTicks(625);   // 10 ms
        ++waited;
    }
    fw_kv("waited", waited < 2000u);
    kvStatus("start", imu.startFifoCountRead(cb));
    kvStatus("result", waitRead(&polls));
    kvStatus("after", imu.fifoReadResult());
    fw_newline();
    fw_puts("done=1");
    fw_newline();
    fw_stop();
}
