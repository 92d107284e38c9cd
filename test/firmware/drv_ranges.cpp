// Wake-up and full-scale ranges.
//  - before begin(): PWR_MGMT_1 and ACCEL_ZOUT as the part wakes up (asleep,
//    data registers not updated): " pre_pwr=V pre_az=V"
//  - after begin(): " post_pwr=V"
//  - for each accel range i (0..3): " arange=i ax= ay= az= ax_mg= ay_mg= az_mg="
//  - for each gyro range i (0..3): " grange=i gx= gy= gz= gx_cdps= gy_cdps= gz_cdps="
// Each sample is the first one sampled after the range write.
#include <avr/interrupt.h>

#include "drv_check.h"
#include "fw_support.h"
#include "mpu6050gravity/mpu6050.h"

static MPU6050Device imu;

// A sample sampled after this call: drop the pending data-ready, wait for
// the next (bounded: 1000 polls of >= 50 us, the rate is 1 kHz).
static void freshSample(Mpu6050Raw &s)
{
    MpuStatus st = imu.readSampleIfReady(s);
    for (uint16_t i = 0; i < 2; ++i) {
        uint16_t n = 0;
        do {
            st = imu.readSampleIfReady(s);
        } while (st == MpuStatus::NoData && ++n < 1000);
        if (st != MpuStatus::Ok) drv_fail("sample", st);
    }
}

int main()
{
    fw_uart_begin(1000000);
    sei();
    // The part straight from power-up, through the bare TWI master.
    twiBegin(TwiClock::Fast400kHz, false);
    uint8_t pwr = 0, z[2] = {0xAA, 0xAA};
    TwiStatus ts = twiReadByte(MPU6050_ADDRESS_AD0_LOW, MPU6050_REG_PWR_MGMT_1, pwr);
    if (ts == TwiStatus::Ok) ts = twiRead(MPU6050_ADDRESS_AD0_LOW, 0x3F, z, 2);
    if (ts != TwiStatus::Ok) drv_fail("pre", MpuStatus::BusError);
    fw_kv("pre_pwr", pwr);
    fw_kv("pre_az", (int16_t)((uint16_t)(z[0] << 8) | z[1]));
    fw_newline();

    Mpu6050Config c;
    c.dlpf = 1;
    c.sampleRateDivider = 0;   // 1 kHz: quick fresh samples
    MpuStatus st = imu.begin(c);
    if (st != MpuStatus::Ok) drv_fail("begin", st);
    imu.readRegister(MPU6050_REG_PWR_MGMT_1, pwr);
    fw_kv("post_pwr", pwr);
    fw_newline();

    Mpu6050Raw s;
    const MpuAccelRange ar[4] = {MpuAccelRange::G2, MpuAccelRange::G4, MpuAccelRange::G8,
                                 MpuAccelRange::G16};
    for (uint8_t i = 0; i < 4; ++i) {
        st = imu.setAccelRange(ar[i]);
        if (st != MpuStatus::Ok) drv_fail("arange", st);
        freshSample(s);
        fw_kv("arange", i);
        fw_kv("ax", s.ax);
        fw_kv("ay", s.ay);
        fw_kv("az", s.az);
        fw_kv("ax_mg", imu.accelX_mg());
        fw_kv("ay_mg", imu.accelY_mg());
        fw_kv("az_mg", imu.accelZ_mg());
        fw_newline();
    }
    const MpuGyroRange gr[4] = {MpuGyroRange::Dps250, MpuGyroRange::Dps500, MpuGyroRange::Dps1000,
                                MpuGyroRange::Dps2000};
    for (uint8_t i = 0; i < 4; ++i) {
        st = imu.setGyroRange(gr[i]);
        if (st != MpuStatus::Ok) drv_fail("grange", st);
        freshSample(s);
        fw_kv("grange", i);
        fw_kv("gx", s.gx);
        fw_kv("gy", s.gy);
        fw_kv("gz", s.gz);
        fw_kv("gx_cdps", imu.gyroX_cdps());
        fw_kv("gy_cdps", imu.gyroY_cdps());
        fw_kv("gz_cdps", imu.gyroZ_cdps());
        fw_newline();
    }
    fw_puts("done=1");
    fw_newline();
    fw_stop();
}
