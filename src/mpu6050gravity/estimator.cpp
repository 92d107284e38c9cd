// Complementary-filter angle estimator (see estimator.h).
#include "estimator.h"
#include "fixed_mul.h"
#include <stddef.h>

#ifdef __AVR__
#include <avr/pgmspace.h>
#define EST_RD16(p) pgm_read_word(p)
#else
#define PROGMEM
#define EST_RD16(p) (*(p))
#endif

// sec(theta) in Q12 for theta = k * 90/256 deg, k = 0..256, clamped at 85
// deg, rounded (printed by tools/gen_sec_table.py; test/pipeline/
// test_tables.py compares the two). Linear interpolation between entries
// is within 0.13 % of the secant at 85 deg (h^2/8 sec'' with h = 0.35 deg)
// and far closer below: the secant needs no square root or division per
// sample.
extern "C" __attribute__((used, externally_visible)) const uint16_t kSecQ12[257] PROGMEM = {
    4096, 4096, 4096, 4097, 4097, 4098, 4099, 4100, 4101, 4102, 4104, 4105,
    4107, 4109, 4111, 4113, 4116, 4118, 4121, 4124, 4127, 4130, 4134, 4137,
    4141, 4145, 4149, 4153, 4157, 4162, 4166, 4171, 4176, 4181, 4187, 4192,
    4198, 4204, 4210, 4216, 4223, 4229, 4236, 4243, 4250, 4257, 4265, 4272,
    4280, 4288, 4297, 4305, 4314, 4323, 4332, 4341, 4350, 4360, 4370, 4380,
    4390, 4401, 4411, 4422, 4433, 4445, 4456, 4468, 4480, 4493, 4505, 4518,
    4531, 4544, 4558, 4572, 4586, 4600, 4614, 4629, 4644, 4660, 4675, 4691,
    4708, 4724, 4741, 4758, 4775, 4793, 4811, 4830, 4848, 4867, 4887, 4906,
    4926, 4947, 4967, 4988, 5010, 5032, 5054, 5077, 5100, 5123, 5147, 5171,
    5196, 5221, 5246, 5272, 5299, 5326, 5353, 5381, 5409, 5438, 5468, 5498,
    5528, 5559, 5591, 5623, 5656, 5689, 5723, 5757, 5793, 5828, 5865, 5902,
    5940, 5979, 6018, 6058, 6099, 6141, 6183, 6227, 6271, 6316, 6362, 6409,
    6457, 6505, 6555, 6606, 6658, 6711, 6765, 6820, 6876, 6933, 6992, 7052,
    7113, 7176, 7240, 7306, 7373, 7441, 7511, 7583, 7656, 7731, 7808, 7887,
    7967, 8050, 8134, 8221, 8310, 8401, 8495, 8591, 8689, 8790, 8894, 9001,
    9110, 9223, 9338, 9458, 9580, 9706, 9836, 9970, 10108, 10250, 10396, 10547,
    10703, 10865, 11031, 11203, 11381, 11565, 11756, 11954, 12158, 12371, 12591, 12820,
    13058, 13305, 13563, 13831, 14110, 14402, 14706, 15025, 15357, 15706, 16071, 16455,
    16857, 17281, 17727, 18198, 18695, 19220, 19777, 20368, 20995, 21664, 22378, 23141,
    23959, 24837, 25784, 26807, 27915, 29120, 30435, 31876, 33461, 35214, 37161, 39339,
    41789, 44566, 46996, 46996, 46996, 46996, 46996, 46996, 46996, 46996, 46996, 46996,
    46996, 46996, 46996, 46996, 46996,

};
// C linkage, `used, externally_visible`: the assembly step below reads the
// table by its symbol, which link-time optimisation cannot see.

namespace {

// 90 and 180 deg in 2^32-per-turn units.
const uint32_t kAngle90 = 0x40000000UL;
const uint32_t kAngle180 = 0x80000000UL;
// cos(80 deg) in Q14: above 80 deg of pitch the accelerometer's roll (from
// two small components) is not used.
const q14_t kCos80 = 2845;
// 85 deg as a binary angle: past it the secant is clamped and the estimate
// flagged (EST_GIMBAL).
const bangle_t GIMBAL_LIMIT = 15474;


// sec(|pitch|) in Q12 from the table: |a| in [0, 16384] (binary angle).
// Both targets: refreshTrig() uses it (and the C step on the host).
uint16_t secQ12(bangle_t pitch)
{
    const uint16_t u = (uint16_t)(pitch < 0 ? -(int32_t)pitch : pitch);   // 0..16384
    const uint16_t i = u >> 6;                                           // 0..256
    if (i >= 256) return EST_RD16(&kSecQ12[256]);
    // Entries i and i + 1 in one 4-byte flash read.
    const uint32_t pair = fxTablePair(&kSecQ12[i]);
    const uint16_t s0 = (uint16_t)pair;
    const uint16_t s1 = (uint16_t)(pair >> 16);
    // round((s1 - s0) f / 64) with the 6-bit fraction f = u & 63: (s1 - s0)
    // reaches 2,500 near 85 deg, so the product needs more than 16 bits (a
    // 16-bit product here once wrapped on the AVR and not on the host:
    // caught by the identity test). As (d 4f + 128) >> 8 = (d f + 32) >> 6
    // it is one 16x8-bit product and a byte move (fxMulHi8), 4f <= 252.
    return (uint16_t)(s0 + fxMulHi8((uint16_t)(s1 - s0), (uint8_t)((uint8_t)u << 2)));
}

// sin and cos in Q14 from one table walk, rounded as fxSinQ14/fxCosQ14
// round: (Q15 + 1) >> 1. On the magnitude m <= 32768 in 16 bits: (m + 1)
// >> 1 for a positive value and -(m >> 1) for a negative one (floor((1 -
// m) / 2) = -floor(m / 2)), the same bits as the signed 32-bit form and a
// third of its cycles.
inline __attribute__((always_inline)) q14_t q14FromMag(uint16_t m, bool negative)
{
    return negative ? (q14_t)-(int16_t)(m >> 1) : (q14_t)((uint16_t)(m + 1u) >> 1);
}

// The same through the callable walk (fxSinCosMag): initFromAccel() and the
// host's C step (the AVR's assembly step has its own, inline).
void sinCosQ14Walk(bangle_t a, q14_t &s, q14_t &c)
{
    uint16_t sm, cm;
    const uint8_t neg = fxSinCosMag(a, sm, cm);
    s = q14FromMag(sm, (neg & FX_SIN_NEGATIVE) != 0);
    c = q14FromMag(cm, (neg & FX_COS_NEGATIVE) != 0);
}

#ifndef __AVR__
// The C form's helpers (the AVR runs the assembly step).

int32_t absSat(int32_t v) { return v < 0 ? (v == INT32_MIN ? INT32_MAX : -v) : v; }

// round(a * sec / 2^16), halves up, for any int32 a and a Q12 secant: the
// shift-16 case of fxMulGain inline (the library call costs a frame), the
// same bits.
inline __attribute__((always_inline)) int32_t mulSec(int32_t a, uint16_t sec)
{
    const int16_t hi = (int16_t)((uint32_t)a >> 16);
    const uint16_t lo = (uint16_t)a;
    return fxMulSU(hi, sec) + (int32_t)((fxMulUU(lo, sec) + 32768u) >> 16);
}

// round(a * b / 2^14), halves up: fxMulQ14 inline, without its saturation
// (the same bits while |a b| / 2^14 < 2^31). For the roll rate: |yaw rate|
// <= sqrt(2) 32767 2^14 (q sin roll + r cos roll, Q14) x 46996 / 2^16 (the
// largest secant, Q12) < 5.5e8 in Q10, times a Q14 sine: far inside.
inline __attribute__((always_inline)) int32_t mulQ14(int32_t a, int16_t b)
{
    const int16_t hi = (int16_t)((uint32_t)a >> 16);
    const uint16_t lo = (uint16_t)a;
    const int32_t x = fxMulSU(b, lo) + 8192;   // |lo b| + 2^13 < 2^31
    // floor(x / 2^14) = 4 floor(x / 2^16) + floor((x mod 2^16) / 2^14).
    return (fxMulSS(hi, b) + (x >> 16)) * 4 + (int32_t)((uint16_t)x >> 14);
}

#endif

// A binary angle of 65536 per turn as 2^32 per turn.
uint32_t widen(bangle_t a) { return (uint32_t)(uint16_t)a << 16; }

// Settings -> counts: value * lsb / divisor, rounded, for set-up only.
int32_t scaleSetting(uint32_t value, uint32_t lsb, uint32_t divisor)
{
    return (int32_t)((value * lsb + divisor / 2) / divisor);
}

}  // namespace

// The values the steps of one update() share: the body rates, flags, the
// arguments. The C form keeps it on its stack; the assembly step too, at
// these offsets (AVR; checked in update()): w 0, flags 6, use 7, a 8,
// lin 10, g 12, quietAccel 14.
struct EstKinIO {
    int16_t w[3];              // body rates p, q, r, counts, bias removed
    uint8_t flags;             // EST_GYRO_SATURATED, EST_GIMBAL (pitch before the step)
    uint8_t use;               // 1 = correct the tilt from the accelerometer
    const int16_t *a;          // in: update()'s arguments
    const int32_t *lin;
    const int16_t *g;
    uint8_t quietAccel;        // 1 = lin given and below the stillness threshold (assembly: and the rates)
};

#ifndef __AVR__
namespace {

// The C form (the host's; est_step is its assembly twin): see the
// comments of the assembly for the formulas. sr, cr, sp: Q14; sec: Q12.
void kinematicsC(uint32_t *state, const int16_t w[3], q14_t sr, q14_t cr, q14_t sp, uint16_t sec,
                 FxGain rateGain)
{
    // Euler-angle kinematics of R = Rz(yaw) Ry(pitch) Rx(roll):
    //   yaw'   = (q sin roll + r cos roll) / cos pitch
    //   roll'  = p + sin pitch * yaw'
    //   pitch' = q cos roll - r sin roll
    // Rates in Q10 counts (1/1024 count): the secant reaches 11.5, so Q14
    // would overflow an int32 near the gimbal point at full-scale rates.
    // t = q sin roll + r cos roll, an exact 16x16-bit sum in Q14.
    const int32_t t = fxMulSS(w[1], sr) + fxMulSS(w[2], cr);
    // yaw' = t sec: Q14 x Q12 / 2^16 = Q10.
    const int32_t yawRate = mulSec(t, sec);
    const int32_t rollRate = (int32_t)w[0] * 1024 + mulQ14(yawRate, sp);   // * 1024: a left shift of a negative value is undefined
    const int32_t pitchRate = (fxMulSS(w[1], cr) - fxMulSS(w[2], sr)) >> 4;
    state[0] += (uint32_t)fxMulGain(rollRate, rateGain);
    state[1] += (uint32_t)fxMulGain(pitchRate, rateGain);
    state[2] += (uint32_t)fxMulGain(yawRate, rateGain);
}

}  // namespace
#endif

#ifdef __AVR__
// Pieces of est_step used more than once, inline (a call and return cost 7
// cycles). EK_QSIN: r25:r24 = x in [0, 16384] -> r23:r22 = fxQuarterSin(x)
// (Q15): entry x >> 7 and fraction 2 (x & 127) from one LSL/ROL, the entry
// pair by LPM Z+, s0 + ((s1 - s0) 2f + 128) >> 8 (fxMulHi8); clobbers
// r18-r21, Z. EK_MULSS: r23:r22 x r21:r20 signed -> r27..r24 (fxMulSS);
// clobbers r19.
#define EK_QSIN                                                                        \
    "lsl  r24\n\t"                                                                     \
    "rol  r25\n\t"                                                                     \
    "ldi  r30, lo8(fx_sin_table)\n\t"                                                  \
    "ldi  r31, hi8(fx_sin_table)\n\t"                                                  \
    "add  r30, r25\n\t"                                                                \
    "adc  r31, r1\n\t"                                                                 \
    "add  r30, r25\n\t"                                                                \
    "adc  r31, r1\n\t"                                                                 \
    "lpm  r18, Z+\n\t"                                                                 \
    "lpm  r19, Z+\n\t"                                                                 \
    "lpm  r20, Z+\n\t"                                                                 \
    "lpm  r21, Z\n\t"                                                                  \
    "sub  r20, r18\n\t"                                                                \
    "sbc  r21, r19\n\t"                                                                \
    "mul  r20, r24\n\t"                                                                \
    "lsl  r0\n\t"                                                                      \
    "mov  r22, r1\n\t"                                                                 \
    "clr  r23\n\t"                                                                     \
    "adc  r22, r23\n\t"                                                                \
    "adc  r23, r23\n\t"                                                                \
    "mul  r21, r24\n\t"                                                                \
    "add  r22, r0\n\t"                                                                 \
    "adc  r23, r1\n\t"                                                                 \
    "clr  r1\n\t"                                                                      \
    "add  r22, r18\n\t"                                                                \
    "adc  r23, r19\n\t"
// EK_MUL32: a = r25..r22 (signed) x m = r21:r20 (unsigned): bytes 1..5 of
// the 48-bit product in r11 (byte 1) and r15..r12 (bytes 5..2), r10 = 0.
// Byte 0 is not formed: it never carries. Eight MULs of the unsigned bytes
// (the first two added into bytes 1..3 cannot carry out of byte 3: at most
// 254 + 65025 (256 + 2) < 2^24), then m 2^32 off for a negative a.
#define EK_MUL32                                                                       \
    "clr  r10\n\t"                                                                     \
    "mul  r22, r20\n\t"                                                                \
    "mov  r11, r1\n\t"                                                                 \
    "mul  r23, r21\n\t"                                                                \
    "movw r12, r0\n\t"                                                                 \
    "mul  r25, r21\n\t"                                                                \
    "movw r14, r0\n\t"                                                                 \
    "mul  r22, r21\n\t"                                                                \
    "add  r11, r0\n\t"                                                                 \
    "adc  r12, r1\n\t"                                                                 \
    "adc  r13, r10\n\t"                                                                \
    "mul  r23, r20\n\t"                                                                \
    "add  r11, r0\n\t"                                                                 \
    "adc  r12, r1\n\t"                                                                 \
    "adc  r13, r10\n\t"                                                                \
    "mul  r24, r20\n\t"                                                                \
    "add  r12, r0\n\t"                                                                 \
    "adc  r13, r1\n\t"                                                                 \
    "adc  r14, r10\n\t"                                                                \
    "adc  r15, r10\n\t"                                                                \
    "mul  r24, r21\n\t"                                                                \
    "add  r13, r0\n\t"                                                                 \
    "adc  r14, r1\n\t"                                                                 \
    "adc  r15, r10\n\t"                                                                \
    "mul  r25, r20\n\t"                                                                \
    "add  r13, r0\n\t"                                                                 \
    "adc  r14, r1\n\t"                                                                 \
    "adc  r15, r10\n\t"                                                                \
    "clr  r1\n\t"                                                                      \
    "sbrs r25, 7\n\t"                                                                  \
    "rjmp 9f\n\t"                                                                      \
    "sub  r14, r20\n\t"                                                                \
    "sbc  r15, r21\n"                                                                  \
    "9:\n\t"

// EK_RATE: X = g, Z = a BiasStep: r25:r24 = the body rate, both pointers
// advanced; EST_GYRO_SATURATED into r2; clobbers r18-r23. As the C loop of
// stepC: saturated when g + 32767 >= 65534 (g = INT16_MAX or INT16_MIN);
// acc += frac, its carry subtracts one more count; g - whole wrapped (V)
// clamps on the side of g (N then has the wrong sign); the carry's
// decrement wrapping from INT16_MIN, or a result of INT16_MIN, gives
// -INT16_MAX.
#define EK_RATE \
    "ld   r24, X+\n\t" \
    "ld   r25, X+\n\t" \
    "movw r18, r24\n\t" \
    "subi r18, 0x01\n\t" \
    "sbci r19, 0x80\n\t" \
    "subi r18, 0xFE\n\t" \
    "sbci r19, 0xFF\n\t" \
    "brcs 1f\n\t" \
    "ldi  r18, 0x20\n\t" \
    "or   r2, r18\n" \
    "1:\n\t" \
    "ld   r20, Z+\n\t" \
    "ld   r21, Z+\n\t" \
    "ld   r22, Z+\n\t" \
    "ld   r23, Z\n\t" \
    "clr  r19\n\t" \
    "add  r23, r22\n\t" \
    "rol  r19\n\t" \
    "st   Z+, r23\n\t" \
    "sub  r24, r20\n\t" \
    "sbc  r25, r21\n\t" \
    "brvs 3f\n\t" \
    "sbrs r19, 0\n\t" \
    "rjmp 2f\n\t" \
    "subi r24, 1\n\t" \
    "sbci r25, 0\n\t" \
    "brvs 4f\n" \
    "2:\n\t" \
    "cpi  r24, 0\n\t" \
    "ldi  r18, 0x80\n\t" \
    "cpc  r25, r18\n\t" \
    "brne 5f\n" \
    "4:\n\t" \
    "ldi  r24, 0x01\n\t" \
    "ldi  r25, 0x80\n\t" \
    "rjmp 5f\n\t" \
    "3:\n\t" \
    "ldi  r24, 0xFF\n\t" \
    "ldi  r25, 0x7F\n\t" \
    "brmi 5f\n\t" \
    "ldi  r24, 0x01\n\t" \
    "ldi  r25, 0x80\n" \
    "5:\n\t"

// EK_RATE_QUIET(LO, HI): EK_RATE, the rate stored at Y+LO, Y+HI, and the
// stillness test while it is in registers: r3 (quiet) cleared when
// |rate| >= stillGyro_ (r5:r4); skipped once r3 is clear.
#define EK_RATE_QUIET(LO, HI)                                                   \
    EK_RATE                                                                   \
    "std  Y+" LO ", r24\n\t"                                                  \
    "std  Y+" HI ", r25\n\t"                                                  \
    "tst  r3\n\t"                                                             \
    "breq 7f\n\t"                                                             \
    "movw r18, r24\n\t"                                                       \
    "sbrs r19, 7\n\t"                                                         \
    "rjmp 6f\n\t"                                                             \
    "neg  r19\n\t"                                                            \
    "neg  r18\n\t"                                                            \
    "sbc  r19, r1\n"                                                          \
    "6:\n\t"                                                                  \
    "cp   r18, r4\n\t"                                                        \
    "cpc  r19, r5\n\t"                                                        \
    "brlo 7f\n\t"                                                             \
    "clr  r3\n"                                                               \
    "7:\n\t"

// EK_GAIN: a = r25..r22 x m = r21:r20 (EK_MUL32), round(bytes 5..2 /
// 2^s2), halves up, s2 = r19 >= 1: the shift leaves the last bit out in C,
// which is added back (fxMulGainShr: floor(t / 2^s2) + bit s2 - 1 of t);
// the result is added to the 32-bit word at X, X advances by 4.
#define EK_GAIN                                                                        \
    EK_MUL32                                                                           \
    "mov  r18, r19\n"                                                                  \
    "8:\n\t"                                                                           \
    "asr  r15\n\t"                                                                     \
    "ror  r14\n\t"                                                                     \
    "ror  r13\n\t"                                                                     \
    "ror  r12\n\t"                                                                     \
    "dec  r18\n\t"                                                                     \
    "brne 8b\n\t"                                                                      \
    EK_ADDX
// EK_ADDX: r15..r12 + C added to the 32-bit word at X, X advances by 4.
#define EK_ADDX                                                                        \
    "adc  r12, r10\n\t"                                                                \
    "adc  r13, r10\n\t"                                                                \
    "adc  r14, r10\n\t"                                                                \
    "adc  r15, r10\n\t"                                                                \
    "ld   r18, X\n\t"                                                                  \
    "add  r18, r12\n\t"                                                                \
    "st   X+, r18\n\t"                                                                 \
    "ld   r18, X\n\t"                                                                  \
    "adc  r18, r13\n\t"                                                                \
    "st   X+, r18\n\t"                                                                 \
    "ld   r18, X\n\t"                                                                  \
    "adc  r18, r14\n\t"                                                                \
    "st   X+, r18\n\t"                                                                 \
    "ld   r18, X\n\t"                                                                  \
    "adc  r18, r15\n\t"                                                                \
    "st   X+, r18\n\t"

// EK_SINCOS: r25:r24 = binary angle -> r15:r14 = sin, r13:r12 = cos in
// Q14, as sinCosQ14Walk: x = the angle within its quadrant (bits 15..14), sin x
// and cos x = sin(90 deg - x) by EK_QSIN, swapped in an odd quadrant; sin
// is negative in quadrants 2, 3 (bit 7), cos in 1, 2 (bit 7 xor bit 6);
// the Q15 magnitude m becomes (m + 1) >> 1, or -(m >> 1) when negative
// (q14FromMag). Clobbers r10, r11, r18-r25, Z.
#define EK_SINCOS \
    "mov  r11, r25\n\t" \
    "andi r25, 0x3F\n\t" \
    "movw r12, r24\n\t" \
    EK_QSIN \
    "movw r14, r22\n\t" \
    "ldi  r24, 0\n\t" \
    "ldi  r25, 0x40\n\t" \
    "sub  r24, r12\n\t" \
    "sbc  r25, r13\n\t" \
    EK_QSIN \
    "movw r12, r22\n\t" \
    "sbrs r11, 6\n\t" \
    "rjmp 1f\n\t" \
    "movw r12, r14\n\t" \
    "movw r14, r22\n" \
    "1:\n\t" \
    "mov  r10, r11\n\t" \
    "lsl  r10\n\t" \
    "eor  r10, r11\n\t" \
    "lsr  r15\n\t" \
    "ror  r14\n\t" \
    "sbrs r11, 7\n\t" \
    "rjmp 2f\n\t" \
    "neg  r15\n\t" \
    "neg  r14\n\t" \
    "sbc  r15, r1\n\t" \
    "rjmp 3f\n" \
    "2:\n\t" \
    "adc  r14, r1\n\t" \
    "adc  r15, r1\n" \
    "3:\n\t" \
    "lsr  r13\n\t" \
    "ror  r12\n\t" \
    "sbrs r10, 7\n\t" \
    "rjmp 4f\n\t" \
    "neg  r13\n\t" \
    "neg  r12\n\t" \
    "sbc  r13, r1\n\t" \
    "rjmp 7f\n\t" \
    "4:\n\t" \
    "adc  r12, r1\n\t" \
    "adc  r13, r1\n\t" \
    "7:\n\t"

// EK_NEG32: r25..r22 = -(r25..r22), two's complement (INT32_MIN stays).
#define EK_NEG32 \
    "com  r25\n\t" \
    "com  r24\n\t" \
    "com  r23\n\t" \
    "neg  r22\n\t" \
    "sbci r23, 0xFF\n\t" \
    "sbci r24, 0xFF\n\t" \
    "sbci r25, 0xFF\n\t"

// EK_ABS_PITCH: Z = &roll_: r25:r24 = |pitch| as a 16-bit binary angle
// (-180 deg, 0x8000, stays 0x8000: unsigned, beyond every limit).
#define EK_ABS_PITCH \
    "ldd  r24, Z+6\n\t" \
    "ldd  r25, Z+7\n\t" \
    "sbrs r25, 7\n\t" \
    "rjmp 1f\n\t" \
    "neg  r25\n\t" \
    "neg  r24\n\t" \
    "sbc  r25, r1\n" \
    "1:\n\t"

#define EK_MULSS                                                                       \
    "clr  r19\n\t"                                                                     \
    "mul  r22, r20\n\t"                                                                \
    "movw r24, r0\n\t"                                                                 \
    "muls r23, r21\n\t"                                                                \
    "movw r26, r0\n\t"                                                                 \
    "mulsu r23, r20\n\t"                                                               \
    "sbc  r27, r19\n\t"                                                                \
    "add  r25, r0\n\t"                                                                 \
    "adc  r26, r1\n\t"                                                                 \
    "adc  r27, r19\n\t"                                                                \
    "mulsu r21, r22\n\t"                                                               \
    "sbc  r27, r19\n\t"                                                                \
    "add  r25, r0\n\t"                                                                 \
    "adc  r26, r1\n\t"                                                                 \
    "adc  r27, r19\n\t"                                                                \
    "clr  r1\n\t"

// updateC after the initialisation, in assembly: est_step(&roll_, a, g,
// lin) returns the flags (and stores them in flags_), with the same bits as
// the C form, for every setting begin() accepts. The gains are
// mant / 2^(16 + s2): s2 >= 1 by EK_GAIN (fxMulGainShr's form; 1 kHz at
// +-250 deg/s is s2 = 3 for the rates, 5 for the pitch error), the roll
// error's s2 = 0 or -1 (+-8 g, +-16 g, the shortest tau) and the rates'
// s2 <= 0 (the slowest rates at the lowest gyro sensitivity, saturating as
// fxMulGain does) by their own short forms. It reaches the members through
// &roll_ at the offsets of estimator.h and keeps an EstKinIO on its own
// stack (Y) for the values the steps share. In order: the rejection (it
// reads no angle, so it comes first), the body rates (bias removed with the
// sigma-delta carry, clamped to +-INT16_MAX) and their stillness test, the
// gimbal flag and the phase, the Euler rates (from the trigonometry kept
// since the previous sample) and their integration, the pitch wrap, the
// tilt correction (phases 1 and 3), the trigonometry of the new estimate,
// the stillness count and the bias update (phases 0 and 2). A naked
// function with fixed registers: the C form spilled most of its values to
// a 48-byte frame.
//
// Subroutines (all leave r1 = 0):
//  ek_interp  Z = table, r25 = entry i, r24 = fraction f in 1/256:
//             r25:r24 = s0 + ((s1 - s0) f + 128) >> 8 (fxMulHi8 of
//             fixed_mul.h); clobbers r18-r23, Z.
//  ek_mul32   EK_MUL32 as a subroutine.
//  ek_gain    EK_GAIN as a subroutine (ek_addx: its last part, EK_ADDX).
//  ek_gainw   the rates' gain for s2 <= 0 (see there).
extern "C" __attribute__((naked, used, externally_visible, noinline)) uint8_t est_step(uint32_t *, const int16_t *,
                                                                                       const int16_t *, const int32_t *)
{
    __asm__ volatile(
        "push r2\n\t" "push r3\n\t" "push r4\n\t" "push r5\n\t"
        "push r6\n\t" "push r7\n\t" "push r8\n\t" "push r9\n\t"
        "push r10\n\t" "push r11\n\t" "push r12\n\t" "push r13\n\t"
        "push r14\n\t" "push r15\n\t" "push r16\n\t" "push r17\n\t"
        "push r28\n\t" "push r29\n\t"
        "movw r16, r24\n\t"              // state
        "in   r28, 0x3d\n\t"             // io: 15 bytes of stack
        "in   r29, 0x3e\n\t"
        "sbiw r28, 16\n\t"
        "in   r0, 0x3f\n\t"
        "cli\n\t"
        "out  0x3e, r29\n\t"
        "out  0x3f, r0\n\t"
        "out  0x3d, r28\n\t"
        "adiw r28, 1\n\t"                // Y = io
        "std  Y+8, r22\n\t"              // a, g, lin
        "std  Y+9, r23\n\t"
        "std  Y+12, r20\n\t"
        "std  Y+13, r21\n\t"
        "std  Y+10, r18\n\t"
        "std  Y+11, r19\n\t"
        "clr  r2\n\t"                    // flags
        "ldi  r18, 1\n\t"
        "std  Y+7, r18\n\t"              // use = 1
        "clr  r3\n\t"                    // quiet = 0
        "ldd  r26, Y+10\n\t"             // X = lin; nullptr: no rejection, no stillness
        "ldd  r27, Y+11\n\t"
        "adiw r26, 0\n\t"
        "brne 1f\n\t"
        "rjmp .Lek_rates\n\t"
        "1:\n"
        // linMax = max |lin[i]| (unsigned: |INT32_MIN| = 2^31 compares as
        // INT32_MAX does), from axis 0 on.
        "ldi  r19, 3\n\t"
        "2:\n"
        "ld   r22, X+\n\t"
        "ld   r23, X+\n\t"
        "ld   r24, X+\n\t"
        "ld   r25, X+\n\t"
        "sbrs r25, 7\n\t"
        "rjmp 3f\n\t"
        EK_NEG32
        "3:\n"
        "cpi  r19, 3\n\t"                // axis 0: the first maximum
        "breq 5f\n\t"
        "cp   r6, r22\n\t"
        "cpc  r7, r23\n\t"
        "cpc  r8, r24\n\t"
        "cpc  r9, r25\n\t"
        "brsh 4f\n"
        "5:\n\t"
        "movw r6, r22\n\t"
        "movw r8, r24\n"
        "4:\n"
        "dec  r19\n\t"
        "brne 2b\n\t"
        "movw r30, r16\n\t"
        "ldd  r22, Z+34\n\t"             // linMax < stillAccel_: quiet acceleration
        "ldd  r23, Z+35\n\t"
        "ldd  r24, Z+36\n\t"
        "ldd  r25, Z+37\n\t"
        "cp   r6, r22\n\t"
        "cpc  r7, r23\n\t"
        "cpc  r8, r24\n\t"
        "cpc  r9, r25\n\t"
        "brsh 5f\n\t"
        "inc  r3\n"
        "5:\n"
        "ldd  r22, Z+30\n\t"             // rejectCounts_
        "ldd  r23, Z+31\n\t"
        "ldd  r24, Z+32\n\t"
        "ldd  r25, Z+33\n\t"
        "mov  r18, r22\n\t"              // r18 = 0: rejection off
        "or   r18, r23\n\t"
        "or   r18, r24\n\t"
        "or   r18, r25\n\t"
        "clr  r19\n\t"
        "cp   r22, r6\n\t"               // r19 = 1: linMax above the threshold
        "cpc  r23, r7\n\t"
        "cpc  r24, r8\n\t"
        "cpc  r25, r9\n\t"
        "rol  r19\n\t"
        "ldd  r20, Z+44\n\t"             // holdCount_
        "ldd  r21, Z+45\n\t"
        "tst  r18\n\t"
        "breq 6f\n\t"
        "sbrs r19, 0\n\t"
        "rjmp 6f\n\t"
        "ldd  r20, Z+40\n\t"             // above: hold again
        "ldd  r21, Z+41\n\t"
        "6:\n"
        "clr  r10\n\t"                   // accelerating: on and (above or holding)
        "tst  r18\n\t"
        "breq 7f\n\t"
        "mov  r10, r19\n\t"
        "cp   r20, r1\n\t"
        "cpc  r21, r1\n\t"
        "breq 7f\n\t"
        "mov  r10, r18\n\t"
        "7:\n"
        "cp   r20, r1\n\t"               // holding and not above: one sample less
        "cpc  r21, r1\n\t"
        "breq 8f\n\t"
        "sbrc r19, 0\n\t"
        "rjmp 8f\n\t"
        "subi r20, 1\n\t"
        "sbci r21, 0\n\t"
        "8:\n"
        "std  Z+44, r20\n\t"
        "std  Z+45, r21\n\t"
        "tst  r10\n\t"
        "breq 9f\n\t"
        "ldd  r20, Z+42\n\t"             // rejectCount_ < rejectSamples_: reject
        "ldd  r21, Z+43\n\t"
        "ldd  r22, Z+38\n\t"
        "ldd  r23, Z+39\n\t"
        "cp   r20, r22\n\t"
        "cpc  r21, r23\n\t"
        "brsh 10f\n\t"
        "subi r20, 0xFF\n\t"
        "sbci r21, 0xFF\n\t"
        "std  Z+42, r20\n\t"
        "std  Z+43, r21\n\t"
        "std  Y+7, r1\n\t"               // use = 0
        "ldi  r18, 0x02\n\t"             // EST_ACCEL_REJECTED
        "or   r2, r18\n\t"
        "rjmp .Lek_rates\n\t"
        "10:\n"
        "ldi  r18, 0x04\n\t"             // EST_RECOVERING
        "or   r2, r18\n\t"
        "rjmp .Lek_rates\n\t"
        "9:\n"
        "std  Z+42, r1\n\t"
        "std  Z+43, r1\n\t"
        ".Lek_rates:\n"
        "ldd  r26, Y+12\n\t"             // X = g
        "ldd  r27, Y+13\n\t"
        "movw r30, r16\n\t"
        "ldd  r4, Z+46\n\t"              // stillGyro_
        "ldd  r5, Z+47\n\t"
        "adiw r30, 63\n\t"               // Z = biasStep_ (67 = 63 + 4)
        "adiw r30, 4\n\t"
        EK_RATE_QUIET("0", "1")
        EK_RATE_QUIET("2", "3")
        EK_RATE_QUIET("4", "5")
        "std  Y+14, r3\n\t"              // quiet: acceleration and the three rates
        // Gimbal flag from |pitch| before the step: |p| > GIMBAL_LIMIT =
        // 15474 = 0x3C72 (-180 deg, unsigned 32768, counts as beyond).
        "movw r30, r16\n\t"
        EK_ABS_PITCH
        "cpi  r24, 0x73\n\t"
        "ldi  r18, 0x3C\n\t"
        "cpc  r25, r18\n\t"
        "brlo 2f\n\t"
        "ldi  r18, 0x08\n\t"            // EST_GIMBAL
        "or   r2, r18\n"
        "2:\n\t"
        "std  Y+6, r2\n\t"
        // The schedule (stepC): phase = (phase + 1) & 3.
        "ldd  r18, Z+27\n\t"
        "inc  r18\n\t"
        "andi r18, 3\n\t"
        "std  Z+27, r18\n\t"
        ".Lek_kin:\n\t"
        // t = q sr + r cr -> r5..r2
        "ldd  r22, Y+2\n\t"
        "ldd  r23, Y+3\n\t"
        "ldd  r20, Z+12\n\t"
        "ldd  r21, Z+13\n\t"
        EK_MULSS
        "movw r2, r24\n\t"
        "movw r4, r26\n\t"
        "ldd  r22, Y+4\n\t"
        "ldd  r23, Y+5\n\t"
        "ldd  r20, Z+14\n\t"
        "ldd  r21, Z+15\n\t"
        EK_MULSS
        "add  r2, r24\n\t"
        "adc  r3, r25\n\t"
        "adc  r4, r26\n\t"
        "adc  r5, r27\n\t"
        // pitch rate = (q cr - r sr) >> 4 -> r9..r6 (cr still in r21:r20)
        "ldd  r22, Y+2\n\t"
        "ldd  r23, Y+3\n\t"
        EK_MULSS
        "movw r6, r24\n\t"
        "movw r8, r26\n\t"
        "ldd  r22, Y+4\n\t"
        "ldd  r23, Y+5\n\t"
        "ldd  r20, Z+12\n\t"
        "ldd  r21, Z+13\n\t"
        EK_MULSS
        "sub  r6, r24\n\t"
        "sbc  r7, r25\n\t"
        "sbc  r8, r26\n\t"
        "sbc  r9, r27\n\t"
        "ldi  r18, 4\n"
        "4:\n\t"
        "asr  r9\n\t"
        "ror  r8\n\t"
        "ror  r7\n\t"
        "ror  r6\n\t"
        "dec  r18\n\t"
        "brne 4b\n\t"
        // yaw rate = floor((t sec + 2^15) / 2^16) -> r5..r2: the carry of
        // the half is bit 15 of the product, bit 7 of byte 1.
        "movw r22, r2\n\t"
        "movw r24, r4\n\t"
        "ldd  r20, Z+20\n\t"
        "ldd  r21, Z+21\n\t"
        EK_MUL32
        "lsl  r11\n\t"
        "adc  r12, r10\n\t"
        "adc  r13, r10\n\t"
        "adc  r14, r10\n\t"
        "adc  r15, r10\n\t"
        "movw r2, r12\n\t"
        "movw r4, r14\n\t"
        // roll rate = p 1024 + floor((yaw rate sp + 2^13) / 2^14) -> r15..r12.
        // A negative sp: the unsigned product less yaw rate 2^16.
        "movw r22, r2\n\t"
        "movw r24, r4\n\t"
        "ldd  r20, Z+16\n\t"
        "ldd  r21, Z+17\n\t"
        "rcall .Lek_mul32\n\t"
        "sbrs r21, 7\n\t"
        "rjmp 5f\n\t"
        "sub  r12, r22\n\t"
        "sbc  r13, r23\n\t"
        "sbc  r14, r24\n\t"
        "sbc  r15, r25\n"
        "5:\n\t"
        "ldi  r18, 0x20\n\t"             // + 2^13 (byte 0 cannot carry into bit 13)
        "add  r11, r18\n\t"
        "adc  r12, r10\n\t"
        "adc  r13, r10\n\t"
        "adc  r14, r10\n\t"
        "adc  r15, r10\n\t"
        "lsl  r11\n\t"                   // bits 45..14: two left shifts of bytes 5..1
        "rol  r12\n\t"
        "rol  r13\n\t"
        "rol  r14\n\t"
        "rol  r15\n\t"
        "lsl  r11\n\t"
        "rol  r12\n\t"
        "rol  r13\n\t"
        "rol  r14\n\t"
        "rol  r15\n\t"
        "ldd  r22, Y+0\n\t"              // p 1024 = (4 p, 24 bits) << 8
        "ldd  r23, Y+1\n\t"
        "clr  r24\n\t"
        "sbrc r23, 7\n\t"
        "com  r24\n\t"
        "lsl  r22\n\t"
        "rol  r23\n\t"
        "rol  r24\n\t"
        "lsl  r22\n\t"
        "rol  r23\n\t"
        "rol  r24\n\t"
        "add  r13, r22\n\t"
        "adc  r14, r23\n\t"
        "adc  r15, r24\n\t"
        // roll, pitch, yaw += rate x gain, in that order (X walks them).
        "movw r26, r16\n\t"
        "movw r30, r16\n\t"
        "ldd  r20, Z+22\n\t"             // rateMant_, rateS2_
        "ldd  r21, Z+23\n\t"
        "ldd  r19, Z+24\n\t"
        "cpi  r19, 1\n\t"                // shift <= 16: the wide form
        "brge 1f\n\t"
        "rjmp .Lek_ratesw\n"
        "1:\n\t"
        "movw r22, r12\n\t"
        "movw r24, r14\n\t"
        EK_GAIN
        "movw r22, r6\n\t"
        "movw r24, r8\n\t"
        EK_GAIN
        "movw r22, r2\n\t"
        "movw r24, r4\n\t"
        EK_GAIN
        ".Lek_ratesw_back:\n\t"
        // Pitch past +-90 deg: pitch = 2^31 - pitch, roll and yaw + 2^31.
        "movw r30, r16\n\t"
        "ldd  r22, Z+4\n\t"
        "ldd  r23, Z+5\n\t"
        "ldd  r24, Z+6\n\t"
        "ldd  r25, Z+7\n\t"
        "ldi  r19, 0x40\n\t"            // 2^30 - pitch < 0: above +90 deg
        "cp   r1, r22\n\t"
        "cpc  r1, r23\n\t"
        "cpc  r1, r24\n\t"
        "cpc  r19, r25\n\t"
        "brlt 1f\n\t"
        "ldi  r19, 0xC0\n\t"            // pitch - (-2^30) < 0: below -90 deg
        "cp   r22, r1\n\t"
        "cpc  r23, r1\n\t"
        "cpc  r24, r1\n\t"
        "cpc  r25, r19\n\t"
        "brge 2f\n"
        "1:\n\t"
        EK_NEG32
        "subi r25, 0x80\n\t"
        "std  Z+4, r22\n\t"
        "std  Z+5, r23\n\t"
        "std  Z+6, r24\n\t"
        "std  Z+7, r25\n\t"
        "ldd  r18, Z+3\n\t"
        "subi r18, 0x80\n\t"
        "std  Z+3, r18\n\t"
        "ldd  r18, Z+11\n\t"
        "subi r18, 0x80\n\t"
        "std  Z+11, r18\n"
        "2:\n\t"
        // Tilt correction (io->use): pitch in phase 1, roll in phase 3.
        "ldd  r18, Y+7\n\t"
        "ldd  r19, Z+27\n\t"             // phase
        "sbrs r19, 0\n\t"
        "clr  r18\n\t"                   // an even phase: none
        "tst  r18\n\t"
        "brne 3f\n\t"
        "rjmp .Lek_done\n"
        "3:\n\t"
        "ldd  r26, Y+8\n\t"              // X = a
        "ldd  r27, Y+9\n\t"
        "ld   r2, X+\n\t"                // a0
        "ld   r3, X+\n\t"
        "ld   r4, X+\n\t"                // a1
        "ld   r5, X+\n\t"
        "ld   r6, X+\n\t"                // a2
        "ld   r7, X+\n\t"
        "ldd  r20, Z+28\n\t"             // the error gain's mantissa
        "ldd  r21, Z+29\n\t"
        "movw r12, r20\n\t"
        "sbrc r19, 1\n\t"
        "rjmp .Lek_roll\n\t"
        // Pitch: den = a1 sr + a2 cr (Q14 counts); only den > 0 is used.
        "movw r22, r4\n\t"
        "ldd  r20, Z+12\n\t"
        "ldd  r21, Z+13\n\t"
        EK_MULSS
        "movw r8, r24\n\t"
        "movw r10, r26\n\t"
        "movw r22, r6\n\t"
        "ldd  r20, Z+14\n\t"
        "ldd  r21, Z+15\n\t"
        EK_MULSS
        "add  r8, r24\n\t"
        "adc  r9, r25\n\t"
        "adc  r10, r26\n\t"
        "adc  r11, r27\n\t"
        "brmi 5f\n\t"                   // den < 0
        "mov  r18, r8\n\t"
        "or   r18, r9\n\t"
        "or   r18, r10\n\t"
        "or   r18, r11\n\t"
        "brne 6f\n"                      // den = 0
        "5:\n\t"
        "rjmp .Lek_done\n"
        "6:\n\t"
        // d = floor(den / 2^14) clamped to 32767: den >= 2^29 (bit 29 or
        // 30) clamps; else bits 29..14, two left shifts and bytes 3..2.
        "mov  r18, r11\n\t"
        "andi r18, 0x60\n\t"
        "brne 7f\n\t"
        "lsl  r8\n\t"
        "rol  r9\n\t"
        "rol  r10\n\t"
        "rol  r11\n\t"
        "lsl  r8\n\t"
        "rol  r9\n\t"
        "rol  r10\n\t"
        "rol  r11\n\t"
        "movw r22, r10\n\t"
        "rjmp 4f\n"
        "7:\n\t"
        "ldi  r22, 0xFF\n\t"
        "ldi  r23, 0x7F\n"
        "4:\n\t"
        "ldd  r20, Z+16\n\t"             // d sp
        "ldd  r21, Z+17\n\t"
        EK_MULSS
        "movw r8, r24\n\t"
        "movw r10, r26\n\t"
        "movw r22, r2\n\t"               // a0 cp
        "ldd  r20, Z+18\n\t"
        "ldd  r21, Z+19\n\t"
        EK_MULSS
        "add  r24, r8\n\t"               // ep = -(a0 cp + d sp)
        "adc  r25, r9\n\t"
        "adc  r26, r10\n\t"
        "adc  r27, r11\n\t"
        "clr  r22\n\t"
        "clr  r23\n\t"
        "movw r20, r22\n\t"
        "sub  r22, r24\n\t"
        "sbc  r23, r25\n\t"
        "sbc  r20, r26\n\t"
        "sbc  r21, r27\n\t"
        "movw r24, r20\n\t"
        "movw r20, r12\n\t"
        "movw r26, r16\n\t"              // pitch += ep x the error gain
        "adiw r26, 4\n\t"
        "movw r30, r16\n\t"
        "ldd  r19, Z+25\n\t"             // errS2_
        EK_GAIN
        "rjmp .Lek_done\n"
        ".Lek_roll:\n\t"
        // Roll, unless pitch is beyond 80 deg (cp < cos 80 deg = 2845):
        // er = a1 cr - a2 sr, times sec (Q12, rounded / 2^16), times the gain.
        "ldd  r24, Z+18\n\t"
        "ldd  r25, Z+19\n\t"
        "cpi  r24, 0x1D\n\t"             // 2845 = 0x0B1D
        "ldi  r18, 0x0B\n\t"
        "cpc  r25, r18\n\t"
        "brge 1f\n\t"
        "rjmp .Lek_done\n"
        "1:\n\t"
        "movw r22, r4\n\t"
        "ldd  r20, Z+14\n\t"
        "ldd  r21, Z+15\n\t"
        EK_MULSS
        "movw r8, r24\n\t"
        "movw r10, r26\n\t"
        "movw r22, r6\n\t"
        "ldd  r20, Z+12\n\t"
        "ldd  r21, Z+13\n\t"
        EK_MULSS
        "sub  r8, r24\n\t"
        "sbc  r9, r25\n\t"
        "sbc  r10, r26\n\t"
        "sbc  r11, r27\n\t"
        "movw r22, r8\n\t"
        "movw r24, r10\n\t"
        "ldd  r20, Z+20\n\t"
        "ldd  r21, Z+21\n\t"
        "rcall .Lek_mul32\n\t"
        "lsl  r11\n\t"
        "adc  r12, r10\n\t"
        "adc  r13, r10\n\t"
        "adc  r14, r10\n\t"
        "adc  r15, r10\n\t"
        "movw r22, r12\n\t"
        "movw r24, r14\n\t"
        "movw r30, r16\n\t"
        "ldd  r20, Z+28\n\t"             // errMant_, rollErrS2_
        "ldd  r21, Z+29\n\t"
        "ldd  r19, Z+26\n\t"
        "movw r26, r16\n\t"              // roll
        "cpi  r19, 1\n\t"
        "brlt 2f\n\t"
        "rcall .Lek_gain\n\t"
        "rjmp .Lek_done\n"
        // Shift 16, 15 or 14 (s2 = 0, -1, -2: +-8 g and +-16 g, the
        // shortest tau): round(x m / 2^(16 + s2)), halves up, as fxMulGain;
        // |x| < 2^28.1 here (|er| < 2^29.5, sec < 5.8 below 80 deg of
        // pitch), so the result (< 2^30.1) fits and fxMulGain's saturation
        // never acts.
        "2:\n\t"
        "rcall .Lek_mul32\n\t"
        "tst  r19\n\t"
        "breq 3f\n"
        "4:\n\t"
        "lsl  r11\n\t"                   // s2 < 0: one bit more from byte 1 per step
        "rol  r12\n\t"                   // (bits 46..15, then 45..14; the rounding
        "rol  r13\n\t"                   // bit, bit 13 at most, is still in byte 1)
        "rol  r14\n\t"
        "rol  r15\n\t"
        "inc  r19\n\t"
        "brne 4b\n"
        "3:\n\t"
        "lsl  r11\n\t"                   // C = the rounding bit
        "rcall .Lek_addx\n"
        ".Lek_done:\n\t"
        // The trigonometry of the new estimate, for the next sample's
        // kinematics and tilt correction (and the pipeline's levelling:
        // sinRollQ14() ...): roll's sine and cosine, sec |pitch|, pitch's
        // sine and cosine.
        "movw r30, r16\n\t"
        "ldd  r24, Z+2\n\t"              // roll, 16-bit binary angle
        "ldd  r25, Z+3\n\t"
        EK_SINCOS
        "movw r30, r16\n\t"
        "std  Z+12, r14\n\t"             // sr_
        "std  Z+13, r15\n\t"
        "std  Z+14, r12\n\t"             // cr_
        "std  Z+15, r13\n\t"
        // sec |pitch|: entry |p| >> 6 and fraction 4 (|p| & 63) from two
        // LSL/ROL pairs; |p| >= 16384 (90 deg, or -180 deg: unsigned
        // 32768) takes the last entry, as secQ12.
        EK_ABS_PITCH
        "cpi  r25, 0x40\n\t"
        "brsh 5f\n\t"
        "lsl  r24\n\t"
        "rol  r25\n\t"
        "lsl  r24\n\t"
        "rol  r25\n\t"
        "ldi  r30, lo8(kSecQ12)\n\t"
        "ldi  r31, hi8(kSecQ12)\n\t"
        "rcall .Lek_interp\n\t"
        "rjmp 6f\n"
        "5:\n\t"
        "ldi  r30, lo8(kSecQ12+512)\n\t"
        "ldi  r31, hi8(kSecQ12+512)\n\t"
        "lpm  r24, Z+\n\t"
        "lpm  r25, Z\n"
        "6:\n\t"
        "movw r30, r16\n\t"
        "std  Z+20, r24\n\t"             // sec_
        "std  Z+21, r25\n\t"
        "ldd  r24, Z+6\n\t"              // pitch
        "ldd  r25, Z+7\n\t"
        EK_SINCOS
        "movw r30, r16\n\t"
        "std  Z+16, r14\n\t"             // sp_
        "std  Z+17, r15\n\t"
        "std  Z+18, r12\n\t"             // cp_
        "std  Z+19, r13\n\t"
        "ldd  r2, Y+6\n\t"              // flags so far
        "movw r30, r16\n\t"
        "ldd  r24, Z+50\n\t"             // stillCount_
        "ldd  r25, Z+51\n\t"
        "ldd  r22, Z+48\n\t"             // stillSamples_
        "ldd  r23, Z+49\n\t"
        "ldd  r18, Y+14\n\t"             // quiet: count up to stillSamples_
        "tst  r18\n\t"
        "breq 3f\n\t"
        "cp   r24, r22\n\t"
        "cpc  r25, r23\n\t"
        "brsh 4f\n\t"
        "adiw r24, 1\n\t"
        "rjmp 4f\n\t"
        "3:\n"
        "clr  r24\n\t"
        "clr  r25\n\t"
        "4:\n"
        "std  Z+50, r24\n\t"
        "std  Z+51, r25\n\t"
        "cp   r24, r22\n\t"
        "cpc  r25, r23\n\t"
        "brsh 5f\n\t"
        "rjmp .Lek_end\n\t"
        "5:\n"
        "ldi  r18, 0x10\n\t"             // EST_STILL
        "or   r2, r18\n\t"
        "ldd  r19, Z+52\n\t"             // biasShift_; 0: off
        "ldd  r18, Z+27\n\t"             // and only in phases 0 and 2
        "sbrc r18, 0\n\t"
        "clr  r19\n\t"
        "tst  r19\n\t"
        "brne 6f\n\t"
        "rjmp .Lek_end\n\t"
        "6:\n"
        "ldd  r18, Z+53\n\t"             // i = biasAxis_, then the next axis
        "mov  r20, r18\n\t"
        "inc  r20\n\t"
        "cpi  r20, 3\n\t"
        "brne 7f\n\t"
        "clr  r20\n\t"
        "7:\n"
        "std  Z+53, r20\n\t"
        "ldd  r26, Y+12\n\t"             // g[i]
        "ldd  r27, Y+13\n\t"
        "add  r26, r18\n\t"
        "adc  r27, r1\n\t"
        "add  r26, r18\n\t"
        "adc  r27, r1\n\t"
        "ld   r24, X+\n\t"
        "ld   r25, X\n\t"
        "lsl  r18\n\t"                   // Z = bias_q16_ + i
        "lsl  r18\n\t"
        "add  r30, r18\n\t"
        "adc  r31, r1\n\t"
        "adiw r30, 55\n\t"
        "ld   r20, Z\n\t"
        "ldd  r21, Z+1\n\t"
        "ldd  r22, Z+2\n\t"
        "ldd  r23, Z+3\n\t"
        "clr  r6\n\t"                    // d = g 2^16 - b
        "clr  r7\n\t"
        "sub  r6, r20\n\t"
        "sbc  r7, r21\n\t"
        "movw r8, r24\n\t"
        "sbc  r8, r22\n\t"
        "sbc  r9, r23\n\t"
        "8:\n"
        "cpi  r19, 8\n\t"                // d >> shift (floor): bytes, then bits
        "brlo 9f\n\t"
        "mov  r6, r7\n\t"
        "mov  r7, r8\n\t"
        "mov  r8, r9\n\t"
        "clr  r9\n\t"
        "sbrc r8, 7\n\t"
        "com  r9\n\t"
        "subi r19, 8\n\t"
        "rjmp 8b\n\t"
        "9:\n"
        "tst  r19\n\t"
        "breq 11f\n\t"
        "10:\n"
        "asr  r9\n\t"
        "ror  r8\n\t"
        "ror  r7\n\t"
        "ror  r6\n\t"
        "dec  r19\n\t"
        "brne 10b\n\t"
        "11:\n"
        "add  r20, r6\n\t"               // b += d >> shift
        "adc  r21, r7\n\t"
        "adc  r22, r8\n\t"
        "adc  r23, r9\n\t"
        "st   Z, r20\n\t"
        "std  Z+1, r21\n\t"
        "std  Z+2, r22\n\t"
        "std  Z+3, r23\n\t"
        "std  Z+12, r22\n\t"             // biasStep_[i] (12 bytes on): whole = b >> 16, frac = b >> 8
        "std  Z+13, r23\n\t"
        "std  Z+14, r21\n\t"
        ".Lek_end:\n"
        "movw r30, r16\n\t"
        "std  Z+54, r2\n\t"              // flags_
        "mov  r24, r2\n\t"
        "adiw r28, 15\n\t"               // release io
        "in   r0, 0x3f\n\t"
        "cli\n\t"
        "out  0x3e, r29\n\t"
        "out  0x3f, r0\n\t"
        "out  0x3d, r28\n\t"
        "pop  r29\n\t" "pop  r28\n\t" "pop  r17\n\t" "pop  r16\n\t"
        "pop  r15\n\t" "pop  r14\n\t" "pop  r13\n\t" "pop  r12\n\t"
        "pop  r11\n\t" "pop  r10\n\t" "pop  r9\n\t" "pop  r8\n\t"
        "pop  r7\n\t" "pop  r6\n\t" "pop  r5\n\t" "pop  r4\n\t"
        "pop  r3\n\t" "pop  r2\n\t"
        "ret\n"


        ".Lek_interp:\n\t"
        "add  r30, r25\n\t"
        "adc  r31, r1\n\t"
        "add  r30, r25\n\t"
        "adc  r31, r1\n\t"
        "lpm  r18, Z+\n\t"               // s0
        "lpm  r19, Z+\n\t"
        "lpm  r20, Z+\n\t"               // s1
        "lpm  r21, Z\n\t"
        "sub  r20, r18\n\t"
        "sbc  r21, r19\n\t"
        "mul  r20, r24\n\t"
        "lsl  r0\n\t"                    // C: the rounding bit
        "mov  r22, r1\n\t"
        "clr  r23\n\t"                   // EOR leaves C
        "adc  r22, r23\n\t"
        "adc  r23, r23\n\t"
        "mul  r21, r24\n\t"
        "add  r22, r0\n\t"
        "adc  r23, r1\n\t"
        "clr  r1\n\t"
        "add  r22, r18\n\t"
        "adc  r23, r19\n\t"
        "movw r24, r22\n\t"
        "ret\n"


        // The rate gain with shift 16 - k, k = 0..15 (a gain of 2^-16 or
        // more: the slowest sample rates at the lowest gyro sensitivity):
        // round(a m / 2^(16 - k)), halves up, saturated at the int32 limits,
        // as fxMulGain: the whole 48-bit product (byte 0 too) shifted left
        // by k into 64 bits, + 2^15, bits 47..16 unless bits 63..47 differ.
        ".Lek_ratesw:\n\t"
        "movw r22, r12\n\t"
        "movw r24, r14\n\t"
        "rcall .Lek_gainw\n\t"
        "movw r22, r6\n\t"
        "movw r24, r8\n\t"
        "rcall .Lek_gainw\n\t"
        "movw r22, r2\n\t"
        "movw r24, r4\n\t"
        "rcall .Lek_gainw\n\t"
        "rjmp .Lek_ratesw_back\n"
        ".Lek_gainw:\n\t"
        "push r16\n\t"
        "push r17\n\t"
        "mul  r22, r20\n\t"              // byte 0
        "mov  r18, r0\n\t"
        EK_MUL32
        "clr  r16\n\t"                   // bytes 6, 7: the sign
        "sbrc r15, 7\n\t"
        "com  r16\n\t"
        "mov  r17, r16\n\t"
        "mov  r0, r19\n\t"               // k = -s2
        "neg  r0\n\t"
        "breq 2f\n"
        "1:\n\t"
        "lsl  r18\n\t"
        "rol  r11\n\t"
        "rol  r12\n\t"
        "rol  r13\n\t"
        "rol  r14\n\t"
        "rol  r15\n\t"
        "rol  r16\n\t"
        "rol  r17\n\t"
        "dec  r0\n\t"
        "brne 1b\n"
        "2:\n\t"
        "ldi  r18, 0x80\n\t"             // + 2^15
        "add  r11, r18\n\t"
        "adc  r12, r10\n\t"
        "adc  r13, r10\n\t"
        "adc  r14, r10\n\t"
        "adc  r15, r10\n\t"
        "adc  r16, r10\n\t"
        "adc  r17, r10\n\t"
        "clr  r18\n\t"                   // fits: bytes 7, 6 = the sign of byte 5
        "sbrc r15, 7\n\t"
        "com  r18\n\t"
        "cp   r16, r18\n\t"
        "cpc  r17, r18\n\t"
        "breq 3f\n\t"
        "ldi  r18, 0xFF\n\t"             // else INT32_MAX or INT32_MIN by the sign
        "mov  r12, r18\n\t"
        "mov  r13, r18\n\t"
        "mov  r14, r18\n\t"
        "ldi  r18, 0x7F\n\t"
        "mov  r15, r18\n\t"
        "sbrs r17, 7\n\t"
        "rjmp 3f\n\t"
        "clr  r12\n\t"
        "clr  r13\n\t"
        "clr  r14\n\t"
        "ldi  r18, 0x80\n\t"
        "mov  r15, r18\n"
        "3:\n\t"
        "pop  r17\n\t"
        "pop  r16\n\t"
        "clc\n\t"
        "rjmp .Lek_addx\n"

        ".Lek_mul32:\n\t"
        EK_MUL32
        "ret\n"

        ".Lek_gain:\n\t"
        EK_MUL32
        "mov  r18, r19\n"
        "1:\n\t"
        "asr  r15\n\t"
        "ror  r14\n\t"
        "ror  r13\n\t"
        "ror  r12\n\t"
        "dec  r18\n\t"                   // DEC leaves C
        "brne 1b\n\t"
        ".Lek_addx:\n\t"
        EK_ADDX
        "ret\n\t");
}
#endif


EstStatus AngleEstimator::begin(const EstimatorSettings &s)
{
    if (s.samplePeriod_us == 0 || s.samplePeriod_us > 256000UL || s.accelLsbPerG == 0 ||
        s.gyroLsbPerDps_x10 == 0 || s.timeConstant_ms < 10) {
        return EstStatus::BadArgument;
    }
    // Gyro rates in Q10 counts per sample to 2^32-per-turn units:
    //   2^32 / 360 deg * T / (LSB per deg/s) / 2^10
    // = T_us * 2^22 / (36e6 * lsb_x10) = T_us * 2^14 / (140625 * lsb_x10),
    // since 36e6 = 2^8 * 140625.
    FxGain rate;
    if (!fxGainFromRatio(0, s.samplePeriod_us, 140625UL * s.gyroLsbPerDps_x10, -14, rate)) {
        return EstStatus::BadArgument;
    }
    // Blend gain k = T / (tau + T) (the discrete first-order filter whose
    // time constant is tau), applied to a tilt error measured in Q14 counts
    // of the accelerometer (error [rad] = e / (2^14 lsbPerG)) and giving
    // 2^32-per-turn units (2^32 / (2 pi) per rad):
    //   gain = T 2^32 / ((tau + T) 2 pi 2^14 lsbPerG)
    //        = T 113 2^18 / ((tau + T) 71 * 10 lsbPerG)
    // with 2 pi = 710 / 113 (relative error 8.5e-8). In two steps, so that
    // every operand fits 32 bits ((tau + T) 71 < 2^32 for tau <= 60 s); the
    // 2^18 as extraShift -18 (the same quotient bits, one shift apart: no
    // 64-bit product).
    // Each angle is corrected every fourth sample (update()), so k is that
    // of the filter at a quarter of the rate: 4T / (tau + 4T), computed as
    // T / (tau / 4 + T) (tau / 4 = 250 tau_ms us; (tau / 4 + T) 71 < 2^32).
    FxGain g1, err;
    const uint32_t tauT = (uint32_t)s.timeConstant_ms * 250UL + s.samplePeriod_us;
    fxGainFromRatio(0, s.samplePeriod_us * 113u, tauT * 71u, -18, g1);
    if (!fxGainFromRatio(0, g1.mant, (uint32_t)s.accelLsbPerG * 10u, (int8_t)g1.shift, err) ||
        err.shift < 18) {
        return EstStatus::BadArgument;
    }
    const uint8_t errShift = (uint8_t)err.shift;
    const uint8_t rollErrShift = (uint8_t)(err.shift - 4);   // the roll error is in Q10
#ifndef __AVR__
    rateGain_ = rate;
    errGain_ = err;
    errGain_.shift = errShift;
    rollErrGain_ = err;
    rollErrGain_.shift = rollErrShift;
#endif
    // The assembly step's gains (estimator.h): err.shift >= 18 makes the
    // tilt-error shifts at least 18 and 14; the rate shift is 1..62.
    rateMant_ = rate.mant;
    errMant_ = err.mant;
    errS2_ = (uint8_t)(errShift - 16);
    rollErrS2_ = (uint8_t)(rollErrShift - 16);
    rateS2_ = (uint8_t)(rate.shift - 16);   // 0 or "negative" (0xF1..0xFF): the wide form

    const uint32_t perMs = s.samplePeriod_us;   // samples = ms * 1000 / T
    rejectCounts_ = scaleSetting(s.rejectThreshold_mg, s.accelLsbPerG, 1000);
    uint32_t n = ((uint32_t)s.rejectTimeout_ms * 1000UL + perMs / 2) / perMs;
    rejectSamples_ = n > 65535UL ? 65535u : (uint16_t)n;
    n = ((uint32_t)s.rejectHold_ms * 1000UL + perMs / 2) / perMs;
    holdSamples_ = n > 65535UL ? 65535u : (uint16_t)n;
    // cdps * (lsb_x10 / 10) / 100 counts.
    {
        const int32_t c = scaleSetting(s.stillGyro_cdps, s.gyroLsbPerDps_x10, 1000);
        stillGyro_ = (int16_t)(c > INT16_MAX ? INT16_MAX : c);
    }
    stillAccel_ = scaleSetting(s.stillAccel_mg, s.accelLsbPerG, 1000);
    n = ((uint32_t)s.stillTime_ms * 1000UL + perMs / 2) / perMs;
    stillSamples_ = n == 0 ? 1u : (n > 65535UL ? 65535u : (uint16_t)n);
    // EMA weight 2^-shift with 2^shift updates ~ the bias time constant.
    // One axis is updated per still sample of phase 0 or 2, in turn
    // (update()): an axis gets an update every sixth sample.
    biasShift_ = 0;
    if (s.biasTimeConstant_s) {
        const uint32_t samples = (uint32_t)s.biasTimeConstant_s * 1000000UL / perMs / 6u;
        uint8_t sh = 1;
        while (sh < 20 && ((uint32_t)1 << (sh + 1)) <= samples) ++sh;
        biasShift_ = sh;
    }
    reset();
    return EstStatus::Ok;
}

void AngleEstimator::reset()
{
    roll_ = pitch_ = yaw_ = 0;
    rejectCount_ = 0;
    holdCount_ = 0;
    stillCount_ = 0;
    phase_ = 0;
    biasAxis_ = 0;
    flags_ = 0;
    attitude_ = false;   // flags() reports EST_INITIALISING
}

void AngleEstimator::setGyroBias(const int16_t b[3])
{
    for (uint8_t i = 0; i < 3; ++i) bias_q16_[i] = (int32_t)b[i] * 65536L;
    splitBias();
}

void AngleEstimator::splitBias()
{
    // bias = whole + frac / 256 counts, whole = floor (arithmetic shift).
    for (uint8_t i = 0; i < 3; ++i) {
        const int32_t b = bias_q16_[i];
        biasStep_[i].whole = (int16_t)(b >> 16);
        biasStep_[i].frac = (uint8_t)(b >> 8);
    }
}

int32_t AngleEstimator::gyroBias_q8(uint8_t axis) const
{
    return axis < 3 ? bias_q16_[axis] / 256 : 0;
}

void AngleEstimator::initFromAccel(int16_t ax, int16_t ay, int16_t az)
{
    // Still sensor: f = g (-sin pitch, sin roll cos pitch, cos roll cos pitch).
    const bangle_t r = fxAtan2(ay, az);
    sinCosQ14Walk(r, tilt_.sinRoll, tilt_.cosRoll);   // the new roll's, kept (tilt())
    // |f_yz| >= 0 in counts; floor by an arithmetic shift (GCC), not a
    // division: avr-gcc calls __divmodsi4 for / 16384 (about 600 cycles).
    const int32_t den = ((int32_t)ay * tilt_.sinRoll + (int32_t)az * tilt_.cosRoll) >> 14;
    roll_ = widen(r);
    pitch_ = widen(fxAtan2(-(int32_t)ax, den));
    yaw_ = 0;
    const bangle_t p = pitch();
    sinCosQ14Walk(p, tilt_.sinPitch, tilt_.cosPitch);
    sec_ = secQ12(p);
    attitude_ = true;   // ends EST_INITIALISING
}

#ifndef __AVR__
// Steps 1-3 in C (the host's form; est_step is its assembly twin): body rates, gimbal
// flag, kinematics, the pitch wrap, the tilt correction if io.use.
void AngleEstimator::stepC(EstKinIO &io, const int16_t g[3])
{
    uint8_t flags = 0;
    // Body rates p, q, r in counts. The bias is known to 1/65536 count;
    // its fraction is carried by a first-order sigma-delta (the remainder
    // accumulates and adds one count when it reaches one), so the rates are
    // 16-bit values for 16x16-bit products and their mean still has the
    // bias removed exactly (a rounded bias would leave up to half a count:
    // 0.23 deg/min of yaw drift at +-250 deg/s).
    int16_t *const w = io.w;
    BiasStep *bs = biasStep_;
    for (uint8_t i = 0; i < 3; ++i, ++bs) {
        const int16_t gi = g[i];
        // g = INT16_MAX or INT16_MIN: one unsigned compare (g + 32767
        // wraps to 65534 or 65535 just for those two).
        if ((uint16_t)((uint16_t)gi + 32767u) >= 65534u) flags |= EST_GYRO_SATURATED;
        // bias = whole + frac / 256 counts (from the tracked 1/65536-count
        // bias, split when it changes): the fraction is accumulated and
        // subtracts one more count at each carry.
        const uint16_t acc = (uint16_t)(bs->acc + bs->frac);
        bs->acc = (uint8_t)acc;
        // g - whole - carry clamped to [-INT16_MAX, INT16_MAX], in 16-bit
        // steps: a wrapped difference lies beyond the range on its own side,
        // so the clamp takes the side of the operands.
        int16_t v;
        if (__builtin_sub_overflow(gi, bs->whole, &v)) {
            v = gi < 0 ? (int16_t)-INT16_MAX : INT16_MAX;
        } else {
            if (acc >> 8) v = v == INT16_MIN ? (int16_t)-INT16_MAX : (int16_t)(v - 1);
            if (v == INT16_MIN) v = (int16_t)-INT16_MAX;
        }
        w[i] = v;
    }
    // Gimbal flag from the pitch before the step.
    const bangle_t p16 = pitch();
    if (p16 > GIMBAL_LIMIT || p16 < -GIMBAL_LIMIT) flags |= EST_GIMBAL;
    io.flags = flags;
    // The schedule: a phase 0..3 advanced every sample. Phase 1 corrects
    // pitch from the accelerometer, phase 3 roll; phases 0 and 2 take the
    // bias step instead when still (updateC), so no sample carries both.
    phase_ = (uint8_t)((phase_ + 1u) & 3u);
    // Body rates to Euler-angle rates, integrated, with the trigonometry
    // of the estimate (computed at the end of the previous sample).
    kinematicsC(&roll_, io.w, tilt_.sinRoll, tilt_.cosRoll, tilt_.sinPitch, sec_, rateGain_);
    const int16_t *const a = io.a;
    // Pitch past +-90 deg: the same attitude is (roll + 180, 180 - pitch,
    // yaw + 180) with |pitch| <= 90 deg. Roll's sine and cosine change sign
    // with it; pitch's sine, |cos| and the secant do not.
    if ((int32_t)pitch_ > (int32_t)kAngle90 || (int32_t)pitch_ < -(int32_t)kAngle90) {
        pitch_ = kAngle180 - pitch_;
        roll_ += kAngle180;
        yaw_ += kAngle180;
    }

    if (io.use && (phase_ & 1u)) {
        // Tilt error between the accelerometer and the estimate, from the
        // reading turned into the estimate's frame (no atan2): with f the
        // reading,
        //   |f_yz| sin(roll_acc - roll)   = f_y cos roll - f_z sin roll
        //   |f|    sin(pitch_acc - pitch) = -f_x cos pitch - (f_y sin roll + f_z cos roll) sin pitch
        // and |f_yz| = |f| cos pitch. The accelerometer is only used while
        // the body is not accelerating, so |f| is 1 g to within the
        // rejection threshold; dividing by the constant 1 g instead of |f|
        // changes the blend gain by at most that much and leaves the
        // equilibrium (error zero) exact. sin(e) ~ e pulls the right way for
        // any error below 180 deg.
        // Each angle is corrected every fourth sample with the gain of the
        // same filter run at a quarter of the rate, 4T / (tau + 4T): the
        // same time constant.
        const q14_t sr = tilt_.sinRoll, cr = tilt_.cosRoll, sp = tilt_.sinPitch, cp = tilt_.cosPitch;
        const int32_t den = phase_ == 1 ? fxMulSS(a[1], sr) + fxMulSS(a[2], cr) : 0;   // Q14 counts
        if (den > 0) {
            // den / 2^14 in counts, clamped to int16 (only a reading above
            // 2 g reaches the clamp); floor by a byte move and two shifts.
            const int32_t dc = (den >> 16) * 4 + (int32_t)((uint16_t)den >> 14);
            const int16_t d16 = dc > INT16_MAX ? INT16_MAX : (int16_t)dc;
            const int32_t ep = -fxMulSS(a[0], cp) - fxMulSS(d16, sp);
            pitch_ += (uint32_t)fxMulGain(ep, errGain_);
        }
        if (phase_ == 3 && cp >= kCos80) {
            // Divide by cos pitch too (|f_yz| = |f| cos pitch): er in Q14
            // counts times sec in Q12 gives Q10 counts.
            const int32_t er = fxMulSS(a[1], cr) - fxMulSS(a[2], sr);
            roll_ += (uint32_t)fxMulGain(mulSec(er, sec_), rollErrGain_);
        }
    }
    // The trigonometry of the new estimate, for the next sample.
    sinCosQ14Walk(roll(), tilt_.sinRoll, tilt_.cosRoll);
    const bangle_t p1 = pitch();
    sec_ = secQ12(p1);          // sec(pitch) in Q12, clamped at 85 deg
    sinCosQ14Walk(p1, tilt_.sinPitch, tilt_.cosPitch);   // cos >= 0: |pitch| <= 90 deg
}

#endif

// The first sample while EST_INITIALISING: the attitude from the
// accelerometer alone. A function of its own, so that update() is three
// tail calls and no frame.
uint8_t AngleEstimator::initStep(const int16_t a[3])
{
    initFromAccel(a[0], a[1], a[2]);
    flags_ = 0;
    return flags_;
}

uint8_t AngleEstimator::update(const int16_t a[3], const int16_t g[3], const int32_t *lin)
{
    if (!attitude_) return initStep(a);
#ifdef __AVR__
    static_assert(offsetof(EstKinIO, flags) == 6 && offsetof(EstKinIO, use) == 7 && offsetof(EstKinIO, a) == 8 &&
                      offsetof(EstKinIO, lin) == 10 && offsetof(EstKinIO, g) == 12 &&
                      offsetof(EstKinIO, quietAccel) == 14 && sizeof(EstKinIO) == 15,
                  "EstKinIO layout");
    static_assert(sizeof(BiasStep) == 4, "BiasStep layout");
#define EST_AT(m, off) (offsetof(AngleEstimator, m) == offsetof(AngleEstimator, roll_) + (off))
    static_assert(EST_AT(pitch_, 4) && EST_AT(yaw_, 8) && EST_AT(tilt_, 12) && offsetof(FxTilt, cosRoll) == 2 &&
                      offsetof(FxTilt, sinPitch) == 4 && offsetof(FxTilt, cosPitch) == 6 && EST_AT(sec_, 20) && EST_AT(rateMant_, 22) && EST_AT(rateS2_, 24) &&
                      EST_AT(errS2_, 25) && EST_AT(rollErrS2_, 26) && EST_AT(phase_, 27) && EST_AT(errMant_, 28) &&
                      EST_AT(rejectCounts_, 30) && EST_AT(stillAccel_, 34) && EST_AT(rejectSamples_, 38) &&
                      EST_AT(holdSamples_, 40) && EST_AT(rejectCount_, 42) && EST_AT(holdCount_, 44) &&
                      EST_AT(stillGyro_, 46) && EST_AT(stillSamples_, 48) && EST_AT(stillCount_, 50) &&
                      EST_AT(biasShift_, 52) && EST_AT(biasAxis_, 53) && EST_AT(flags_, 54) &&
                      EST_AT(bias_q16_, 55) && EST_AT(biasStep_, 67),
                  "est_step offsets");
#undef EST_AT
    return est_step(&roll_, a, g, lin);
#else
    return updateC(a, g, lin);
#endif
}

#ifndef __AVR__
// update() in C after the initialisation: the host's form (est_step is its
// assembly twin on the AVR).
uint8_t AngleEstimator::updateC(const int16_t a[3], const int16_t g[3], const int32_t *lin)
{
    // Is the body accelerating? The previous sample's gravity-free
    // acceleration answers (largest axis: no squares, no overflow).
    bool useAccel = true;
    uint8_t flags = 0;
    int32_t linMax = 0;
    if (lin) {
        for (uint8_t i = 0; i < 3; ++i) {
            const int32_t m = absSat(lin[i]);
            if (m > linMax) linMax = m;
        }
        // Above the threshold, and for a hold time after the last sample
        // above it: the accelerometer would otherwise be let back in by
        // noise dips, and each sample let in tilts the estimate toward the
        // acceleration, which shrinks the measured linear acceleration and
        // lets in more (a runaway measured on a 0.11 g move: 4.6 deg).
        if (rejectCounts_ && linMax > rejectCounts_) holdCount_ = holdSamples_;
        const bool accelerating = rejectCounts_ && (linMax > rejectCounts_ || holdCount_ > 0);
        if (holdCount_ > 0 && linMax <= rejectCounts_) --holdCount_;
        if (accelerating) {
            if (rejectCount_ < rejectSamples_) {
                ++rejectCount_;
                useAccel = false;
                flags |= EST_ACCEL_REJECTED;
            } else {
                flags |= EST_RECOVERING;
            }
        } else {
            rejectCount_ = 0;
        }
    }


    EstKinIO io;
    io.use = useAccel;
    io.a = a;
    stepC(io, g);
    flags = (uint8_t)(flags | io.flags);
    const int16_t *const w = io.w;

    // Stillness: every body rate and the linear acceleration small for
    // stillSamples_ samples in a row. Then track the bias (EMA).
    bool quiet = lin != nullptr && linMax < stillAccel_;
    for (uint8_t i = 0; i < 3 && quiet; ++i) {
        const int16_t m = w[i] < 0 ? (int16_t)-w[i] : w[i];   // w >= -INT16_MAX: clamped above
        quiet = m < stillGyro_;
    }
    if (!quiet) {
        stillCount_ = 0;
    } else if (stillCount_ < stillSamples_) {
        ++stillCount_;
    }
    if (stillCount_ >= stillSamples_) {
        flags |= EST_STILL;
        if (biasShift_ && !(phase_ & 1u)) {
            // One axis per sample of phase 0 or 2, in turn (the shift is
            // set for an update every sixth sample): the bias changes slowly
            // anyway (seconds), and those phases carry no tilt correction.
            const uint8_t i = biasAxis_;
            biasAxis_ = (uint8_t)(i == 2 ? 0 : i + 1);
            // w is small here (below the stillness threshold), so the
            // difference in 1/65536 count cannot overflow.
            const int32_t d = (int32_t)g[i] * 65536L - bias_q16_[i];
            const int32_t b = bias_q16_[i] + fxShrVar(d, biasShift_);   // arithmetic shift (floor), bytes first
            bias_q16_[i] = b;
            biasStep_[i].whole = (int16_t)(b >> 16);   // splitBias() for this axis
            biasStep_[i].frac = (uint8_t)(b >> 8);
        }
    }
    flags_ = flags;
    return flags;
}
#endif
