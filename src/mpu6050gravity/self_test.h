// Factory self-test of the MPU-6050's six axes.
//
// Sources: Register Map RM-MPU-6000A-00 rev 4.2 (RM) 4.1 (SELF_TEST_X, _Y,
// _Z, _A: the factory trim), 4.4 and 4.5 (the XG/YG/ZG_ST and XA/YA/ZA_ST
// bits of GYRO_CONFIG and ACCEL_CONFIG); Product Specification rev 3.4 (PS)
// 6.1 and 6.2 (pass: the response within -14 % .. +14 % of the trim).
//
// The part's electronics push each proof mass as a fixed force or rate
// would when its self-test bit is set. The response (STR) is the output
// with the bit set minus the output without it; the factory measured it
// and left a 5-bit code per axis from which the expected response (FT)
// follows:
//   accel (at +-8 g, 4096 LSB/g): FT = 4096 x 0.34 x (0.92 / 0.34)^((code - 1) / 30)
//   gyro (at +-250 deg/s, 131 LSB per deg/s): FT = 25 x 131 x 1.046^(code - 1),
//        negative on Y
// and FT = 0 for code 0 (no trim). An axis passes when (STR - FT) / FT is
// within +-14 %. A sensor that fails is damaged (a dropped board, a broken
// proof mass) or not an MPU-6050 at all; one that passes moves as it
// should, which no reading at rest can tell.
//
// Two parts: the verdict from the register bytes and three sets of means
// (mpuSelfTestEvaluate, plain integer code that the host builds and tests
// too), and the procedure on the bus (mpuRunSelfTest, for both drivers:
// MPU6050Device::selfTest() and MPU6050Wire::selfTest() call it).
#ifndef MPU6050GRAVITY_SELF_TEST_H
#define MPU6050GRAVITY_SELF_TEST_H

#include <stdint.h>

// Axis bits of Mpu6050SelfTest's masks; array index i is bit 1 << i.
#define MPU6050_ST_ACCEL_X 0x01
#define MPU6050_ST_ACCEL_Y 0x02
#define MPU6050_ST_ACCEL_Z 0x04
#define MPU6050_ST_GYRO_X 0x08
#define MPU6050_ST_GYRO_Y 0x10
#define MPU6050_ST_GYRO_Z 0x20

// Pass limit of the change from factory trim, in 0.1 % (PS 6.1, 6.2: 14 %).
#define MPU6050_ST_LIMIT_PERMILLE 140
// An axis "moved" when its two means with self-test off (before and after
// the one with it on) differ by more than this, in the test's counts: 20 mg
// (4096 LSB/g) and 1 deg/s (131 LSB per deg/s). Well above the noise of a
// 100-sample mean (about 0.5 mg and 0.01 deg/s), well below a response
// (340 mg or 25 deg/s at least).
#define MPU6050_ST_MOVED_ACCEL 82
#define MPU6050_ST_MOVED_GYRO 131

// The outcome, per axis: index 0..2 accel X, Y, Z; 3..5 gyro X, Y, Z.
// Counts are those of the test's ranges: accel +-8 g (4096 LSB/g), gyro
// +-250 deg/s (131 LSB per deg/s), whatever ranges the driver runs at.
struct Mpu6050SelfTest {
    uint8_t code[6];             // the factory-trim codes, 0..31 (0: no trim)
    int16_t trim[6];             // FT: the response the code describes, counts (0 for code 0; gyro Y negative)
    int16_t response[6];         // STR: mean with self-test on - mean of the two with it off, counts
    int16_t change_permille[6];  // (STR - FT) / FT in 0.1 % (140 = +14.0 %), rounded; 0 without trim
    uint8_t failed;              // axes outside +-MPU6050_ST_LIMIT_PERMILLE, or without trim
    uint8_t noTrim;              // axes whose code is 0 (they cannot pass)
    uint8_t moved;               // axes whose two self-test-off means differ by more than MPU6050_ST_MOVED_*,
                                 // or (selfTest()) the two halves of one phase do
    // Every axis within its limit and nothing moved.
    bool passed() const { return failed == 0 && moved == 0; }
    // Not run yet: every field 0 but failed (all six axes), so that a
    // result no test has filled never reads as passed.
    __attribute__((always_inline)) Mpu6050SelfTest()
        : code(), trim(), response(), change_permille(), failed(0x3F), noTrim(0), moved(0) {}
};

// FT of one axis (0..5 as above) for a code (0..31; other values give 0),
// in counts: the formulas above, rounded to nearest (a table in flash; the
// rounding is at most 0.5 count, 0.04 % of the smallest FT).
int16_t mpuSelfTestTrim(uint8_t axis, uint8_t code);

// The verdict. regs: SELF_TEST_X, _Y, _Z, _A as read (RM 4.1: XA_TEST[4:2]
// in bits 7:5 and XG_TEST in 4:0 of SELF_TEST_X, Y and Z alike, the accel
// codes' bits 1:0 in SELF_TEST_A 5:4, 3:2, 1:0). offBefore, on, offAfter:
// the means (counts at the test's ranges) with self-test off, on, off
// again. STR = on - (offBefore + offAfter) / 2, rounded half away from zero
// and saturated to int16; the change is rounded the same way and
// saturated. Fills every field of out.
void mpuSelfTestEvaluate(const uint8_t regs[4], const int16_t offBefore[6], const int16_t on[6],
                         const int16_t offAfter[6], Mpu6050SelfTest &out);

// ---- the procedure (AVR: it waits) ----------------------------------------
#ifdef __AVR__
#include <util/delay.h>
#include "mpu6050gravity/mpu6050.h"

// Samples dropped after each change of the self-test bits: 50 ms at the
// test's 1 kHz, for the proof masses to settle and the 94 Hz filter's step
// response to end (PS and RM give no time; InvenSense's later parts ask
// for 20 ms).
#define MPU6050_ST_SETTLE 50

// Sum `n` new samples (each waited for by readSampleIfReady(): at most 40
// polls 50 us apart, 2 ms plus the polls' own bus time, two periods of the
// test's 1 kHz at least: Timeout otherwise), or only drop them when sum is
// null.
template <class Device>
MpuStatus mpuSelfTestSum(Device &dev, uint16_t n, int32_t *sum)
{
    for (uint16_t k = 0; k < n; ++k) {
        Mpu6050Raw s;
        MpuStatus st = MpuStatus::NoData;
        for (uint8_t polls = 0; polls < 40 && st == MpuStatus::NoData; ++polls) {
            st = dev.readSampleIfReady(s);
            if (st == MpuStatus::NoData) _delay_us(50);
        }
        if (st == MpuStatus::NoData) return MpuStatus::Timeout;
        if (st != MpuStatus::Ok) return st;
        if (sum) {
            const int16_t v[6] = {s.ax, s.ay, s.az, s.gx, s.gy, s.gz};
            for (uint8_t i = 0; i < 6; ++i) sum[i] += v[i];
        }
    }
    return MpuStatus::Ok;
}

// sum / n rounded half away from zero: a mean of int16 values is one.
inline int16_t mpuSelfTestMean(int32_t sum, uint16_t n)
{
    const int32_t half = (int32_t)(n / 2u);
    return (int16_t)((sum >= 0 ? sum + half : sum - half) / (int32_t)n);
}

// One phase: write the self-test bits (with the test's ranges), drop
// `settle` samples, average `samples` into mean. The two halves of the
// phase are summed apart: an axis whose half means differ by more than
// MPU6050_ST_MOVED_* (a move inside the phase, e.g. a knock during the
// self-test-on phase, which the two off phases around it cannot see) is
// set in `unsteady`.
template <class Device>
MpuStatus mpuSelfTestPhase(Device &dev, bool on, uint16_t samples, uint16_t settle, int16_t mean[6],
                           uint8_t &unsteady)
{
    // GYRO_CONFIG: XG_ST, YG_ST, ZG_ST (bits 7:5), FS_SEL 0 (+-250 deg/s);
    // ACCEL_CONFIG: XA_ST, YA_ST, ZA_ST (bits 7:5), AFS_SEL 2 (+-8 g).
    MpuStatus st = dev.writeRegister(MPU6050_REG_GYRO_CONFIG, on ? 0xE0 : 0x00);
    if (st == MpuStatus::Ok) st = dev.writeRegister(MPU6050_REG_ACCEL_CONFIG, on ? 0xF0 : 0x10);
    if (st == MpuStatus::Ok) st = mpuSelfTestSum(dev, settle, nullptr);
    const uint16_t first = samples / 2u, second = (uint16_t)(samples - first);
    int32_t a[6] = {0, 0, 0, 0, 0, 0}, b[6] = {0, 0, 0, 0, 0, 0};
    if (st == MpuStatus::Ok) st = mpuSelfTestSum(dev, first, a);
    if (st == MpuStatus::Ok) st = mpuSelfTestSum(dev, second, b);
    if (st != MpuStatus::Ok) return st;
    for (uint8_t i = 0; i < 6; ++i) {
        mean[i] = mpuSelfTestMean(a[i] + b[i], samples);
        if (first == 0) continue;   // one sample: no halves to compare
        const int32_t d = (int32_t)mpuSelfTestMean(a[i], first) - mpuSelfTestMean(b[i], second);
        const int32_t limit = i < 3 ? MPU6050_ST_MOVED_ACCEL : MPU6050_ST_MOVED_GYRO;
        if (d > limit || d < -limit) unsteady = (uint8_t)(unsteady | (1u << i));
    }
    return MpuStatus::Ok;
}

// The whole test on a driver that has begin()'s state: readRegisters,
// writeRegister, readSampleIfReady, and the getters of the settings it
// wrote. The part must be still (the response adds to motion; `moved`
// catches a move between the phases or within one). Reads SELF_TEST_X.._A, sets 1 kHz (SMPLRT_DIV 0,
// DLPF 2: 94 Hz) and the test's ranges, then three phases (off, on, off),
// then writes the driver's own SMPLRT_DIV, CONFIG, GYRO_CONFIG and
// ACCEL_CONFIG back, also after a failed step (its first error is what is
// returned). Ok (out filled: out.passed() is the verdict), BadArgument
// (samples 0: nothing written), or the bus error or Timeout of the first
// step that failed (out untouched). About
// 3 x (settle + samples) ms: 450 ms with the defaults.
template <class Device>
MpuStatus mpuRunSelfTest(Device &dev, Mpu6050SelfTest &out, uint16_t samples,
                         uint16_t settle = MPU6050_ST_SETTLE)
{
    if (samples == 0) return MpuStatus::BadArgument;
    uint8_t regs[4];
    MpuStatus st = dev.readRegisters(0x0D, regs, 4);   // SELF_TEST_X (RM 4.1)
    if (st != MpuStatus::Ok) return st;
    int16_t mean[3][6];
    uint8_t unsteady = 0;
    st = dev.writeRegister(MPU6050_REG_SMPLRT_DIV, 0);
    if (st == MpuStatus::Ok) st = dev.writeRegister(MPU6050_REG_CONFIG, 2);
    for (uint8_t phase = 0; phase < 3 && st == MpuStatus::Ok; ++phase) {
        st = mpuSelfTestPhase(dev, phase == 1, samples, settle, mean[phase], unsteady);
    }
    // The driver's settings back, in any case (each write tried).
    const MpuStatus r[4] = {
        dev.writeRegister(MPU6050_REG_SMPLRT_DIV, dev.sampleRateDivider()),
        dev.writeRegister(MPU6050_REG_CONFIG, dev.dlpf()),
        dev.writeRegister(MPU6050_REG_GYRO_CONFIG, (uint8_t)dev.gyroRange()),
        dev.writeRegister(MPU6050_REG_ACCEL_CONFIG, (uint8_t)dev.accelRange()),
    };
    for (uint8_t i = 0; i < 4 && st == MpuStatus::Ok; ++i) st = r[i];
    if (st != MpuStatus::Ok) return st;
    mpuSelfTestEvaluate(regs, mean[0], mean[1], mean[2], out);
    out.moved = (uint8_t)(out.moved | unsteady);
    return MpuStatus::Ok;
}
#endif

#endif
