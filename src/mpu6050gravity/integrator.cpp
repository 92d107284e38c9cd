// Velocity and displacement (see integrator.h).
#include "integrator.h"
#include "fixed_mul.h"

#include <stddef.h>

namespace {

// a + b saturated at the int32 limits, INT_SATURATED in flags when it is.
inline int32_t addSat(int32_t a, int32_t b, uint8_t &flags)
{
    int32_t r;
    if (__builtin_add_overflow(a, b, &r)) {
        flags |= INT_SATURATED;
        return a < 0 ? INT32_MIN : INT32_MAX;
    }
    return r;
}

// v clamped to int16, INT_SATURATED in flags when it is.
inline int16_t sat16(int32_t v, uint8_t &flags)
{
    if (v > INT16_MAX) {
        flags |= INT_SATURATED;
        return INT16_MAX;
    }
    if (v < INT16_MIN) {
        flags |= INT_SATURATED;
        return INT16_MIN;
    }
    return (int16_t)v;
}

// round(v / 2^14) (halves up) clamped to int16, INT_SATURATED in flags when
// clamped: with x = v + 2^13, floor(x / 2^14) fits int16 exactly when
// -2^29 <= x < 2^29, and then it is the high half of 4x (two shifts and a
// byte move, no 14-step loop).
inline int16_t q14ToCountsSat(int32_t v, uint8_t &flags)
{
    const int32_t x = v + 8192;
    if (x >= 536870912L) {
        flags |= INT_SATURATED;
        return INT16_MAX;
    }
    if (x < -536870912L) {
        flags |= INT_SATURATED;
        return INT16_MIN;
    }
    return (int16_t)(((uint32_t)x << 2) >> 16);
}

int32_t divRound1000(int32_t v)
{
    return (v >= 0 ? v + 500 : v - 500) / 1000;
}

}  // namespace

IntStatus MotionIntegrator::begin(uint32_t period_us, uint16_t lsbPerG)
{
    if (period_us == 0 || period_us > 256000UL || lsbPerG == 0) return IntStatus::BadArgument;
    // dv [um/s] = counts / lsbPerG * 9.80665 m/s^2 * T
    //           = counts * 980665 * T_us / (lsbPerG * 100000).
    // (standard gravity, 9.80665 m/s^2: the MPU-6050's g is the standard one.)
    FxGain v, p;
    // The numerator (up to 2^38) in 32-bit halves without a 64-bit product
    // (a libgcc call on the AVR): 980665 = 3830 * 2^8 + 185, and T * 3830 <
    // 2^30, T * 185 < 2^26 for T <= 256000.
    const uint32_t a = period_us * 3830u, b = period_us * 185u;
    const uint32_t numLo = (a << 8) + b;
    fxGainFromRatio((a >> 24) + (numLo < b ? 1u : 0u), numLo, (uint32_t)lsbPerG * 100000UL, 0, v);
    // dx [um] = v [um/s] * T_us / 1e6.
    fxGainFromRatio(0, period_us, 1000000UL, 0, p);
    if (v.shift > 32) {   // below 2^-32 um/s per count: not reachable from valid settings
        v.mant = 0;
        v.shift = 16;
    }
    velGain_ = v;
    posGain_ = p;
    velShift1_ = v.shift ? (uint8_t)(v.shift - 1) : 0xFF;
    if (v.shift <= 16) {
        // M = mant 2^(16 - shift) for the byte-aligned step: acc * M fits
        // in two 16x16-bit products (M < 2^32, velHi_ <= 65535).
        const uint32_t m = (uint32_t)v.mant << (16 - v.shift);
        velHi_ = (uint16_t)(m >> 16);
        velLo_ = (uint16_t)m;
        velMode_ = VEL_ALIGNED;
    } else {
        // Below 0.5 um/s per count (e.g. 125 us at +-2 g: shift 19): the
        // product, its high half, and the rounding shift by shift - 16.
        velHi_ = (uint16_t)(v.shift - 16);
        velLo_ = v.mant;
        velMode_ = VEL_SHIFT;
    }
    // T / 1e6 for T of 1 us .. 256 ms lies in [2^-20, 2^-1): shift 17..35,
    // so the position step is always fxMulGainShr's, with s2 = 1..19.
    posShift2_ = (uint8_t)(p.shift - 16);
    reset();
    return IntStatus::Ok;
}

void MotionIntegrator::reset()
{
    for (uint8_t i = 0; i < 3; ++i) vel_[i] = pos_[i] = accWorld_[i] = 0;
    flags_ = 0;
}

#ifndef __AVR__
inline __attribute__((always_inline)) int32_t MotionIntegrator::velStep(int16_t acc) const
{
    // round(acc * mant / 2^shift), halves up, for any shift: the exact
    // product fits an int32; the shift goes by whole bytes first (fxShrVar)
    // and the rounding bit is the last one shifted out (nested floors), so
    // nothing overflows.
    const int32_t p = fxMulSU(acc, velGain_.mant);
    if (velShift1_ == 0xFF) return p;
    const int32_t u = fxShrVar(p, velShift1_);
    return (u >> 1) + (u & 1);
}
#endif

#ifdef __AVR__
// fx_int_update: MotionIntegrator::update() on the AVR, in two parts (their
// C forms below, the host's, are the twins), for every gain begin() sets.
//
// The turn: lin[0..2] saturated to int16 (INT_SATURATED), X and Y turned by
// the heading with |sin|, |cos| from fx_sincos_r (fixed_point.cpp, the same
// values as fxSinCosMagInline) halved to Q14, the Q14 sums rounded back to
// counts by q14ToCountsSat's rule (x = v + 2^13; saturated unless bits 31..29
// of x agree; else bits 29..14), Z as it is; into accWorld_ (int32, values
// in int16 range). Registers: Y accWorld_, r16 flags until the call (ORI
// needs an upper register), then r7; r6 zero; lx r19:r18 and ly r17:r16
// after the call (MULS/MULSU take r16..r23 only), sy r21:r20, cy r23:r22;
// the sums in r27..r24 and r5..r2; r30 scratch.
//
// The axes: velocity and position of the three axes in one loop, the same
// arithmetic and bits as the C loops of steps() (velocity: in VEL_ALIGNED
// mode from the two products of the byte-aligned gain, in VEL_SHIFT mode
// the product, its high half and a rounding shift (velStep); saturating
// add; then, when the velocity is not zero, fxMulGainShr's rounding product
// and another saturating add), every value in registers. Registers: Z vel_
// then pos_, X accWorld_, r23:r22 the count, r21:r20 velHi_, r19:r18
// velLo_, r17:r16 the position gain's mantissa, r14 its shift - 16 (1..19),
// r12 still | velMode_ (read only: 0 the aligned step, bit 0 still, else
// the shift step), r24 flags, r25 scratch, r15 zero, r13 the axis count,
// r2-r5 the product, r6-r9 the velocity or position, r10-r11 a partial
// product.
//
// gains: &posGain_, the other members at the fixed offsets below
// (static_assert in update()); still: 1 sets each velocity to zero and
// leaves the position, 0 steps both. Returns the flags (INT_SATURATED,
// INT_ZERO_VELOCITY) and stores them in flags_, so update() is a jump. One
// call with one set of register saves: the C form of the turn cost about
// 560 cycles, the C loops about 700; here about 240 and 570.
extern "C" uint8_t fx_int_update(const int32_t *lin, bangle_t yaw, FxGain *gains, uint8_t still)
    __attribute__((naked, used, externally_visible, noinline));
// Offsets from posGain_ of the members fx_int_update uses (velLo_ follows
// velHi_).
static const uint8_t IT_HI_OFFSET = 4, IT_MODE_OFFSET = 8, IT_S2_OFFSET = 9, IT_VEL_OFFSET = 10,
                     IT_ACC_OFFSET = 34, IT_FLAGS_OFFSET = 46;

// v = Z+OFF (int32) saturated to int16 into r19:r18 (r21..r18 and r26 used).
#define IT_SAT16(OFF)                                                           \
    "ldd  r18, Z+" #OFF "\n\t"                                                \
    "ldd  r19, Z+" #OFF "+1\n\t"                                              \
    "ldd  r20, Z+" #OFF "+2\n\t"                                              \
    "ldd  r21, Z+" #OFF "+3\n\t"                                              \
    "mov  r26, r19\n\t"                                                       \
    "lsl  r26\n\t"                                                            \
    "sbc  r26, r26\n\t"                                                       \
    "cp   r20, r26\n\t"                                                       \
    "cpc  r21, r26\n\t"                                                       \
    "breq 1f\n\t"                                                             \
    "ori  r16, %[sat]\n\t"                                                    \
    "ldi  r18, 0xFF\n\t"                                                      \
    "ldi  r19, 0x7F\n\t"                                                      \
    "sbrs r21, 7\n\t"                                                         \
    "rjmp 1f\n\t"                                                             \
    "ldi  r18, 0\n\t"                                                         \
    "ldi  r19, 0x80\n"                                                        \
    "1:\n\t"

// r5..r2 = a lo: the count a (r23:r22, signed) times velLo_ (r19:r18,
// unsigned); r15 zero. MULSU leaves the sign of its product in C.
#define IT_MUL_ALO                                                              \
    "mul  r22, r18\n\t"                                                       \
    "movw r2, r0\n\t"                                                         \
    "mulsu r23, r19\n\t"                                                      \
    "movw r4, r0\n\t"                                                         \
    "mul  r22, r19\n\t"                                                       \
    "add  r3, r0\n\t"                                                         \
    "adc  r4, r1\n\t"                                                         \
    "adc  r5, r15\n\t"                                                        \
    "mulsu r23, r18\n\t"                                                      \
    "sbc  r5, r15\n\t"                                                        \
    "add  r3, r0\n\t"                                                         \
    "adc  r4, r1\n\t"                                                         \
    "adc  r5, r15\n\t"

// P3:P2:P1:P0 = (AH:AL) (BH:BL), both signed (P0, P2 even: MOVW); r6 zero.
// MULSU leaves the sign of its 16-bit product in C: the SBC extends it.
#define IT_MULSS(AL, AH, BL, BH, P0, P1, P2, P3)                                \
    "mul  " AL ", " BL "\n\t"                                                 \
    "movw " P0 ", r0\n\t"                                                     \
    "muls " AH ", " BH "\n\t"                                                 \
    "movw " P2 ", r0\n\t"                                                     \
    "mulsu " AH ", " BL "\n\t"                                                \
    "sbc  " P3 ", r6\n\t"                                                     \
    "add  " P1 ", r0\n\t"                                                     \
    "adc  " P2 ", r1\n\t"                                                     \
    "adc  " P3 ", r6\n\t"                                                     \
    "mulsu " BH ", " AL "\n\t"                                                \
    "sbc  " P3 ", r6\n\t"                                                     \
    "add  " P1 ", r0\n\t"                                                     \
    "adc  " P2 ", r1\n\t"                                                     \
    "adc  " P3 ", r6\n\t"

// r27..r24 (a Q14 sum, |v| <= 2^30) rounded to counts at Y+OFF
// (q14ToCountsSat).
#define IT_ROUND_STORE(OFF)                                                     \
    "subi r25, 0xE0\n\t"                                                      \
    "sbci r26, 0xFF\n\t"                                                      \
    "sbci r27, 0xFF\n\t"                                                      \
    "mov  r30, r27\n\t"                                                       \
    "lsl  r30\n\t"                                                            \
    "eor  r30, r27\n\t"                                                       \
    "andi r30, 0xC0\n\t"                                                      \
    "breq 1f\n\t"                                                             \
    "mov  r30, r7\n\t"                                                        \
    "ori  r30, %[sat]\n\t"                                                    \
    "mov  r7, r30\n\t"                                                        \
    "sbrc r27, 7\n\t"                                                         \
    "rjmp 3f\n\t"                                                             \
    "ldi  r26, 0xFF\n\t"                                                      \
    "ldi  r27, 0x7F\n\t"                                                      \
    "rjmp 2f\n"                                                               \
    "3:\n\t"                                                                  \
    "ldi  r26, 0\n\t"                                                         \
    "ldi  r27, 0x80\n\t"                                                      \
    "rjmp 2f\n"                                                               \
    "1:\n\t"                                                                  \
    "lsl  r25\n\t"                                                            \
    "rol  r26\n\t"                                                            \
    "rol  r27\n\t"                                                            \
    "lsl  r25\n\t"                                                            \
    "rol  r26\n\t"                                                            \
    "rol  r27\n"                                                              \
    "2:\n\t"                                                                  \
    "std  Y+" #OFF ", r26\n\t"                                                \
    "std  Y+" #OFF "+1, r27\n\t"                                              \
    "lsl  r27\n\t"                                                            \
    "sbc  r27, r27\n\t"                                                       \
    "std  Y+" #OFF "+2, r27\n\t"                                              \
    "std  Y+" #OFF "+3, r27\n\t"

extern "C" uint8_t fx_int_update(const int32_t *, bangle_t, FxGain *, uint8_t)
{
    asm volatile(
        "push r2\n\t"
        "push r3\n\t"
        "push r4\n\t"
        "push r5\n\t"
        "push r6\n\t"
        "push r7\n\t"
        "push r8\n\t"
        "push r9\n\t"
        "push r10\n\t"
        "push r11\n\t"
        "push r12\n\t"
        "push r13\n\t"
        "push r14\n\t"
        "push r15\n\t"
        "push r16\n\t"
        "push r17\n\t"
        "push r28\n\t"
        "push r29\n\t"
        "mov  r8, r18\n\t"             // still
        "movw r30, r24\n\t"
        "movw r28, r20\n\t"
        "adiw r28, %[acc]\n\t"        // Y = accWorld_
        "clr  r16\n\t"
        IT_SAT16(0)
        "movw r2, r18\n\t"             // lx
        IT_SAT16(4)
        "movw r4, r18\n\t"             // ly
        IT_SAT16(8)
        "std  Y+8, r18\n\t"            // acc[2] = lz
        "std  Y+9, r19\n\t"
        "lsl  r19\n\t"
        "sbc  r19, r19\n\t"
        "std  Y+10, r19\n\t"
        "std  Y+11, r19\n\t"
        "mov  r7, r16\n\t"
        "movw r24, r22\n\t"
        "call fx_sincos_r\n\t"
        // sy = +-((|sin| + 1) >> 1): negative when bit 7 of r19 is set.
        "subi r20, 0xFF\n\t"
        "sbci r21, 0xFF\n\t"
        "lsr  r21\n\t"
        "ror  r20\n\t"
        "sbrs r19, 7\n\t"
        "rjmp 1f\n\t"
        "com  r21\n\t"
        "neg  r20\n\t"
        "sbci r21, 0xFF\n"
        "1:\n\t"
        // cy = +-((|cos| + 1) >> 1): negative when bits 7 and 6 differ.
        "subi r22, 0xFF\n\t"
        "sbci r23, 0xFF\n\t"
        "lsr  r23\n\t"
        "ror  r22\n\t"
        "mov  r26, r19\n\t"
        "lsl  r26\n\t"
        "eor  r26, r19\n\t"
        "sbrs r26, 7\n\t"
        "rjmp 1f\n\t"
        "com  r23\n\t"
        "neg  r22\n\t"
        "sbci r23, 0xFF\n"
        "1:\n\t"
        "clr  r6\n\t"
        "movw r18, r2\n\t"             // lx
        "movw r16, r4\n\t"             // ly
        // acc[0] = lx cy - ly sy
        IT_MULSS("r18", "r19", "r22", "r23", "r24", "r25", "r26", "r27")
        IT_MULSS("r16", "r17", "r20", "r21", "r2", "r3", "r4", "r5")
        "sub  r24, r2\n\t"
        "sbc  r25, r3\n\t"
        "sbc  r26, r4\n\t"
        "sbc  r27, r5\n\t"
        IT_ROUND_STORE(0)
        // acc[1] = lx sy + ly cy
        IT_MULSS("r18", "r19", "r20", "r21", "r24", "r25", "r26", "r27")
        IT_MULSS("r16", "r17", "r22", "r23", "r2", "r3", "r4", "r5")
        "add  r24, r2\n\t"
        "adc  r25, r3\n\t"
        "adc  r26, r4\n\t"
        "adc  r27, r5\n\t"
        IT_ROUND_STORE(4)
        // The axes: their registers from the object (Y back at the gains).
        "sbiw r28, %[acc]\n\t"
        "ldd  r16, Y+0\n\t"            // m = posGain_.mant
        "ldd  r17, Y+1\n\t"
        "ldd  r20, Y+%[hi]\n\t"        // velHi_
        "ldd  r21, Y+%[hi]+1\n\t"
        "ldd  r18, Y+%[hi]+2\n\t"      // velLo_
        "ldd  r19, Y+%[hi]+3\n\t"
        "ldd  r14, Y+%[s2]\n\t"        // posShift2_
        "ldd  r12, Y+%[mode]\n\t"      // velMode_ | still
        "or   r12, r8\n\t"
        "movw r30, r28\n\t"
        "adiw r30, %[vel]\n\t"         // Z = vel_ (then pos_)
        "movw r26, r28\n\t"
        "adiw r26, %[acc]\n\t"         // X = accWorld_
        "clr  r15\n\t"
        "mov  r24, r7\n\t"             // the turn's flags
        "ldi  r25, 3\n\t"
        "mov  r13, r25\n"
        "1:\n\t"
        "ld   r22, X+\n\t"
        "ld   r23, X+\n\t"
        "adiw r26, 2\n\t"            // int32 elements in int16 range
        "tst  r12\n\t"
        "breq 10f\n\t"
        "sbrs r12, 0\n\t"
        "rjmp 20f\n\t"
        // Still: velocity zero; the position keeps its value.
        "std  Z+0, r15\n\t"
        "std  Z+1, r15\n\t"
        "std  Z+2, r15\n\t"
        "std  Z+3, r15\n\t"
        "rjmp 40f\n"
        "10:\n\t"
        // r11:r10 = floor((a lo + 2^15) / 2^16), a signed, lo unsigned.
        IT_MUL_ALO
        "ldi  r25, 0x80\n\t"
        "add  r3, r25\n\t"
        "adc  r4, r15\n\t"
        "adc  r5, r15\n\t"
        "movw r10, r4\n\t"
        // r5..r2 = a hi + that (sign-extended): the velocity step dv.
        "mul  r22, r20\n\t"
        "movw r2, r0\n\t"
        "mulsu r23, r21\n\t"
        "movw r4, r0\n\t"
        "mul  r22, r21\n\t"
        "add  r3, r0\n\t"
        "adc  r4, r1\n\t"
        "adc  r5, r15\n\t"
        "mulsu r23, r20\n\t"
        "sbc  r5, r15\n\t"
        "add  r3, r0\n\t"
        "adc  r4, r1\n\t"
        "adc  r5, r15\n\t"
        "mov  r25, r11\n\t"
        "lsl  r25\n\t"
        "sbc  r25, r25\n\t"
        "add  r2, r10\n\t"
        "adc  r3, r11\n\t"
        "adc  r4, r25\n\t"
        "adc  r5, r25\n\t"
        // v = vel + dv, saturating (V: the sign of the wrapped sum is the
        // wrong one; the limit is t t t t^0x80 with t its sign byte).
        "30:\n\t"
        "ldd  r6, Z+0\n\t"
        "ldd  r7, Z+1\n\t"
        "ldd  r8, Z+2\n\t"
        "ldd  r9, Z+3\n\t"
        "add  r6, r2\n\t"
        "adc  r7, r3\n\t"
        "adc  r8, r4\n\t"
        "adc  r9, r5\n\t"
        "brvc 11f\n\t"
        "mov  r25, r9\n\t"
        "lsl  r25\n\t"
        "sbc  r25, r25\n\t"
        "mov  r6, r25\n\t"
        "mov  r7, r25\n\t"
        "mov  r8, r25\n\t"
        "subi r25, 0x80\n\t"
        "mov  r9, r25\n\t"
        "ori  r24, %[sat]\n"
        "11:\n\t"
        "std  Z+0, r6\n\t"
        "std  Z+1, r7\n\t"
        "std  Z+2, r8\n\t"
        "std  Z+3, r9\n\t"
        // Position, when v != 0: t = floor(v m / 2^16) from bytes 1..5 of
        // the 48-bit product (byte 0 cannot carry into them), then the
        // sign correction (v as unsigned is v + 2^32: take m 2^16 off t).
        "mov  r25, r6\n\t"
        "or   r25, r7\n\t"
        "or   r25, r8\n\t"
        "or   r25, r9\n\t"
        "brne 12f\n\t"
        "rjmp 40f\n"
        "12:\n\t"
        "mul  r6, r16\n\t"
        "mov  r10, r1\n\t"
        "mul  r7, r17\n\t"
        "movw r2, r0\n\t"
        "mul  r9, r17\n\t"
        "movw r4, r0\n\t"
        "mul  r6, r17\n\t"
        "add  r10, r0\n\t"
        "adc  r2, r1\n\t"
        "adc  r3, r15\n\t"
        "adc  r4, r15\n\t"
        "adc  r5, r15\n\t"
        "mul  r7, r16\n\t"
        "add  r10, r0\n\t"
        "adc  r2, r1\n\t"
        "adc  r3, r15\n\t"
        "adc  r4, r15\n\t"
        "adc  r5, r15\n\t"
        "mul  r8, r16\n\t"
        "add  r2, r0\n\t"
        "adc  r3, r1\n\t"
        "adc  r4, r15\n\t"
        "adc  r5, r15\n\t"
        "mul  r8, r17\n\t"
        "add  r3, r0\n\t"
        "adc  r4, r1\n\t"
        "adc  r5, r15\n\t"
        "mul  r9, r16\n\t"
        "add  r3, r0\n\t"
        "adc  r4, r1\n\t"
        "adc  r5, r15\n\t"
        "sbrs r9, 7\n\t"
        "rjmp 13f\n\t"
        "sub  r4, r16\n\t"
        "sbc  r5, r17\n"
        "13:\n\t"
        // round(t / 2^s2): a byte move when s2 >= 8, then bit steps; the
        // last bit shifted out (in C) is added back.
        "mov  r25, r14\n\t"
        "cpi  r25, 8\n\t"
        "brlo 15f\n\t"
        "mov  r10, r2\n\t"
        "mov  r2, r3\n\t"
        "mov  r3, r4\n\t"
        "mov  r4, r5\n\t"
        "clr  r5\n\t"
        "sbrc r4, 7\n\t"
        "com  r5\n\t"
        "subi r25, 8\n\t"
        "brne 15f\n\t"
        "lsl  r10\n\t"
        "rjmp 16f\n"
        "15:\n\t"
        "asr  r5\n\t"
        "ror  r4\n\t"
        "ror  r3\n\t"
        "ror  r2\n\t"
        "dec  r25\n\t"
        "brne 15b\n"
        "16:\n\t"
        "adc  r2, r15\n\t"
        "adc  r3, r15\n\t"
        "adc  r4, r15\n\t"
        "adc  r5, r15\n\t"
        // pos += that, saturating.
        "ldd  r6, Z+12\n\t"
        "ldd  r7, Z+13\n\t"
        "ldd  r8, Z+14\n\t"
        "ldd  r9, Z+15\n\t"
        "add  r6, r2\n\t"
        "adc  r7, r3\n\t"
        "adc  r8, r4\n\t"
        "adc  r9, r5\n\t"
        "brvc 17f\n\t"
        "mov  r25, r9\n\t"
        "lsl  r25\n\t"
        "sbc  r25, r25\n\t"
        "mov  r6, r25\n\t"
        "mov  r7, r25\n\t"
        "mov  r8, r25\n\t"
        "subi r25, 0x80\n\t"
        "mov  r9, r25\n\t"
        "ori  r24, %[sat]\n"
        "17:\n\t"
        "std  Z+12, r6\n\t"
        "std  Z+13, r7\n\t"
        "std  Z+14, r8\n\t"
        "std  Z+15, r9\n"
        "40:\n\t"
        "adiw r30, 4\n\t"
        "dec  r13\n\t"
        "breq 41f\n\t"
        "rjmp 1b\n"
        // The flags: INT_ZERO_VELOCITY when still (bit 0 of r12), into
        // flags_ too, so that update() is a jump here.
        "41:\n\t"
        "sbrc r12, 0\n\t"
        "ori  r24, %[zero]\n\t"
        "std  Y+%[flags], r24\n\t"
        "clr  r1\n\t"
        "pop  r29\n\t"
        "pop  r28\n\t"
        "pop  r17\n\t"
        "pop  r16\n\t"
        "pop  r15\n\t"
        "pop  r14\n\t"
        "pop  r13\n\t"
        "pop  r12\n\t"
        "pop  r11\n\t"
        "pop  r10\n\t"
        "pop  r9\n\t"
        "pop  r8\n\t"
        "pop  r7\n\t"
        "pop  r6\n\t"
        "pop  r5\n\t"
        "pop  r4\n\t"
        "pop  r3\n\t"
        "pop  r2\n\t"
        "ret\n"
        // VEL_SHIFT: dv = round(a m / 2^(16 + k)), m = velLo_, k = velHi_
        // (1..16): p = a m (|p| < 2^31), t = floor(p / 2^16) its high half
        // (r5:r4, |t| < 2^15), shifted k bits; the last bit shifted out
        // added back (nested floors, as velStep), sign-extended into r5..r2.
        "20:\n\t"
        IT_MUL_ALO
        "mov  r25, r20\n"
        "21:\n\t"
        "asr  r5\n\t"
        "ror  r4\n\t"
        "dec  r25\n\t"               // DEC leaves C
        "brne 21b\n\t"
        "movw r2, r4\n\t"
        "adc  r2, r15\n\t"
        "adc  r3, r15\n\t"
        "mov  r4, r3\n\t"
        "lsl  r4\n\t"
        "sbc  r4, r4\n\t"
        "mov  r5, r4\n\t"
        "rjmp 30b\n\t"
        :
        : [sat] "n"(INT_SATURATED), [acc] "n"(IT_ACC_OFFSET),
          [hi] "n"(IT_HI_OFFSET), [mode] "n"(IT_MODE_OFFSET), [s2] "n"(IT_S2_OFFSET),
          [vel] "n"(IT_VEL_OFFSET), [flags] "n"(IT_FLAGS_OFFSET), [zero] "n"(INT_ZERO_VELOCITY));
}
#undef IT_SAT16
#undef IT_MULSS
#undef IT_MUL_ALO
#undef IT_ROUND_STORE
#endif

uint8_t MotionIntegrator::update(const int32_t lin[3], bangle_t yaw, bool still)
{
#ifdef __AVR__
    static_assert(offsetof(MotionIntegrator, pos_) == offsetof(MotionIntegrator, vel_) + 12,
                  "fx_int_update takes vel_ and pos_ as one array");
    static_assert(offsetof(MotionIntegrator, accWorld_) - offsetof(MotionIntegrator, posGain_) == IT_ACC_OFFSET &&
                  offsetof(MotionIntegrator, velHi_) - offsetof(MotionIntegrator, posGain_) == IT_HI_OFFSET &&
                  offsetof(MotionIntegrator, velLo_) == offsetof(MotionIntegrator, velHi_) + 2 &&
                  offsetof(MotionIntegrator, velMode_) - offsetof(MotionIntegrator, posGain_) == IT_MODE_OFFSET &&
                  offsetof(MotionIntegrator, posShift2_) - offsetof(MotionIntegrator, posGain_) == IT_S2_OFFSET &&
                  offsetof(MotionIntegrator, vel_) - offsetof(MotionIntegrator, posGain_) == IT_VEL_OFFSET &&
                  offsetof(FxGain, mant) == 0,
                  "fx_int_update reads the members at these offsets from posGain_");
    static_assert(offsetof(MotionIntegrator, flags_) - offsetof(MotionIntegrator, posGain_) == IT_FLAGS_OFFSET,
                  "fx_int_update stores flags_ at this offset from posGain_");
    return fx_int_update(lin, yaw, &posGain_, still ? 1u : 0u);
#else
    uint8_t flags = 0;
    // The horizontal components as 16-bit counts (+-2 g at the +-2 g range,
    // where the sensor's own axes saturate; clamped and flagged beyond), so
    // the turn below is four 16x16-bit products.
    const int16_t lx = sat16(lin[0], flags);
    const int16_t ly = sat16(lin[1], flags);
    const int16_t lz = sat16(lin[2], flags);
    // Levelled frame to world: turn by the heading, Rz(yaw). One table walk
    // gives |sin| and |cos| in Q15 (fxSinCosMagInline).
    uint16_t sm, cm;
    const uint8_t neg = fxSinCosMagInline((uint16_t)yaw, sm, cm);
    // Q15 magnitudes up to 32768 do not fit int16: halve them (Q14).
    const int16_t sy = (int16_t)((neg & FX_SIN_NEGATIVE) ? -(int16_t)((sm + 1u) >> 1) : (int16_t)((sm + 1u) >> 1));
    const int16_t cy = (int16_t)((neg & FX_COS_NEGATIVE) ? -(int16_t)((cm + 1u) >> 1) : (int16_t)((cm + 1u) >> 1));
    // Q14 products rounded back to counts (|sum| <= 2^30: no overflow).
    accWorld_[0] = q14ToCountsSat(fxMulSS(lx, cy) - fxMulSS(ly, sy), flags);
    accWorld_[1] = q14ToCountsSat(fxMulSS(lx, sy) + fxMulSS(ly, cy), flags);
    accWorld_[2] = lz;
    return steps(still, flags);
#endif
}

#ifndef __AVR__
// The velocity and position steps in C: the host's form of fx_int_update's
// (which takes every gain begin() sets, so the AVR needs no C form). Out of
// line, as it was on the AVR, so that update() needs no stack frame.
uint8_t MotionIntegrator::steps(bool still, uint8_t flags)
{
    // Velocity, then position (semi-implicit Euler: the position takes the
    // updated velocity). The form of each step is chosen once per sample,
    // outside the loops, with the gain in registers: short loops that keep
    // few 32-bit values live, so nothing spills to the stack. accWorld_
    // holds int16 counts (update() saturated them).
    if (still) {
        for (uint8_t i = 0; i < 3; ++i) vel_[i] = 0;
        flags |= INT_ZERO_VELOCITY;
    } else if (velShift1_ >= 8 && velShift1_ <= 15) {
        // Gain shift 9..16 (0.5 to 64 um/s per count: 1 and 2 ms at +-2 g
        // and the usual rates): with M = mant 2^(16 - shift) = velHi_ 2^16 +
        // velLo_ (velHi_ <= 127), acc * mant / 2^shift = acc * M / 2^16 and
        // rounding that by 2^16 is a byte move: two 16x16-bit products, no
        // bit loop, the same bits. acc * velLo_ + 2^15 < 2^31: no overflow.
        const uint16_t hi = velHi_, lo = velLo_;
        for (uint8_t i = 0; i < 3; ++i) {
            const int16_t a = (int16_t)accWorld_[i];
            const int32_t dv = fxMulSU(a, hi) + ((fxMulSU(a, lo) + 32768L) >> 16);
            vel_[i] = addSat(vel_[i], dv, flags);
        }
    } else {
        // Every other shift (0..8, 17..32) by the general rounding of
        // velStep: the AVR's aligned form for 0..8 and its shift form for
        // 17..32 must give these bits (test_integrator_identity.py).
        for (uint8_t i = 0; i < 3; ++i) vel_[i] = addSat(vel_[i], velStep((int16_t)accWorld_[i]), flags);
    }
    // Position gain shift 17..35 (begin()): fxMulGainShr with s2 = 1..19.
    const uint16_t m = posGain_.mant;
    const uint8_t s2 = posShift2_;
    for (uint8_t i = 0; i < 3; ++i) {
        const int32_t v = vel_[i];
        if (v != 0) pos_[i] = addSat(pos_[i], fxMulGainShr(v, m, s2), flags);
    }
    flags_ = flags;
    return flags;
}
#endif

int32_t MotionIntegrator::velocity_mm_s(uint8_t axis) const
{
    return divRound1000(velocity_um_s(axis));
}

int32_t MotionIntegrator::position_mm(uint8_t axis) const
{
    return divRound1000(position_um(axis));
}
