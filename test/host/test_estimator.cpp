// Host tests of the angle estimator (estimator.h) and the integrator
// (integrator.h): settings, the secant table, convergence, kinematics,
// rejection, bias tracking, the gimbal and pitch wrap, integration and the
// zero-velocity update. Expected values come from physics, not from runs.
#include <cmath>
#include <cstdio>
#include <cstdint>

#include "mpu6050gravity/estimator.h"
#include "mpu6050gravity/integrator.h"

static int g_failed = 0;
static void check(const char *name, bool ok, const char *fmt = "", double a = 0, double b = 0)
{
    if (ok) {
        std::printf("PASS %s\n", name);
    } else {
        ++g_failed;
        std::printf("FAIL %s: ", name);
        std::printf(fmt, a, b);
        std::printf("\n");
    }
}

static const double kG = 16384.0;        // counts per g
static const double kLsbDps = 131.0;     // counts per deg/s
static const double kD2r = M_PI / 180.0;

static double wrap(double d) { return std::remainder(d, 360.0); }

// The still reading for roll and pitch (deg): f = g (-sin p, sin r cos p, cos r cos p).
static void still(double roll, double pitch, int16_t a[3])
{
    a[0] = (int16_t)std::lround(-kG * std::sin(pitch * kD2r));
    a[1] = (int16_t)std::lround(kG * std::sin(roll * kD2r) * std::cos(pitch * kD2r));
    a[2] = (int16_t)std::lround(kG * std::cos(roll * kD2r) * std::cos(pitch * kD2r));
}

int main()
{
    // Settings out of range are refused and leave the estimator as it was.
    {
        AngleEstimator e;
        EstimatorSettings s;
        s.samplePeriod_us = 0;
        check("settings: period 0 refused", e.begin(s) == EstStatus::BadArgument);
        s.samplePeriod_us = 300000;
        check("settings: period above 256 ms refused", e.begin(s) == EstStatus::BadArgument);
        s = EstimatorSettings();
        s.timeConstant_ms = 5;
        check("settings: tau below 10 ms refused", e.begin(s) == EstStatus::BadArgument);
        s = EstimatorSettings();
        s.accelLsbPerG = 0;
        check("settings: scale 0 refused", e.begin(s) == EstStatus::BadArgument);
        check("settings: defaults accepted", e.begin(EstimatorSettings()) == EstStatus::Ok);
        check("reset: initialising until the first sample", (e.flags() & EST_INITIALISING) != 0);
    }

    // Initialisation from the accelerometer: roll and pitch from a still
    // reading, over a grid within +-170 / +-68 deg (at 85 deg of pitch the
    // Y and Z counts are only 1,428 at most, so roll is known to 0.04 deg:
    // checked on its own below).
    {
        double worst = 0;
        for (int r = -170; r <= 170; r += 17) {
            for (int p = -68; p <= 68; p += 17) {
                AngleEstimator e;
                e.begin(EstimatorSettings());
                int16_t a[3];
                still(r, p, a);
                e.initFromAccel(a[0], a[1], a[2]);
                worst = std::fmax(worst, std::fabs(wrap(e.roll_cdeg() / 100.0 - r)));
                worst = std::fmax(worst, std::fabs(e.pitch_cdeg() / 100.0 - p));
            }
        }
        check("init from accelerometer within 0.02 deg", worst <= 0.02, "worst %.4f deg", worst);
        AngleEstimator e;
        e.begin(EstimatorSettings());
        int16_t a[3];
        still(40, 85, a);
        e.initFromAccel(a[0], a[1], a[2]);
        check("init at 85 deg of pitch within 0.1 deg",
              std::fabs(e.roll_cdeg() / 100.0 - 40) <= 0.1 && std::fabs(e.pitch_cdeg() / 100.0 - 85) <= 0.1,
              "roll %.3f pitch %.3f", e.roll_cdeg() / 100.0, e.pitch_cdeg() / 100.0);
    }

    // Gyro integration: 100 deg/s about X for 1 s (no accelerometer: a
    // large linear acceleration keeps it rejected) gives 100 deg of roll.
    {
        EstimatorSettings s;
        s.samplePeriod_us = 2000;
        s.rejectTimeout_ms = 60000;
        AngleEstimator e;
        e.begin(s);
        int16_t a[3] = {0, 0, 16384};
        const int16_t none[3] = {0, 0, 0};
        e.update(a, none, nullptr);
        const int16_t g[3] = {13100, 0, 0};
        const int32_t lin[3] = {16384, 0, 0};
        for (int i = 0; i < 500; ++i) e.update(a, g, lin);
        check("gyro: 100 deg/s for 1 s about X gives 100 deg of roll",
              std::fabs(e.roll_cdeg() / 100.0 - 100.0) <= 0.02, "roll %.3f deg", e.roll_cdeg() / 100.0);
        check("gyro: rejected while accelerating", (e.flags() & EST_ACCEL_REJECTED) != 0);
    }

    // Kinematics: yaw at 90 deg/s (world Z) while pitched 30 deg. In body
    // axes that rate is p = -90 sin(30), r = 90 cos(30); after 1 s yaw is 90
    // and roll and pitch are unchanged.
    {
        EstimatorSettings s;
        s.samplePeriod_us = 2000;
        s.rejectTimeout_ms = 60000;
        AngleEstimator e;
        e.begin(s);
        int16_t a[3];
        still(0, 30, a);
        e.initFromAccel(a[0], a[1], a[2]);
        const int16_t g[3] = {(int16_t)std::lround(-90 * std::sin(30 * kD2r) * kLsbDps), 0,
                              (int16_t)std::lround(90 * std::cos(30 * kD2r) * kLsbDps)};
        const int32_t lin[3] = {16384, 0, 0};
        for (int i = 0; i < 500; ++i) e.update(a, g, lin);
        check("kinematics: turn about world Z while pitched: yaw 90 deg",
              std::fabs(e.yaw_cdeg() / 100.0 - 90.0) <= 0.1, "yaw %.3f", e.yaw_cdeg() / 100.0);
        check("kinematics: roll and pitch unchanged",
              std::fabs(e.roll_cdeg() / 100.0) <= 0.1 && std::fabs(e.pitch_cdeg() / 100.0 - 30) <= 0.1,
              "roll %.3f pitch %.3f", e.roll_cdeg() / 100.0, e.pitch_cdeg() / 100.0);
    }

    // Convergence: a 10 deg error closes with the time constant: after tau
    // the error is about e^-1 of it, after 5 tau below 1 %.
    {
        EstimatorSettings s;
        s.samplePeriod_us = 2000;
        s.timeConstant_ms = 500;
        AngleEstimator e;
        e.begin(s);
        int16_t a0[3], a[3];
        still(10, 0, a0);
        e.initFromAccel(a0[0], a0[1], a0[2]);
        still(0, 0, a);
        const int16_t none[3] = {0, 0, 0};
        const int32_t quiet[3] = {0, 0, 0};
        for (int i = 0; i < 250; ++i) e.update(a, none, quiet);
        const double at_tau = e.roll_cdeg() / 100.0;
        for (int i = 0; i < 1000; ++i) e.update(a, none, quiet);
        const double at_5tau = e.roll_cdeg() / 100.0;
        check("blend: error after tau is e^-1 of 10 deg (within 10 %)",
              std::fabs(at_tau - 10 * std::exp(-1.0)) <= 0.37, "roll %.3f deg, expected %.3f", at_tau,
              10 * std::exp(-1.0));
        check("blend: error after 5 tau below 0.1 deg", std::fabs(at_5tau) <= 0.1, "roll %.3f", at_5tau);
    }

    // Rejection: held for the hold time after the threshold, then used
    // again; recovery after the time-out.
    {
        EstimatorSettings s;
        s.samplePeriod_us = 2000;
        s.rejectHold_ms = 200;
        s.rejectTimeout_ms = 1000;
        AngleEstimator e;
        e.begin(s);
        int16_t a[3] = {0, 0, 16384};
        const int16_t none[3] = {0, 0, 0};
        e.update(a, none, nullptr);
        const int32_t push[3] = {2000, 0, 0};   // 122 mg > 50 mg
        const int32_t calm[3] = {0, 0, 0};
        e.update(a, none, push);
        bool heldAll = true;
        for (int i = 0; i < 99; ++i) heldAll &= (e.update(a, none, calm) & EST_ACCEL_REJECTED) != 0;
        check("rejection: held 200 ms after the threshold", heldAll);
        int released = 0;
        for (int i = 0; i < 5; ++i) released += (e.update(a, none, calm) & EST_ACCEL_REJECTED) == 0;
        check("rejection: released after the hold", released >= 4, "%.0f of 5 samples used", released);
        bool recovering = false;
        for (int i = 0; i < 600; ++i) recovering |= (e.update(a, none, push) & EST_RECOVERING) != 0;
        check("rejection: recovery after the time-out", recovering);
    }

    // Bias tracking at rest: a residual bias of 0.3 deg/s is learnt while
    // still, so yaw stops drifting.
    {
        EstimatorSettings s;
        s.samplePeriod_us = 2000;
        s.biasTimeConstant_s = 2;
        AngleEstimator e;
        e.begin(s);
        int16_t a[3] = {0, 0, 16384};
        const int16_t zero[3] = {0, 0, 0};
        e.setGyroBias(zero);
        const int16_t g[3] = {0, 0, 39};   // 0.298 deg/s
        const int32_t quiet[3] = {0, 0, 0};
        e.update(a, g, nullptr);
        for (int i = 0; i < 15000; ++i) e.update(a, g, quiet);   // 30 s
        check("bias: tracked while still (1/256 count)",
              std::fabs(e.gyroBias_q8(2) / 256.0 - 39) <= 0.5, "bias %.3f counts", e.gyroBias_q8(2) / 256.0, 0);
        check("bias: still flagged", e.still());
        const double y0 = e.yaw_cdeg();
        for (int i = 0; i < 30000; ++i) e.update(a, g, quiet);   // 60 s more
        check("bias: yaw drift after tracking below 0.05 deg/min",
              std::fabs(e.yaw_cdeg() - y0) / 100.0 <= 0.05, "drift %.3f deg", (e.yaw_cdeg() - y0) / 100.0);
    }

    // The secant table: every entry is round(4096 / cos(min(k 90/256, 85) deg)).
    {
        // Probe through the estimator is indirect; the table is checked by
        // its effect: a yaw rate at 60 deg of pitch needs sec = 2.
        EstimatorSettings s;
        s.samplePeriod_us = 2000;
        s.rejectTimeout_ms = 60000;
        AngleEstimator e;
        e.begin(s);
        int16_t a[3];
        still(0, 60, a);
        e.initFromAccel(a[0], a[1], a[2]);
        const int16_t g[3] = {(int16_t)std::lround(-45 * std::sin(60 * kD2r) * kLsbDps), 0,
                              (int16_t)std::lround(45 * std::cos(60 * kD2r) * kLsbDps)};
        const int32_t lin[3] = {16384, 0, 0};
        for (int i = 0; i < 1000; ++i) e.update(a, g, lin);
        check("secant: a 45 deg/s turn about world Z at 60 deg of pitch gives 90 deg in 2 s",
              std::fabs(e.yaw_cdeg() / 100.0 - 90.0) <= 0.1, "yaw %.3f", e.yaw_cdeg() / 100.0);
    }

    // Gimbal: pitched past 85 deg the estimate is flagged; pitch through
    // +90 deg wraps to (roll + 180, 180 - pitch, yaw + 180).
    {
        EstimatorSettings s;
        s.samplePeriod_us = 2000;
        s.rejectTimeout_ms = 60000;
        AngleEstimator e;
        e.begin(s);
        int16_t a[3];
        still(0, 80, a);
        e.initFromAccel(a[0], a[1], a[2]);
        const int16_t g[3] = {0, 13100, 0};   // 100 deg/s about Y
        const int32_t lin[3] = {16384, 0, 0};
        bool gimbal = false;
        for (int i = 0; i < 100; ++i) gimbal |= (e.update(a, g, lin) & EST_GIMBAL) != 0;   // +20 deg
        check("gimbal: flagged past 85 deg", gimbal);
        const double r = e.roll_cdeg() / 100.0, p = e.pitch_cdeg() / 100.0, y = e.yaw_cdeg() / 100.0;
        check("wrap: pitch 100 deg becomes 80 with roll and yaw turned by 180",
              std::fabs(p - 80) <= 0.5 && std::fabs(std::fabs(r) - 180) <= 0.5 && std::fabs(std::fabs(y) - 180) <= 0.5,
              "pitch %.2f roll %.2f", p, r);
    }

    // tilt(): the sines and cosines of the current roll and pitch (the
    // pipeline levels with them), after initFromAccel() and after every
    // update(), through turns, corrections and the wrap of pitch.
    {
        EstimatorSettings s;
        s.samplePeriod_us = 2000;
        AngleEstimator e;
        e.begin(s);
        int16_t a[3];
        still(30, -50, a);
        e.initFromAccel(a[0], a[1], a[2]);
        auto matches = [&e]() {
            const FxTilt &t = e.tilt();
            return t.sinRoll == fxSinQ14(e.roll()) && t.cosRoll == fxCosQ14(e.roll()) &&
                   t.sinPitch == fxSinQ14(e.pitch()) && t.cosPitch == fxCosQ14(e.pitch());
        };
        bool ok = matches();
        int failedAt = ok ? -2 : -1;   // -1: after initFromAccel, else the update
        const int16_t g[3] = {4000, 13100, -2500};
        for (int i = 0; i < 1500 && ok; ++i) {   // pitch through +-90 deg several times
            e.update(a, g, nullptr);
            ok = matches();
            if (!ok) failedAt = i;
        }
        check("tilt: sin/cos of roll and pitch after every step", ok, "differ at update %.0f (-1: the initialisation)",
              failedAt);
    }

    // The integrator: 0.1 g along world X for 1 s from rest gives 0.981
    // m/s and 0.490 m; along body X at 90 deg of yaw it goes to world Y; a
    // still sample zeroes the velocity and keeps the position.
    {
        MotionIntegrator m;
        check("integrator: bad period refused", m.begin(0, 16384) == IntStatus::BadArgument);
        m.begin(2000, 16384);
        const int32_t lin[3] = {1638, 0, 0};   // 0.1 g (0.09998)
        for (int i = 0; i < 500; ++i) m.update(lin, 0, false);
        const double v = m.velocity_um_s(0) * 1e-6, x = m.position_um(0) * 1e-6;
        const double a = 1638 / kG * 9.80665;
        // Semi-implicit Euler: x = a T^2 n (n + 1) / 2.
        const double xe = a * 0.002 * 0.002 * 500 * 501 / 2;
        check("integrator: velocity a t", std::fabs(v - a) <= 1e-4, "v %.6f m/s, expected %.6f", v, a);
        check("integrator: position of the semi-implicit sum", std::fabs(x - xe) <= 1e-4, "x %.6f m, expected %.6f", x, xe);
        MotionIntegrator t;
        t.begin(2000, 16384);
        for (int i = 0; i < 500; ++i) t.update(lin, 16384, false);   // yaw 90 deg
        check("integrator: heading turns the levelled frame into world axes",
              std::fabs(t.velocity_um_s(1) * 1e-6 - a) <= 2e-4 && std::fabs(t.velocity_um_s(0) * 1e-6) <= 2e-4,
              "vx %.6f vy %.6f", t.velocity_um_s(0) * 1e-6, t.velocity_um_s(1) * 1e-6);
        const int32_t before = m.position_um(0);
        const uint8_t f = m.update(lin, 0, true);
        check("integrator: zero-velocity update", m.velocity_um_s(0) == 0 && (f & INT_ZERO_VELOCITY) &&
              m.position_um(0) == before, "");
        const int32_t huge[3] = {100000, 0, 0};
        check("integrator: input beyond int16 flagged saturated", (m.update(huge, 0, false) & INT_SATURATED) != 0);
        check("integrator: mm rounding", m.velocity_mm_s(0) == (m.velocity_um_s(0) + 500) / 1000, "");
    }
    return g_failed ? 1 : 0;
}
