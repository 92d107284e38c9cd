// The part of the fixed-point math that the compensation links: the sin
// table and the register-level sin/cos fx_sincos_r (see fixed_point.h for
// ranges, error bounds and edge behaviour). The other functions of
// fixed_point.h live in objects of their own, by who links them:
// fixed_scalar.cpp (fxSinCosMag, single-value sin/cos, fxRsqrt and its
// table: the angle estimator and integrator), fixed_angle.cpp (atan2, angle
// conversions), fixed_sat.cpp (saturating arithmetic).
#include "fixed_point.h"
#include "fixed_mul.h"

#ifdef __AVR__
#include <avr/pgmspace.h>
#else
#define PROGMEM   // host build: the tables are ordinary const arrays
#endif

// sin(k h) (1 + h^2/16) in Q15, h = (pi/2) / 128, k = 0..128, rounded to
// nearest. Linear interpolation between entries falls short of sin by up to
// h^2/8 sin(x) (0.62 LSB); raising every entry by half of that (the factor
// 1 + h^2/16) centres the error: +-0.31 LSB, plus 0.5 LSB of rounding.
// Entry 0 stays 0 and entry 128 stays exactly 1.0 (32768 fits a uint16), so
// sin and cos are exact at multiples of 90 deg. Entry 129 repeats entry 127
// (sin is even about 90 deg): the lookup at exactly 90 deg reads the pair
// (128, 129) and weights entry 129 by zero, so no angle needs a special case.
// Declared in fixed_mul.h (read by fxQuarterSin there, by the assembly below
// and by fixed_scalar.cpp). `used, externally_visible`: the assembly names
// the table by its symbol, which link-time optimisation (the Arduino IDE
// builds with -flto) cannot see, so without them LTO drops or renames it
// and the link fails with "undefined reference to fx_sin_table".
extern "C" __attribute__((used, externally_visible)) const uint16_t fx_sin_table[130] FX_OWN_FLASH("fx_sin_table") = {
    0, 402, 804, 1206, 1608, 2009, 2411, 2811, 3212, 3612, 4011, 4410,
    4808, 5206, 5602, 5998, 6393, 6787, 7180, 7571, 7962, 8352, 8740, 9127,
    9512, 9896, 10279, 10660, 11039, 11417, 11793, 12167, 12540, 12910, 13279, 13646,
    14010, 14373, 14733, 15091, 15447, 15800, 16151, 16500, 16846, 17190, 17531, 17869,
    18205, 18538, 18868, 19196, 19520, 19842, 20160, 20476, 20788, 21097, 21403, 21706,
    22006, 22302, 22595, 22885, 23171, 23453, 23732, 24008, 24280, 24548, 24812, 25073,
    25330, 25583, 25833, 26078, 26320, 26557, 26791, 27020, 27246, 27467, 27684, 27897,
    28106, 28311, 28511, 28707, 28899, 29086, 29269, 29448, 29622, 29792, 29957, 30118,
    30274, 30426, 30573, 30715, 30853, 30986, 31114, 31238, 31357, 31472, 31581, 31686,
    31786, 31882, 31972, 32058, 32139, 32215, 32286, 32352, 32414, 32470, 32522, 32569,
    32611, 32647, 32680, 32707, 32729, 32746, 32758, 32766, 32768, 32766,
};


// ---- sin / cos --------------------------------------------------------------------

#ifdef __AVR__
// fxSinCosMag in assembly: the C form needed eight register saves around
// two inlined fxQuarterSin sequences (153 cycles); this one keeps everything
// in call-clobbered registers but three (about 95 cycles).
// ABI (avr-gcc): a in r25:r24, &sinMag in r23:r22, &cosMag in r21:r20,
// result in r24; r18..r27, r30, r31 are free to clobber, r16, r28, r29 are
// saved; r1 is zero on entry and on return.
// FX_QSIN: fxQuarterSin of XH:XL (destroyed) with T0, T1 as scratch; the
// result is T1L (high byte) : XH (low byte). Same steps as fxQuarterSin.
#define FX_QSIN(XL, XH, T0L, T0H, T1L, T1H)                                     \
    "lsl  " XL "\n\t"                                                         \
    "rol  " XH "\n\t"                                                         \
    "ldi  r30, lo8(fx_sin_table)\n\t"                                         \
    "ldi  r31, hi8(fx_sin_table)\n\t"                                         \
    "add  r30, " XH "\n\t"                                                    \
    "adc  r31, r1\n\t"                                                        \
    "add  r30, " XH "\n\t"                                                    \
    "adc  r31, r1\n\t"                                                        \
    "lpm  " T0L ", Z+\n\t"                                                    \
    "lpm  " T0H ", Z+\n\t"                                                    \
    "lpm  " T1L ", Z+\n\t"                                                    \
    "lpm  " T1H ", Z\n\t"                                                     \
    "sub  " T1L ", " T0L "\n\t"                                               \
    "sbc  " T1H ", " T0H "\n\t"                                               \
    "mul  " T1L ", " XL "\n\t"                                                \
    "lsl  r0\n\t"                                                             \
    "mov  " XH ", r1\n\t"                                                     \
    "clr  " T1L "\n\t"                                                        \
    "adc  " XH ", " T1L "\n\t"                                                \
    "adc  " T1L ", " T1L "\n\t"                                               \
    "mul  " T1H ", " XL "\n\t"                                                \
    "add  " XH ", r0\n\t"                                                     \
    "adc  " T1L ", r1\n\t"                                                    \
    "clr  r1\n\t"                                                             \
    "add  " XH ", " T0L "\n\t"                                                \
    "adc  " T1L ", " T0H "\n\t"

// fx_sincos_r: the body of fxSinCosMag with the results in registers, for
// assembly callers (the compensation) that keep them there: angle in
// r25:r24; |sin| in r21:r20, |cos| in r23:r22 and the quadrant in bits 7..6
// of r19 (the caller derives the signs it needs: sin < 0 when bit 7 is set,
// cos < 0 when bits 7 and 6 differ). Clobbers r0, r18..r27, r30, r31 only
// (no register saves: about 90 cycles with the call); r1 is zero on return.
// Not callable from C.
extern "C" __attribute__((naked, used, externally_visible, noinline)) FX_OWN_TEXT("fx_sincos_r") void fx_sincos_r()
{
    __asm__ volatile(
        "mov  r19, r25\n\t"        // quadrant q in bits 7..6
        "andi r25, 0x3F\n\t"       // x, the position in the quadrant
        "ldi  r22, 0\n\t"          // 16384 - x for cos x = sin(90deg - x)
        "ldi  r23, 0x40\n\t"
        "sub  r22, r24\n\t"
        "sbc  r23, r25\n\t"
        FX_QSIN("r24", "r25", "r18", "r20", "r21", "r26")   // sin x: r21:r25
        FX_QSIN("r22", "r23", "r18", "r20", "r27", "r26")   // cos x: r27:r23
        // Odd quadrant: sin a = cos x, cos a = sin x.
        "sbrc r19, 6\n\t"
        "rjmp 1f\n\t"
        "mov  r20, r25\n\t"
        "mov  r22, r23\n\t"
        "mov  r23, r27\n\t"
        "rjmp 2f\n"
        "1:\n\t"
        "mov  r20, r23\n\t"
        "mov  r22, r25\n\t"
        "mov  r23, r21\n\t"
        "mov  r21, r27\n"
        "2:\n\t"
        "ret\n\t");
}

#endif

