// Bit-identity of the integrator at its limits: the same source runs on the
// ATmega328P (build/mpusim) and on the host (build/host-filter/
// integ_vectors_host); test/pipeline/test_integrator_identity.py compares
// the outputs byte for byte and checks that the int32 limits were reached.
//
// For sample periods from 125 us to 256 ms: pseudo-random runs of strong
// accelerations (to +-2^20 counts, beyond int16 as well) in two runs of
// 1,024 steps, turning heading, and rare still samples, long enough that velocity and position
// saturate at both signs; every 8th step and every step with a flag is
// printed: "s period step vx vy vz px py pz flags". Each run starts with a
// line "c period lsbPerG"; period 0 is a run before begin() (the zero
// gains).
//
// The settings take every form of the gains the AVR's assembly has
// (integrator.h): velocity shift 9..16 (1, 2, 20 ms at 16384), 1..8
// (256 ms at 16384 and 2048, 2048 us at 1), 0 (the clamped gain of 256 ms
// at 1), 17..32 (125 us at 16384: 19; 1 us at 42949: 28, the largest
// begin() can give), and position shift 17..32 and 33..35 (1 and 7 us).
#include <stdint.h>
#include "mpu6050gravity/integrator.h"

#ifdef __AVR__
#include "fw_support.h"
static void outC(char c) { fw_putc(c); }
static void outI(int32_t v) { fw_put_i32(v); }
#else
#include <stdio.h>
static void outC(char c) { putchar(c); }
static void outI(int32_t v) { printf("%ld", (long)v); }
#endif

static uint32_t g_rng = 0x6C078965UL;
static uint32_t rnd()
{
    // xorshift32 (Marsaglia 2003): 13, 17, 5.
    g_rng ^= g_rng << 13;
    g_rng ^= g_rng >> 17;
    g_rng ^= g_rng << 5;
    return g_rng;
}

static void sp(int32_t v)
{
    outC(' ');
    outI(v);
}

int main()
{
#ifdef __AVR__
    fw_uart_begin(1000000);
#endif
    static const uint32_t kPeriods[] = {0u, 125u, 1000u, 2000u, 20000u, 256000u, 256000u, 2048u, 256000u, 1u, 7u};
    static const uint16_t kLsb[] = {0u, 16384u, 16384u, 16384u, 16384u, 16384u, 2048u, 1u, 1u, 42949u, 16384u};
    static_assert(sizeof kPeriods / sizeof kPeriods[0] == sizeof kLsb / sizeof kLsb[0], "one scale a period");
    MotionIntegrator m;
    for (uint8_t k = 0; k < sizeof kPeriods / sizeof kPeriods[0]; ++k) {
        outC('c');
        sp((int32_t)kPeriods[k]);
        sp(kLsb[k]);
        outC('\n');
        if (kPeriods[k] != 0 && m.begin(kPeriods[k], kLsb[k]) != IntStatus::Ok) {
            outC('?');
            outC('\n');
            continue;
        }
        int32_t lin[3] = {0, 0, 0};
        bangle_t yaw = 0;
        for (uint16_t i = 0; i < 2048; ++i) {
            if ((i & 1023u) == 0) {
                // A new run: a strong acceleration of random sign on each
                // axis, one run in four beyond the int16 range.
                for (uint8_t a = 0; a < 3; ++a) {
                    const uint32_t r = rnd();
                    int32_t v = (int32_t)(r & 0x7FFFu) + 8000;
                    if (((r >> 16) & 3u) == 0) v *= 32;
                    // Z (not turned by the heading) alternates: up for the
                    // first run, down for the second, so at the longest
                    // period it reaches both limits.
                    const bool up = a == 2 ? (i >> 10) == 0 : ((r >> 20) & 1u) != 0;
                    lin[a] = up ? v : -v;
                }
            }
            yaw = (bangle_t)(yaw + (int16_t)(rnd() & 0x3FFu) - 0x200);
            const bool still = (rnd() & 1023u) == 0;
            const uint8_t f = m.update(lin, yaw, still);
            if ((i & 7u) == 0 || f) {
                outC('s');
                sp((int32_t)kPeriods[k]);
                sp(i);
                for (uint8_t a = 0; a < 3; ++a) sp(m.velocity_um_s(a));
                for (uint8_t a = 0; a < 3; ++a) sp(m.position_um(a));
                sp(f);
                outC('\n');
            }
        }
    }
    outC('d');
    outC('o');
    outC('n');
    outC('e');
    outC('\n');
#ifdef __AVR__
    fw_stop();
#endif
    return 0;
}
