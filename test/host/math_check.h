// Shared helpers of the host math tests (header only, so it links into no
// other test): PASS/FAIL lines for test/run.sh, a PRNG, the vectors reader.
#ifndef MATH_CHECK_H
#define MATH_CHECK_H

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <string>
#include <vector>

static int g_failed = 0;

// One check: "PASS name" or "FAIL name: why".
static inline bool check(const char *name, bool ok, const char *fmt = "", ...)
{
    if (ok) {
        printf("PASS %s\n", name);
    } else {
        ++g_failed;
        char why[512];
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(why, sizeof why, fmt, ap);
        va_end(ap);
        printf("FAIL %s: %s\n", name, why);
    }
    fflush(stdout);
    return ok;
}

static inline int finish() { return g_failed ? 1 : 0; }

// xorshift32: the same generator as the AVR firmware and gc-eval tests use.
struct Rng {
    uint32_t s;
    explicit Rng(uint32_t seed) : s(seed ? seed : 1) {}
    uint32_t next() { s ^= s << 13; s ^= s >> 17; s ^= s << 5; return s; }
    int16_t i16() { return (int16_t)(uint16_t)(next() >> 16); }
    // uniform integer in [lo, hi]
    int32_t range(int32_t lo, int32_t hi) { return lo + (int32_t)(next() % (uint32_t)(hi - lo + 1)); }
};

static const double kPi = 3.14159265358979323846;
static inline double bangleRad(int32_t a) { return (double)a * 2.0 * kPi / 65536.0; }
// Degrees to binary angle: round half away from zero of deg * 65536 / 360.
static inline int16_t degToBangle(double deg)
{
    double v = deg * 65536.0 / 360.0;
    long r = lround(v);
    return (int16_t)(uint16_t)(r & 0xFFFF);
}

// One row of test/data/vectors.csv (empty numeric fields are NAN).
struct VecRow {
    int id;
    std::string category;
    double ax, ay, az, alpha, beta, mu, xs, ys, zs, roll, pitch, yaw, lx, ly, lz, ex, ey, ez;
};

static inline std::vector<VecRow> readVectors(const char *path)
{
    std::vector<VecRow> rows;
    FILE *f = fopen(path, "r");
    if (!f) {
        printf("FAIL read_vectors: cannot open %s\n", path);
        exit(1);
    }
    char line[2048];
    int lineNo = 0;
    while (fgets(line, sizeof line, f)) {
        ++lineNo;
        if (lineNo == 1) continue;   // header
        std::vector<std::string> fields;
        std::string cur;
        for (char *p = line; *p && *p != '\n' && *p != '\r'; ++p) {
            if (*p == ',' && fields.size() < 20) { fields.push_back(cur); cur.clear(); }
            else cur += *p;
        }
        fields.push_back(cur);
        if (fields.size() != 21) {
            printf("FAIL read_vectors: %s:%d: %zu fields, expected 21\n", path, lineNo, fields.size());
            exit(1);
        }
        auto num = [&](int i) -> double {
            if (fields[i].empty()) return NAN;
            char *end;
            double v = strtod(fields[i].c_str(), &end);
            if (*end) {
                printf("FAIL read_vectors: %s:%d: field %d '%s' is not a number\n", path, lineNo,
                       i + 1, fields[i].c_str());
                exit(1);
            }
            return v;
        };
        VecRow r;
        r.id = (int)num(0);
        r.category = fields[1];
        r.ax = num(2); r.ay = num(3); r.az = num(4);
        r.alpha = num(5); r.beta = num(6); r.mu = num(7);
        r.xs = num(8); r.ys = num(9); r.zs = num(10);
        r.roll = num(11); r.pitch = num(12); r.yaw = num(13);
        r.lx = num(14); r.ly = num(15); r.lz = num(16);
        r.ex = num(17); r.ey = num(18); r.ez = num(19);
        rows.push_back(r);
    }
    fclose(f);
    return rows;
}

#endif
