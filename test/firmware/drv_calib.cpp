// At-rest calibration at 1 kHz (DLPF 1, divider 0), +-2 g, +-250 deg/s:
//  " cal=STATUS n= ao0= ao1= ao2= gb0= gb1= gb2="
//  then the mean of 64 corrected samples: " corr=STATUS cax= cay= caz= cgx= cgy= cgz="
//  and of 64 raw ones: " raw=STATUS rax= ... "
//  then a range change: " mismatch=STATUS" (readSampleCorrected at +-4 g),
//  and calibrate(0): " zero=STATUS", calibrate(16, None): " noneaxis=STATUS"
//  then calibrate(256, Auto): " auto=STATUS up=AXIS uo0= uo1= uo2= ug2="
//  (AXIS: calibrationUp() as its MpuAxis number), and the same at +-16 g:
//  " auto16=STATUS up16=AXIS vo0= vo1= vo2="
//  then calibrate(2000, Auto) at +-2000 deg/s: " late=STATUS same=0|1"
//  (same: the calibration, calibrationUp() and out as before the call),
//  and two more with the stillness limit at 7 and 0 deg/s:
//  " late7=STATUS late0=STATUS"
#include <avr/interrupt.h>
#include <string.h>

#include "drv_check.h"
#include "fw_support.h"
#include "mpu6050gravity/mpu6050.h"

static MPU6050Device imu;

// Mean of 64 new samples, corrected or raw.
static void mean64(const char *tag, bool corrected)
{
    int32_t sum[6] = {0, 0, 0, 0, 0, 0};
    MpuStatus st = MpuStatus::Ok;
    for (uint8_t n = 0; n < 64 && st == MpuStatus::Ok; ++n) {
        Mpu6050Raw s;
        uint16_t polls = 0;
        do {
            st = imu.readSampleIfReady(s);
        } while (st == MpuStatus::NoData && ++polls < 2000);
        if (st == MpuStatus::Ok && corrected) st = imu.correct(s);
        sum[0] += s.ax;
        sum[1] += s.ay;
        sum[2] += s.az;
        sum[3] += s.gx;
        sum[4] += s.gy;
        sum[5] += s.gz;
    }
    drv_kv(tag, st);
    static const char *const k[2][6] = {{"cax", "cay", "caz", "cgx", "cgy", "cgz"},
                                        {"rax", "ray", "raz", "rgx", "rgy", "rgz"}};
    for (uint8_t i = 0; i < 6; ++i) fw_kv(k[corrected ? 0 : 1][i], (sum[i] + 32) >> 6);
    fw_newline();
}

// calibrate(256, Auto): " KEY=STATUS UPKEY=AXIS P0= P1= P2=" (the offsets).
static void autoCase(const char *key, const char *upKey, const char *prefix)
{
    Mpu6050Calibration c = Mpu6050Calibration();
    drv_kv(key, imu.calibrate(256, c, MpuAxis::Auto));
    fw_kv(upKey, static_cast<uint8_t>(imu.calibrationUp()));
    char k[4] = {prefix[0], prefix[1], '0', 0};
    for (uint8_t i = 0; i < 3; ++i) {
        k[2] = static_cast<char>('0' + i);
        fw_kv(k, c.accelOffset[i]);
    }
}

int main()
{
    fw_uart_begin(1000000);
    sei();
    Mpu6050Config c;
    c.dlpf = 1;
    c.sampleRateDivider = 0;
    MpuStatus st = imu.begin(c);
    drv_kv("begin", st);
    fw_newline();
    if (st != MpuStatus::Ok) fw_stop();

    Mpu6050Calibration cal = Mpu6050Calibration();   // n=0 printed when calibrate() keeps nothing
    st = imu.calibrate(256, cal);
    drv_kv("cal", st);
    fw_kv("n", cal.samples);
    fw_kv("ao0", cal.accelOffset[0]);
    fw_kv("ao1", cal.accelOffset[1]);
    fw_kv("ao2", cal.accelOffset[2]);
    fw_kv("gb0", cal.gyroBias[0]);
    fw_kv("gb1", cal.gyroBias[1]);
    fw_kv("gb2", cal.gyroBias[2]);
    fw_newline();
    mean64("corr", true);
    mean64("raw", false);

    // Restore path: a saved copy set back gives the same correction.
    Mpu6050Calibration none = cal;
    none.samples = 0;
    imu.setCalibration(none);
    Mpu6050Raw s;
    st = imu.readSampleCorrected(s);
    drv_kv("none", st);
    fw_kv("naz", s.az);
    imu.setCalibration(cal);
    fw_newline();

    imu.setAccelRange(MpuAccelRange::G4);
    st = imu.readSampleCorrected(s);
    drv_kv("mismatch", st);
    imu.setAccelRange(MpuAccelRange::G2);
    st = imu.readSampleCorrected(s);
    drv_kv("back", st);
    st = imu.calibrate(0, cal);
    drv_kv("zero", st);
    st = imu.calibrate(16, cal, MpuAxis::None);
    drv_kv("noneaxis", st);
    fw_newline();

    // up = Auto: the axis found (calibrationUp(), as its MpuAxis number) and
    // the offsets taken against it, at +-2 g and at +-16 g (2048 counts per
    // g: the tolerance is 256 counts).
    autoCase("auto", "up", "uo");
    fw_kv("ug2", imu.calibration().gyroBias[2]);
    fw_newline();
    imu.setAccelRange(MpuAccelRange::G16);
    autoCase("auto16", "up16", "vo");
    fw_newline();
    // Stillness at +-2000 deg/s (16.4 LSB per deg/s: the limit is 81
    // counts), with a good calibration in place: 2000 samples (2 s at
    // 1 kHz, from about 1.2 s on), refused or not, and on a refusal the
    // calibration and calibrationUp() as they were.
    imu.setGyroRange(MpuGyroRange::Dps2000);
    const Mpu6050Calibration before = imu.calibration();
    const MpuAxis upBefore = imu.calibrationUp();
    Mpu6050Calibration late = before;
    st = imu.calibrate(2000, late, MpuAxis::Auto);
    drv_kv("late", st);
    fw_kv("same", memcmp(&before, &imu.calibration(), sizeof before) == 0 && upBefore == imu.calibrationUp() &&
                      memcmp(&before, &late, sizeof before) == 0);
    // Two more of 2000 samples with the limit set: 7 deg/s, then 0 (no test).
    drv_kv("late7", imu.calibrate(2000, late, MpuAxis::Auto, 7));
    drv_kv("late0", imu.calibrate(2000, late, MpuAxis::Auto, 0));
    fw_newline();
    fw_puts("done=1");
    fw_newline();
    fw_stop();
}
