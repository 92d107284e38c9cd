// Error bounds and edge cases of fixed_point.h against double precision.
#include "math_check.h"
#include "mpu6050gravity/fixed_point.h"

int main()
{
    // ---- sin/cos over all 65536 binary angles ----
    {
        double w15 = 0, w14 = 0, wmag = 0;
        int at15 = 0, at14 = 0, badSign = 0;
        for (int32_t a = -32768; a <= 32767; ++a) {
            const double r = bangleRad(a), s = sin(r), c = cos(r);
            q15l_t s15, c15;
            fxSinCosQ15((bangle_t)a, s15, c15);
            const double e15 = fmax(fabs(s15 - 32768 * s), fabs(c15 - 32768 * c));
            if (e15 > w15) { w15 = e15; at15 = a; }
            if (fxSinQ15((bangle_t)a) != s15 || fxCosQ15((bangle_t)a) != c15) badSign++;
            const double e14 = fmax(fabs(fxSinQ14((bangle_t)a) - 16384 * s), fabs(fxCosQ14((bangle_t)a) - 16384 * c));
            if (e14 > w14) { w14 = e14; at14 = a; }
            uint16_t sm, cm;
            const uint8_t neg = fxSinCosMag((bangle_t)a, sm, cm);
            wmag = fmax(wmag, fmax(fabs(sm - 32768 * fabs(s)), fabs(cm - 32768 * fabs(c))));
            if (((neg & FX_SIN_NEGATIVE) != 0) != (s15 < 0) && s15 != 0) badSign++;
            if (((neg & FX_COS_NEGATIVE) != 0) != (c15 < 0) && c15 != 0) badSign++;
        }
        printf("# sin/cos Q15 worst %.3f LSB (angle %d), Q14 worst %.3f LSB (angle %d)\n", w15, at15, w14, at14);
        check("sincos_q15_error_le_2lsb", w15 <= 2.0, "worst %.3f LSB at angle %d", w15, at15);
        check("sincos_q14_error_le_1_5lsb", w14 <= 1.5, "worst %.3f LSB at angle %d", w14, at14);
        check("sincos_mag_error_le_2lsb", wmag <= 2.0, "worst %.3f LSB", wmag);
        check("sincos_variants_agree", badSign == 0, "%d disagreements", badSign);
        const struct { bangle_t a; q15l_t s, c; } edge[] = {
            {0, 0, 32768}, {16384, 32768, 0}, {-16384, -32768, 0}, {INT16_MIN, 0, -32768}};
        int bad = 0;
        for (auto &e : edge) {
            q15l_t s, c;
            fxSinCosQ15(e.a, s, c);
            if (s != e.s || c != e.c) {
                ++bad;
                printf("# angle %d: sin %ld cos %ld, want %ld %ld\n", e.a, (long)s, (long)c, (long)e.s, (long)e.c);
            }
        }
        check("sincos_exact_at_quadrants", bad == 0, "%d of 4 edge angles wrong", bad);
        check("sincos_q14_exact_at_90", fxSinQ14(16384) == 16384 && fxCosQ14(INT16_MIN) == -16384 &&
                                            fxSinQ14(-16384) == -16384,
              "sinQ14(90)=%d cosQ14(180)=%d sinQ14(-90)=%d", fxSinQ14(16384), fxCosQ14(INT16_MIN), fxSinQ14(-16384));
    }

    // ---- 1/sqrt: dense sweep of the whole uint32 range, every normalisation ----
    {
        double worst = 0;
        uint32_t at = 0;
        int badRange = 0;
        uint64_t n = 0;
        for (uint64_t x = 1; x <= 0xFFFFFFFFull; x += (x >> 12) + 1) {
            int8_t sh;
            const uint16_t y = fxRsqrt((uint32_t)x, sh);
            if (y < 32768u || sh < -1 || sh > 15) ++badRange;
            const double ref = 1.0 / sqrt((double)x / 1073741824.0);
            const double got = y / 32768.0 * ldexp(1.0, sh);
            const double e = fabs(got / ref - 1.0) * 32768.0;   // in LSB of the mantissa (at 1.0)
            if (e > worst) { worst = e; at = (uint32_t)x; }
            ++n;
        }
        // and every value near the normalisation boundaries
        for (uint32_t b : {0x10000000u, 0x40000000u, 0x04000000u, 4u, 1u, 0xFFFFFFFFu}) {
            for (int d = -64; d <= 64; ++d) {
                const uint32_t x = b + (uint32_t)d;
                if (x == 0 || (d < 0 && x > b) || (d > 0 && x < b)) continue;
                int8_t sh;
                const uint16_t y = fxRsqrt(x, sh);
                const double e = fabs(y / 32768.0 * ldexp(1.0, sh) * sqrt((double)x / 1073741824.0) - 1.0) * 32768.0;
                if (e > worst) { worst = e; at = x; }
            }
        }
        printf("# rsqrt worst %.3f LSB (relative %.2e) at x=%lu over %llu inputs\n", worst, worst / 32768, (unsigned long)at,
               (unsigned long long)n);
        check("rsqrt_error_le_2lsb", worst <= 2.0, "worst %.3f LSB at x=%lu", worst, (unsigned long)at);
        check("rsqrt_output_range", badRange == 0, "%d outputs outside [32768, 65535] or shift outside [-1, 15]", badRange);
        int8_t sh = 99;
        const uint16_t y0 = fxRsqrt(0, sh);
        check("rsqrt_zero_reports_zero", y0 == 0 && sh == 0, "fxRsqrt(0) = %u shift %d", y0, sh);
        const uint16_t y1 = fxRsqrt(0x40000000u, sh);
        check("rsqrt_one_exact", y1 == 32768 && sh == 0, "fxRsqrt(1.0) = %u shift %d", y1, sh);
    }

    // ---- atan2: all directions on circles of several radii, and edges ----
    {
        double worst = 0;
        char where[128] = "";
        const double radii[] = {1, 3, 100, 16384, 32767, 1e6, 2147483647.0};
        for (double rad : radii) {
            for (int k = 0; k < 65536; k += (rad < 10 ? 64 : 1)) {
                const double t = bangleRad(k - 32768);
                const int32_t x = (int32_t)llround(rad * cos(t)), y = (int32_t)llround(rad * sin(t));
                if (x == 0 && y == 0) continue;
                const double ref = atan2((double)y, (double)x) * 65536.0 / (2 * kPi);
                double e = fabs(fxAtan2(y, x) - ref);
                if (e > 32768) e = fabs(e - 65536);   // +-180 deg are the same angle
                if (e > worst) { worst = e; snprintf(where, sizeof where, "y=%ld x=%ld", (long)y, (long)x); }
            }
        }
        Rng rng(5);
        for (int i = 0; i < 200000; ++i) {
            const int32_t y = (int32_t)rng.next(), x = (int32_t)rng.next();
            const double ref = atan2((double)y, (double)x) * 65536.0 / (2 * kPi);
            double e = fabs(fxAtan2(y, x) - ref);
            if (e > 32768) e = fabs(e - 65536);
            if (e > worst) { worst = e; snprintf(where, sizeof where, "y=%ld x=%ld", (long)y, (long)x); }
        }
        printf("# atan2 worst %.3f units (%.4f deg) at %s\n", worst, worst * 360 / 65536, where);
        check("atan2_error_le_2units", worst <= 2.0, "worst %.3f units at %s", worst, where);
        check("atan2_axes_exact", fxAtan2(0, 5) == 0 && fxAtan2(5, 0) == 16384 && fxAtan2(0, -5) == INT16_MIN &&
                                      fxAtan2(-5, 0) == -16384 && fxAtan2(7, 7) == 8192 && fxAtan2(-7, -7) == -24576,
              "got %d %d %d %d %d %d", fxAtan2(0, 5), fxAtan2(5, 0), fxAtan2(0, -5), fxAtan2(-5, 0), fxAtan2(7, 7),
              fxAtan2(-7, -7));
        check("atan2_int32_min", fxAtan2(INT32_MIN, 0) == -16384 && fxAtan2(0, INT32_MIN) == INT16_MIN &&
                                     fxAtan2(INT32_MIN, INT32_MIN) == -24576,
              "got %d %d %d", fxAtan2(INT32_MIN, 0), fxAtan2(0, INT32_MIN), fxAtan2(INT32_MIN, INT32_MIN));
        check("atan2_origin_zero", fxAtan2(0, 0) == 0, "atan2(0,0) = %d", fxAtan2(0, 0));
    }

    // ---- angle conversions ----
    {
        int bad = 0;
        char why[128] = "";
        for (int32_t cd = -40000; cd <= 40000; ++cd) {
            // exact reference: nearest integer of cd * 65536 / 36000 modulo 65536
            long long num = (long long)cd * 65536;
            long long q = (num >= 0) ? (num + 18000) / 36000 : -((-num + 18000) / 36000);
            const int16_t want = (int16_t)(uint16_t)(q & 0xFFFF);
            if (fxAngleFromCentideg(cd) != want) {
                if (!bad) snprintf(why, sizeof why, "%ld cdeg -> %d, want %d", (long)cd, fxAngleFromCentideg(cd), want);
                ++bad;
            }
        }
        for (int32_t cd : {INT32_MAX, INT32_MIN, 36000 * 1000 + 4500, -36000 * 59000 - 9000}) {
            long long m = ((long long)cd % 36000 + 36000) % 36000;
            long long q = (m * 65536 + 18000) / 36000;
            const int16_t want = (int16_t)(uint16_t)(q & 0xFFFF);
            if (fxAngleFromCentideg(cd) != want) {
                ++bad;
                snprintf(why, sizeof why, "%ld cdeg -> %d, want %d", (long)cd, fxAngleFromCentideg(cd), want);
            }
        }
        check("angle_from_centideg_rounded_and_wrapped", bad == 0, "%d wrong, e.g. %s", bad, why);
        bad = 0;
        for (int32_t a = -32768; a <= 32767; ++a) {
            const long long n = (long long)a * 36000;
            const long long want = (n >= 0) ? (n + 32768) / 65536 : -((-n - 32768 + 65535) / 65536);   // floor(n/65536 + 1/2)
            if (fxAngleToCentideg((bangle_t)a) != want) {
                if (!bad) snprintf(why, sizeof why, "%ld -> %d, want %lld", (long)a, fxAngleToCentideg((bangle_t)a), want);
                ++bad;
            }
        }
        check("angle_to_centideg_rounded", bad == 0, "%d wrong, e.g. %s", bad, why);
        check("angle_to_centideg_range", fxAngleToCentideg(INT16_MIN) == -18000 && fxAngleToCentideg(32767) == 17999 &&
                                             fxAngleToCentideg(16384) == 9000,
              "%d %d %d", fxAngleToCentideg(INT16_MIN), fxAngleToCentideg(32767), fxAngleToCentideg(16384));
        check("angle_85deg_is_15474", fxAngleFromCentideg(8500) == 15474, "85 deg -> %d", fxAngleFromCentideg(8500));
    }

    // ---- saturating arithmetic ----
    {
        uint8_t sat = 0;
        check("sat16_in_range_no_flag", fxSat16(-32768, sat) == -32768 && fxSat16(32767, sat) == 32767 && sat == 0,
              "flag 0x%02x", sat);
        check("sat16_clamps_with_flag", fxSat16(32768, sat) == 32767 && sat == FX_SATURATED, "flag 0x%02x", sat);
        {
            uint8_t s1 = 0, s2 = 0, s3 = 0;
            const int16_t r1 = fxAddSat16(30000, 30000, s1), r2 = fxAddSat16(-30000, -30000, s2),
                          r3 = fxAddSat16(-1, 1, s3);
            check("addsat16", r1 == 32767 && s1 && r2 == -32768 && s2 && r3 == 0 && !s3,
                  "%d/%d %d/%d %d/%d", r1, s1, r2, s2, r3, s3);
            uint8_t t1 = 0, t2 = 0, t3 = 0, t4 = 0;
            const int32_t q1 = fxAddSat32(INT32_MAX, 1, t1), q2 = fxAddSat32(INT32_MIN, -1, t2),
                          q3 = fxAddSat32(INT32_MAX, INT32_MIN, t3), q4 = fxAddSat32(INT32_MIN, INT32_MIN, t4);
            check("addsat32_edges", q1 == INT32_MAX && t1 && q2 == INT32_MIN && t2 && q3 == -1 && !t3 &&
                                        q4 == INT32_MIN && t4,
                  "%ld/%d %ld/%d %ld/%d %ld/%d", (long)q1, t1, (long)q2, t2, (long)q3, t3, (long)q4, t4);
        }
        // random against int64
        Rng rng(8);
        int bad = 0;
        for (int i = 0; i < 200000; ++i) {
            const int32_t a = (int32_t)rng.next(), b = (int32_t)rng.next();
            const int16_t c = rng.i16(), d = rng.i16(), e = rng.i16();
            uint8_t s1 = 0, s2 = 0, s3 = 0;
            long long w = (long long)a + b;
            long long wc = w > INT32_MAX ? INT32_MAX : w < INT32_MIN ? INT32_MIN : w;
            if (fxAddSat32(a, b, s1) != wc || (s1 != 0) != (w != wc)) ++bad;
            w = (long long)a + (long long)c * d;
            wc = w > INT32_MAX ? INT32_MAX : w < INT32_MIN ? INT32_MIN : w;
            if (fxMacSat32(a, c, d, s2) != wc || (s2 != 0) != (w != wc)) ++bad;
            long long p = (long long)d * e + 8192;
            p = (p >= 0) ? p / 16384 : -((-p + 16383) / 16384);
            w = c + p;
            wc = w > 32767 ? 32767 : w < -32768 ? -32768 : w;
            if (fxMacQ14Sat16(c, d, e, s3) != wc || (s3 != 0) != (w != wc)) ++bad;
            uint8_t s4 = 0;
            wc = p > 32767 ? 32767 : p < -32768 ? -32768 : p;
            if (fxMulQ14Sat(d, e, s4) != wc || (s4 != 0) != (p != wc)) ++bad;
        }
        check("saturating_ops_vs_int64", bad == 0, "%d of 800000 results or flags wrong", bad);
        sat = 0;
        const int16_t m4 = fxMulQ14Sat(INT16_MIN, INT16_MIN, sat);
        check("mulq14_saturates", m4 == 32767 && sat, "(-2)*(-2) gave %d flag %d", m4, sat);
    }
    return finish();
}
