// est-replay: run the angle estimator on the host over the raw samples the
// simulator served (`build/mpusim --samples`), next to a float64
// complementary filter written from the same equations with the same gains,
// and compare both with the truth (`--truth`).
//
//   build/est-replay SAMPLES.csv TRUTH.csv [--period-us 2000] [--calib 512]
//                    [--reject-mg 50] [--tau-ms 500] [--csv OUT.csv]
//
// Samples are taken from the first one after which the ticks come at the
// given period (the firmware's configured rate); the first --calib of them
// are the at-rest calibration (gyro bias = mean, accelerometer offset =
// mean - (0, 0, 1 g)), as MPU6050Device::calibrate does. Prints one line
//   fixed_rms=R fixed_worst=W float_rms=R float_worst=W ratio=R n=N
// (degrees, roll and pitch together). Exit 2 on a bad argument or file.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "mpu6050gravity/compensation.h"
#include "mpu6050gravity/estimator.h"

namespace {

struct Sample {
    double t;
    int ax, ay, az, gx, gy, gz;
};
struct Truth {
    double t, roll, pitch, yaw;
};

[[noreturn]] void die(const char *what, const char *arg)
{
    std::fprintf(stderr, "est-replay: %s%s%s\n", what, arg ? ": " : "", arg ? arg : "");
    std::exit(2);
}

std::vector<std::vector<double>> readCsv(const char *path, size_t columns)
{
    FILE *f = std::fopen(path, "r");
    if (!f) die("cannot open", path);
    std::vector<std::vector<double>> rows;
    char line[512];
    unsigned lineNo = 0;
    while (std::fgets(line, sizeof line, f)) {
        ++lineNo;
        if (lineNo == 1) continue;   // header
        std::vector<double> v;
        char *p = line;
        while (*p && *p != '\n') {
            char *end;
            errno = 0;
            const double x = std::strtod(p, &end);
            if (end == p || errno) {
                std::fprintf(stderr, "est-replay: %s:%u: not a number\n", path, lineNo);
                std::exit(2);
            }
            v.push_back(x);
            p = end;
            if (*p == ',') ++p;
        }
        if (v.size() != columns) {
            std::fprintf(stderr, "est-replay: %s:%u: %zu fields, expected %zu\n", path, lineNo,
                         v.size(), columns);
            std::exit(2);
        }
        rows.push_back(v);
    }
    std::fclose(f);
    return rows;
}

double wrapDeg(double d)
{
    d = std::fmod(d + 180.0, 360.0);
    if (d < 0) d += 360.0;
    return d - 180.0;
}

// The float64 twin of AngleEstimator (estimator.h), from the same equations.
struct FloatFilter {
    double T, k, g, gyroLsb, rejectG, stillGyro, stillAccel;
    unsigned rejectSamples, holdSamples, stillSamples, biasShift;
    unsigned holdCount = 0;
    double roll = 0, pitch = 0, yaw = 0, bias[3] = {0, 0, 0};
    unsigned rejectCount = 0, stillCount = 0;
    bool init = true;

    void update(const double a[3], const double graw[3], const double *lin)
    {
        const double d2r = M_PI / 180.0;
        if (init) {
            roll = std::atan2(a[1], a[2]);
            const double den = a[1] * std::sin(roll) + a[2] * std::cos(roll);
            pitch = std::atan2(-a[0], den);
            yaw = 0;
            init = false;
            return;
        }
        double w[3];
        for (int i = 0; i < 3; ++i) w[i] = (graw[i] - bias[i]) / gyroLsb * d2r;
        const double sr = std::sin(roll), cr = std::cos(roll), sp = std::sin(pitch);
        double cp = std::cos(pitch);
        const double cos85 = std::cos(85 * d2r);
        if (cp < cos85) cp = cos85;
        const double t = w[1] * sr + w[2] * cr;
        const double yawRate = t / cp;
        roll += (w[0] + sp * yawRate) * T;
        pitch += (w[1] * cr - w[2] * sr) * T;
        yaw += yawRate * T;
        if (pitch > M_PI / 2 || pitch < -M_PI / 2) {
            pitch = (pitch > 0 ? M_PI : -M_PI) - pitch;
            roll += M_PI;
            yaw += M_PI;
        }
        bool use = true;
        double linMax = 0;
        if (lin) {
            for (int i = 0; i < 3; ++i) linMax = std::fmax(linMax, std::fabs(lin[i]));
            if (rejectG > 0 && linMax > rejectG) holdCount = holdSamples;
            const bool accelerating = rejectG > 0 && (linMax > rejectG || holdCount > 0);
            if (holdCount > 0 && linMax <= rejectG) --holdCount;
            if (accelerating) {
                if (rejectCount < rejectSamples) {
                    ++rejectCount;
                    use = false;
                }
            } else {
                rejectCount = 0;
            }
        }
        if (use) {
            const double den = a[1] * sr + a[2] * cr;
            if (den > 0) pitch += k * (-a[0] * cp - den * sp) / g;
            if (cp >= std::cos(80 * d2r)) roll += k * (a[1] * cr - a[2] * sr) / (g * cp);
        }
        bool quiet = lin != nullptr && linMax < stillAccel;
        for (int i = 0; i < 3 && quiet; ++i) quiet = std::fabs(graw[i] - bias[i]) < stillGyro;
        stillCount = quiet ? (stillCount < stillSamples ? stillCount + 1 : stillCount) : 0;
        if (stillCount >= stillSamples && biasShift) {
            for (int i = 0; i < 3; ++i) bias[i] += (graw[i] - bias[i]) / std::ldexp(1.0, (int)biasShift);
        }
        roll = wrapDeg(roll / d2r) * d2r;
        yaw = wrapDeg(yaw / d2r) * d2r;
    }
};

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 3) die("usage: est-replay SAMPLES.csv TRUTH.csv [--period-us N] [--calib N] [--reject-mg N] [--tau-ms N] [--csv OUT]", nullptr);
    unsigned period = 2000, calib = 512, rejectMg = 50, tauMs = 500;
    const char *csvOut = nullptr;
    for (int i = 3; i < argc; ++i) {
        const std::string a = argv[i];
        if (i + 1 >= argc) die("missing value for", argv[i]);
        char *end;
        const unsigned long v = std::strtoul(argv[i + 1], &end, 10);
        if (a == "--csv") {
            csvOut = argv[++i];
            continue;
        }
        if (*end) die("not a number", argv[i + 1]);
        if (a == "--period-us") period = (unsigned)v;
        else if (a == "--calib") calib = (unsigned)v;
        else if (a == "--reject-mg") rejectMg = (unsigned)v;
        else if (a == "--tau-ms") tauMs = (unsigned)v;
        else die("unknown option", argv[i]);
        ++i;
    }
    const auto srows = readCsv(argv[1], 8);
    const auto trows = readCsv(argv[2], 13);
    std::vector<Sample> s;
    for (const auto &r : srows) s.push_back({r[0], (int)r[1], (int)r[2], (int)r[3], (int)r[5], (int)r[6], (int)r[7]});
    std::vector<Truth> truth;
    for (const auto &r : trows) truth.push_back({r[0], r[1], r[2], r[3]});

    // First sample from which the ticks come at the period.
    const double T = period * 1e-6;
    size_t first = 0;
    while (first + 2 < s.size() &&
           !(std::fabs(s[first + 1].t - s[first].t - T) < T * 0.01 &&
             std::fabs(s[first + 2].t - s[first + 1].t - T) < T * 0.01)) {
        ++first;
    }
    if (s.size() < first + calib + 10) die("too few samples at that period", argv[1]);

    double mean[6] = {0, 0, 0, 0, 0, 0};
    for (size_t i = first; i < first + calib; ++i) {
        const int v[6] = {s[i].ax, s[i].ay, s[i].az, s[i].gx, s[i].gy, s[i].gz};
        for (int j = 0; j < 6; ++j) mean[j] += v[j];
    }
    int16_t off[3], gb[3];
    for (int j = 0; j < 3; ++j) {
        off[j] = (int16_t)std::lround(mean[j] / calib - (j == 2 ? 16384 : 0));
        gb[j] = (int16_t)std::lround(mean[3 + j] / calib);
    }

    EstimatorSettings es;
    es.samplePeriod_us = period;
    es.timeConstant_ms = (uint16_t)tauMs;
    es.rejectThreshold_mg = (uint16_t)rejectMg;
    AngleEstimator est;
    if (est.begin(es) != EstStatus::Ok) die("estimator settings refused", nullptr);

    FloatFilter ff;
    ff.T = T;
    ff.k = T / (tauMs * 1e-3 + T);
    ff.g = 16384;
    ff.gyroLsb = 131.0;
    ff.rejectG = rejectMg * 16.384;
    ff.rejectSamples = (unsigned)std::lround(es.rejectTimeout_ms * 1000.0 / period);
    ff.holdSamples = (unsigned)std::lround(es.rejectHold_ms * 1000.0 / period);
    ff.stillGyro = es.stillGyro_cdps * 1.31;
    ff.stillAccel = es.stillAccel_mg * 16.384;
    ff.stillSamples = (unsigned)std::lround(es.stillTime_ms * 1000.0 / period);
    unsigned sh = 1;
    const double bs = es.biasTimeConstant_s * 1e6 / period;
    while (sh < 20 && std::ldexp(1.0, (int)sh + 1) <= bs) ++sh;
    ff.biasShift = sh;

    FILE *out = csvOut ? std::fopen(csvOut, "w") : nullptr;
    if (out) std::fprintf(out, "t,roll,pitch,fixed_roll,fixed_pitch,float_roll,float_pitch\n");

    bool haveFeed = false;
    int32_t feed[3] = {0, 0, 0};
    double ffeed[3] = {0, 0, 0};
    double sf = 0, sd = 0, wf = 0, wd = 0;
    size_t n = 0, ti = 0;
    for (size_t i = first + calib; i < s.size(); ++i) {
        int16_t a[3] = {(int16_t)(s[i].ax - off[0]), (int16_t)(s[i].ay - off[1]), (int16_t)(s[i].az - off[2])};
        int16_t g[3] = {(int16_t)(s[i].gx - gb[0]), (int16_t)(s[i].gy - gb[1]), (int16_t)(s[i].gz - gb[2])};
        const uint8_t fl = est.update(a, g, haveFeed ? feed : nullptr);
        GcResult r;
        gcCompensate(r, GcMode::Exact, a[0], a[1], a[2], est.alpha(), est.beta(), 0, 16384);
        feed[0] = r.linear.x;
        feed[1] = r.linear.y;
        feed[2] = r.linear.z;
        haveFeed = (fl & EST_INITIALISING) == 0;

        const double ad[3] = {(double)a[0], (double)a[1], (double)a[2]};
        const double gd[3] = {(double)g[0], (double)g[1], (double)g[2]};
        const bool fInit = ff.init;
        ff.update(ad, gd, fInit ? nullptr : ffeed);
        {
            // Exact levelling in float: level = Ry(pitch) Rx(roll) f - g.
            const double sr = std::sin(ff.roll), cr = std::cos(ff.roll);
            const double sp = std::sin(ff.pitch), cp = std::cos(ff.pitch);
            const double y1 = cr * ad[1] - sr * ad[2], z1 = sr * ad[1] + cr * ad[2];
            ffeed[0] = cp * ad[0] + sp * z1;
            ffeed[1] = y1;
            ffeed[2] = -sp * ad[0] + cp * z1 - 16384.0;
        }
        while (ti + 1 < truth.size() && truth[ti].t < s[i].t - 1e-9) ++ti;
        if (std::fabs(truth[ti].t - s[i].t) > 1e-6) continue;
        const double fr = est.roll_cdeg() / 100.0, fp = est.pitch_cdeg() / 100.0;
        const double dr = ff.roll * 180 / M_PI, dp = ff.pitch * 180 / M_PI;
        const double e1 = wrapDeg(fr - truth[ti].roll), e2 = wrapDeg(fp - truth[ti].pitch);
        const double e3 = wrapDeg(dr - truth[ti].roll), e4 = wrapDeg(dp - truth[ti].pitch);
        sf += e1 * e1 + e2 * e2;
        sd += e3 * e3 + e4 * e4;
        wf = std::fmax(wf, std::fmax(std::fabs(e1), std::fabs(e2)));
        wd = std::fmax(wd, std::fmax(std::fabs(e3), std::fabs(e4)));
        n += 2;
        if (out) std::fprintf(out, "%.4f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f\n", s[i].t, truth[ti].roll, truth[ti].pitch, fr, fp, dr, dp);
    }
    if (out) std::fclose(out);
    if (!n) die("no sample matched a truth row", nullptr);
    const double rf = std::sqrt(sf / n), rd = std::sqrt(sd / n);
    std::printf("fixed_rms=%.4f fixed_worst=%.4f float_rms=%.4f float_worst=%.4f ratio=%.4f n=%zu\n",
                rf, wf, rd, wd, rd > 0 ? rf / rd : 0.0, n);
    return 0;
}
