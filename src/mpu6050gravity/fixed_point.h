// Fixed-point arithmetic for MPU6050Gravity: named Q formats, binary angles,
// sin/cos, 1/sqrt, atan2 and saturating arithmetic, without floating point.
//
// Every function gives the same bits on the ATmega328P (avr-gcc, 16-bit int)
// and on a 32-bit or 64-bit host (g++): all arithmetic is done in explicitly
// sized types, every product is widened before it is formed, nothing shifts a
// negative number left. Right shifts of negative signed values are
// implementation-defined in C++11; both GCC back ends define them as
// arithmetic shifts (rounding toward minus infinity), and this code relies on
// that (documented where it happens).
//
// Error bounds below are the worst case over the whole input range measured
// against double precision by test/host/test_fixed_point.cpp, which asserts
// them. LSB = one unit of the output format.
//
// Saturation: functions that can exceed their output range clamp to the
// nearest representable value and OR FX_SATURATED into a sticky status byte
// the caller owns (`uint8_t &sat`); they never wrap. The caller clears it.
//
// Objects (so that a program links only what it calls): fixed_point.cpp has
// the sin table and fx_sincos_r (fxSinCosMag's body with register results,
// for the assembly: all the compensation takes), fixed_scalar.cpp
// fxSinCosMag, the single-value sin/cos, fxRsqrt and its table,
// fixed_angle.cpp atan2 and the angle conversions, fixed_sat.cpp the
// saturating arithmetic. The hot paths are
// AVR assembly (MUL/MULS/MULSU, LPM Z+) with C twins for the host; the
// identity firmware proves both give the same bits.
// Cycle counts below: ATmega328P in build/mpusim, call included, worst case
// over test/firmware/bench_gc.cpp's inputs (make bench).
#ifndef MPU6050GRAVITY_FIXED_POINT_H
#define MPU6050GRAVITY_FIXED_POINT_H

#include <stdint.h>

// ---- Q formats -------------------------------------------------------------
// q14_t: int16, 14 fraction bits (Q1.14). 1.0 = 16384, range [-2, 2).
//        Used where exactly +-1.0 must be representable in 16 bits
//        (fxSinQ14/fxCosQ14).
typedef int16_t q14_t;
// q15_t: int16, 15 fraction bits (Q0.15). 1.0 would be 32768 (not
//        representable), range [-1, 1 - 2^-15].
typedef int16_t q15_t;
// q15l_t: int32 holding a Q15 value, so that both -1.0 (-32768) and +1.0
//        (+32768) fit. Range used here: [-32768, 32768]. The elements of the
//        compensation matrix and fxSinQ15/fxCosQ15 use it.
typedef int32_t q15l_t;
// uq30_t: uint32, 30 fraction bits. 1.0 = 2^30, range [0, 4). Input of
//        fxRsqrt (a sum of squares of Q15 values).
typedef uint32_t uq30_t;

static const q14_t FX_Q14_ONE = 16384;
static const q15l_t FX_Q15_ONE = 32768;
static const uq30_t FX_UQ30_ONE = 1073741824UL;

// ---- binary angles -----------------------------------------------------------
// bangle_t: int16, 65536 units per turn (1 unit = 360/65536 deg = 0.00549 deg
// = 9.59e-5 rad). Wraps naturally: adding two angles in uint16 arithmetic and
// casting back gives the angle modulo one turn, which is correct for angles
// (not an overflow). Range [-32768, 32767] = [-180, +180) deg; +180 deg and
// -180 deg are both -32768.
typedef int16_t bangle_t;

static const bangle_t FX_ANGLE_90 = 16384;
static const int32_t FX_ANGLE_180 = 32768;   // as int32: -FX_ANGLE_180 is -180 deg

// Centi-degrees to binary angle: round to nearest of cdeg * 65536 / 36000
// (= cdeg * 2048 / 1125; there are no ties, 1125 being odd). Any int32 input;
// the result is taken modulo one turn (36000 -> 0, 18000 -> -32768).
// Exact (the rounding rule itself is the only error: at most 0.5 unit).
// Costs one 32-bit division (about 600 cycles on the AVR): convert settings
// once, not on every sample.
bangle_t fxAngleFromCentideg(int32_t cdeg);

// Binary angle to centi-degrees: round(a * 36000 / 65536), halves rounded
// toward +infinity. Range [-18000, 17999]. Exact to that rounding (0.5
// centi-degree). One 16x16-bit product (about 40 cycles).
int16_t fxAngleToCentideg(bangle_t a);

// ---- sin / cos ----------------------------------------------------------------
// From a quarter-wave table in flash (sin(k * 90deg / 128) in Q15, k =
// 0..128, centred for interpolation, plus one guard entry) with linear
// interpolation between entries: index and fraction from byte moves, the
// entry pair by one LPM Z+ run, one 16x8-bit product per value.
// Cycles: fxSinCosMag about 140 (both values), fxSinQ14/fxCosQ14 and
// fxSinQ15/fxCosQ15 about 85 (one value), fxSinCosQ15 245.
//
// fxSinCosMag: the magnitudes |sin a|, |cos a| in Q15 ([0, 32768]) and the
//   signs as a bit set (FX_SIN_NEGATIVE, FX_COS_NEGATIVE): the cheapest form
//   for 16x16-bit products. Error at most 2 LSB (measured 1.22).
static const uint8_t FX_SIN_NEGATIVE = 0x01;
static const uint8_t FX_COS_NEGATIVE = 0x02;
uint8_t fxSinCosMag(bangle_t a, uint16_t &sinMag, uint16_t &cosMag);
// fxSinQ15/fxCosQ15: any angle; result in q15l_t, range [-32768, 32768].
//   Error at most 2 LSB (2^-15; measured 1.22) against double; exact at
//   0, +-90, 180 deg.
q15l_t fxSinQ15(bangle_t a);
q15l_t fxCosQ15(bangle_t a);
// Both at once (one table walk; cheaper than two calls).
void fxSinCosQ15(bangle_t a, q15l_t &s, q15l_t &c);

// fxSinQ14/fxCosQ14: any angle; q14_t result in [-16384, 16384] (exactly
//   +-1.0 at +-90 deg). Error at most 1.5 LSB (2^-14; measured 1.11).
q14_t fxSinQ14(bangle_t a);
q14_t fxCosQ14(bangle_t a);

// The sines and cosines of a tilt (roll about X, pitch about Y), Q14, as
// fxSinQ14/fxCosQ14 give them: what the angle estimator keeps of its
// estimate and the exact levelling takes (gcCompensateTilt).
struct FxTilt {
    q14_t sinRoll, cosRoll, sinPitch, cosPitch;
};

// ---- 1/sqrt -------------------------------------------------------------------
// fxRsqrt(x): 1/sqrt(x) for x in uq30_t (x / 2^30), x in [1, 2^32 - 1].
// Returns the mantissa m (Q15, in [32768, 65535], i.e. [1, 2)) and sets
// `shift` so that 1/sqrt(x / 2^30) = (m / 32768) * 2^shift, shift in [-1, 15].
// Method: normalise x into (1/4, 1] by byte steps (4^4) then steps of 4,
// 25-entry table with linear interpolation (start within 1.5e-3), one Newton
// step from 16x16-bit products (the low-by-low halves from one 8x8 MUL).
// Error: at most 2 LSB of the mantissa (relative 6.1e-5; measured 0.51).
// Cycles: 329 worst (x = 1: three byte steps), about 285 for x in
// (2^28, 2^32).
// x = 0 (1/sqrt undefined): returns 0 (never a valid mantissa), shift = 0.
uint16_t fxRsqrt(uq30_t x, int8_t &shift);

// ---- atan2 --------------------------------------------------------------------
// fxAtan2(y, x): the angle of the vector (x, y) as a binary angle, for any
// int32 y, x (the full range, INT32_MIN included). Result in
// [-32768, 32767]: atan2(0, negative x) = -32768 (= +-180 deg).
// atan2(0, 0) has no direction: it returns 0 (the caller must not rely on it).
// Method: octant reduction, a 15-bit quotient by shift-and-subtract (no
// divide instruction on the AVR), a 65-entry atan table (flash) with linear
// interpolation. Error at most 2 units (0.011 deg; measured 1.08).
// Cycles: 466 worst for 16-bit inputs (more for 32-bit ones: up to 16
// single-bit steps bring den below 2^16).
bangle_t fxAtan2(int32_t y, int32_t x);

// ---- saturating arithmetic ------------------------------------------------
static const uint8_t FX_SATURATED = 0x01;   // sticky bit in the caller's status

// Clamp an int32 to int16; sets FX_SATURATED in `sat` when it clamps.
int16_t fxSat16(int32_t v, uint8_t &sat);
// a + b clamped to [INT16_MIN, INT16_MAX]; FX_SATURATED when clamped.
int16_t fxAddSat16(int16_t a, int16_t b, uint8_t &sat);
// a + b clamped to [INT32_MIN, INT32_MAX]; FX_SATURATED when clamped.
int32_t fxAddSat32(int32_t a, int32_t b, uint8_t &sat);
// acc + a * b (exact 32-bit product) clamped to int32; FX_SATURATED when
// clamped.
int32_t fxMacSat32(int32_t acc, int16_t a, int16_t b, uint8_t &sat);
// acc + round(a * b / 2^14) (b in Q14, product rounded half up) clamped to
// int16; FX_SATURATED when clamped. Exact apart from that rounding.
int16_t fxMacQ14Sat16(int16_t acc, int16_t a, q14_t b, uint8_t &sat);
// round(a * b / 2^14) for two Q14 values, clamped to int16 (only
// (-2)*(-2) = 4 and nearby exceed it); FX_SATURATED when clamped.
q14_t fxMulQ14Sat(q14_t a, q14_t b, uint8_t &sat);

// ---- shift helpers -------------------------------------------------------------
// Constant shifts that are not multiples of 8 become bit loops on the AVR
// under -Os (one cycle group per bit); these forms reach the same values with
// byte moves and at most a few single-bit shifts. Exact; no rounding.
// v >> 15 for v < 2^31.
static inline uint32_t fxShr15(uint32_t v) { return (v << 1) >> 16; }
// v >> 7 for a 16-bit v.
static inline uint16_t fxShr7(uint16_t v) { return (uint16_t)(((uint32_t)v << 1) >> 8); }

#endif
