// Gravity compensation of MPU-6050 accelerometer readings, in fixed point.
//
// Paper mode implements equations (28)-(30) of M. D. Glebov-Avilov and
// Yu. A. Polevoda, "Accounting for free-fall acceleration on the axes of a
// gyro-accelerometer" (RTU MIREA, 2024), exactly as printed:
//
//   (28) x_sum =  x_acc/Dx - tg(mu) y_acc/Dy - tg(beta) z_acc/Dz
//   (29) y_sum = -tg(mu) x_acc/Dx + y_acc/Dy - tg(alpha) z_acc/Dz
//   (30) z_sum =  tg(beta) x_acc/Dx + tg(alpha) y_acc/Dy + z_acc/Dz
//   (22) Dx = sqrt(1 + tg^2 mu + tg^2 beta)
//   (14) Dy = sqrt(tg^2 mu + 1 + tg^2 alpha)
//   (6)  Dz = sqrt(tg^2 beta + tg^2 alpha + 1)
//
// (The sign sums (25)-(27) of the paper taken literally give (x, -y, -z) at
// zero angles; the printed (28)-(30) are the self-consistent form and are what
// is implemented.) As a matrix, sum = M acc, with the columns of M
//   x: (1/Dx)(1, -tg mu, tg beta)   = (cb cm, -sm cb, sb cm) / Sbm
//   y: (1/Dy)(-tg mu, 1, tg alpha)  = (-sm ca, ca cm, sa cm) / Sam
//   z: (1/Dz)(-tg beta, -tg alpha, 1) = (-sb ca, -sa cb, ca cb) / Sab
// where sa = sin alpha, ca = cos alpha, ... and Sab = sqrt(1 - sa^2 sb^2)
// (likewise Sam, Sbm). This sin/cos form equals the tan form for angles below
// 90 deg and stays finite when one angle reaches 90 deg. Each column is a unit
// vector; it is computed as the product vector divided by its own length
// (Sab^2 = (ca cb)^2 + (sa cb)^2 + (sb ca)^2 = 1 - sa^2 sb^2), which keeps full
// relative precision when Sab is small (no 1 - x cancellation).
//
// The columns are the paper's projections: column x times x_acc gives
// (x_x, -x_y, x_z) of (22)-(24), column y times y_acc (-y_x, y_y, y_z) of
// (14)-(16), column z times z_acc (-z_x, -z_y, z_z) of (6)-(8); see
// gcProjectionsX/Y/Z.
//
// Angle convention (body axes = the MPU-6050's axes, world Z up, orientation
// as Z-Y-X Euler angles, R = Rz(yaw) Ry(pitch) Rx(roll) body to world; a still
// sensor reads f = g (-sin pitch, sin roll cos pitch, cos roll cos pitch)):
//   alpha = roll   (rotation about X)
//   beta  = -pitch (rotation about Y, with the paper's sign: beta = +pitch
//                   gives up to 1000 mg of error)
//   mu    = the paper's rotation about Z. Flat and still it has no effect;
//           otherwise it mixes X and Y with the block [[cm, -sm], [-sm, cm]],
//           whose determinant cos(2 mu) makes the map singular at +-45 deg and
//           orientation-reversing beyond. It is not yaw and the map is not a
//           rotation: use mu = 0 unless you know why you want it.
// With these angles a tilt about one axis is removed exactly. For a tilt about
// both axes the model is approximate (z_sum stays above g, X/Y keep up to
// 479 mg at +-80 deg); the angles must come from sensor fusion, not from the
// same accelerometer sample (that erases the linear acceleration).
//
// Exact mode levels the reading with the tilt rotation instead:
//   level = Ry(pitch) Rx(roll) f, linear = level - (0, 0, 1 g)
// which removes gravity exactly for any roll (+-180 deg) and pitch (+-90 deg),
// needs no square root and has no domain limit (mu is ignored: yaw does not
// change the levelled frame's Z).
//
// Units: accelerometer counts in, counts out (any range; 1 g = lsbPerG counts,
// e.g. 16384 at +-2 g), angles as binary angles (fixed_point.h: 65536 per
// turn; fxAngleFromCentideg converts). No floating point, no heap; the caller
// owns every state (GcMatrix); the module has no static RAM.
//
// Domain (paper mode): |alpha|, |beta|, |mu| above 85 deg (GC_ANGLE_LIMIT) are
// clamped to +-85 deg and flagged (GC_ALPHA_CLAMPED, ...). This also keeps two
// angles that share a denominator away from 90 deg together (0/0): with the
// clamp Sab^2 >= 0.0151. A flagged result is the model at the clamped angle,
// not at the angle given.
//
// Precision (measured by test/host/test_compensation.cpp against a float64
// reference of (28)-(30) in tan form, at 16384 LSB/g, full int16 inputs,
// angles within +-85 deg): see the worst error printed by that test; asserted
// at most 8 counts.
#ifndef MPU6050GRAVITY_COMPENSATION_H
#define MPU6050GRAVITY_COMPENSATION_H

#include <stdint.h>
#include "fixed_point.h"

enum class GcMode : uint8_t {
    Paper = 0,   // equations (28)-(30) as printed
    Exact = 1    // level = Ry(pitch) Rx(roll) f
};

// Flags byte of a result (bit set = condition happened).
static const uint8_t GC_ALPHA_CLAMPED = 0x01;  // |alpha| > 85 deg, clamped
static const uint8_t GC_BETA_CLAMPED  = 0x02;  // |beta| > 85 deg, clamped
static const uint8_t GC_MU_CLAMPED    = 0x04;  // |mu| > 85 deg, clamped
static const uint8_t GC_SATURATED     = 0x08;  // a value narrowed to int16 was clamped (gcSat16)
static const uint8_t GC_BAD_SCALE     = 0x10;  // lsbPerG <= 0: no linear acceleration computed
static const uint8_t GC_CLAMPED = GC_ALPHA_CLAMPED | GC_BETA_CLAMPED | GC_MU_CLAMPED;

// 85 deg as a binary angle: round(85 * 65536 / 360) = 15474 (85.0016 deg).
static const bangle_t GC_ANGLE_LIMIT = 15474;

// The 3x3 map from accelerometer counts to x_sum, y_sum, z_sum.
// Element (row r, col c) = m[r][c] / 32768 (Q15), except that an element of
// exactly +1.0 (a cosine of 0 deg, e.g. the diagonal at zero angles), which a
// Q15 int16 cannot hold, is marked by bit (3 r + c) of `ones` (m then holds
// 0). Read elements with gcElementQ15(). Keeping the elements in 16 bits
// makes every product of gcApply a 16x16-bit multiply on the AVR.
struct GcMatrix {
    q15_t m[3][3];
    uint16_t ones;
    GcMode mode;
    uint8_t flags;    // GC_*_CLAMPED found while computing the matrix
};

// Element (r, c) of the matrix in Q15 (q15l_t: [-32768, 32768]); r, c in 0..2.
q15l_t gcElementQ15(const GcMatrix &mat, uint8_t r, uint8_t c);

struct GcVector {
    int32_t x, y, z;  // counts
};

struct GcResult {
    GcVector sum;     // x_sum, y_sum, z_sum (paper) or level (exact), counts
    GcVector linear;  // gravity-free: (x_sum, y_sum, z_sum - 1 g), counts
    uint8_t flags;    // GC_* bits
};

// Compute the matrix for the angles (the expensive part: sin/cos and 1/sqrt).
// mode Paper: any mu (the mu = 0 fast path is taken when mu == 0); angles
// beyond +-85 deg are clamped and flagged. mode Exact: alpha = roll (any),
// beta = -pitch (any; +-90 deg is the gimbal point of the Euler angles, where
// levelling still works); mu is ignored; never flags.
// Returns the flags (also stored in mat.flags).
uint8_t gcComputeMatrix(GcMatrix &mat, GcMode mode, bangle_t alpha, bangle_t beta,
                        bangle_t mu);
// Paper mode with mu = 0: one 1/sqrt instead of three (columns x and y need
// none: (cb, 0, sb) and (0, ca, sa)). Same result as gcComputeMatrix(..., 0).
// AVR assembly: 754 cycles (gcComputeMatrix: Paper mu != 0 1,466, Exact
// 1,071; worst case, make bench).
uint8_t gcComputeMatrixMu0(GcMatrix &mat, bangle_t alpha, bangle_t beta);

// sum = M (ax, ay, az), rounded to nearest count: per row
// floor((sum of floor(a m / 2) + 2^13) / 2^14) (products halved so that
// three fit an int32; off the exact rounding by at most one count). Cannot
// overflow: each output is at most 3 * 32768 in magnitude (68 000 at worst
// for a real row of M), kept in int32. AVR assembly: 455 cycles.
void gcApply(const GcMatrix &mat, int16_t ax, int16_t ay, int16_t az, GcVector &sum);

// linear = (sum.x, sum.y, sum.z - lsbPerG). lsbPerG: counts per g, 1..32767
// (16384, 8192, 4096, 2048 for the four MPU-6050 ranges). lsbPerG <= 0:
// returns GC_BAD_SCALE and sets linear to sum unchanged; otherwise 0.
uint8_t gcLinear(const GcVector &sum, int16_t lsbPerG, GcVector &linear);

// One call: sum and linear. Returns the flags (also in out.flags).
// Paper mode: gcComputeMatrix + gcApply + gcLinear, bit for bit.
// Exact mode: the same levelling without forming the matrix, as two
// rotations through w = sa fy + ca fz (8 products instead of 4 + 9): within
// 2 counts of gcComputeMatrix + gcApply (their roundings differ), with the
// same precision bound.
// Cycles (ATmega328P, worst case, make bench): Exact 758, Paper with mu = 0
// 1,249, Paper with mu != 0 1,979 (three normalised columns; the matrix is
// built in out itself and gcApply's body runs on it under one set of
// register saves).
uint8_t gcCompensate(GcResult &out, GcMode mode, int16_t ax, int16_t ay, int16_t az,
                     bangle_t alpha, bangle_t beta, bangle_t mu, int16_t lsbPerG);

// Exact mode alone: gcCompensate(out, GcMode::Exact, ...) bit for bit,
// whatever mode and mu say (neither is read). A caller that never asks for
// Paper mode calls this instead of gcCompensate and so links without the
// paper model's code (about 2 KB of flash). gcCompensate's arguments:
// on the AVR it is the Exact-mode assembly itself (fx_gc_exact), which
// gcCompensate reaches by a jump with every argument in its register.
uint8_t gcCompensateExact(GcResult &out, GcMode mode, int16_t ax, int16_t ay, int16_t az,
                          bangle_t alpha, bangle_t beta, bangle_t mu, int16_t lsbPerG)
#ifdef __AVR__
    __asm__("fx_gc_exact")
#endif
    ;

// Exact mode from the sines and cosines of the tilt instead of the angles
// (roll = alpha, pitch = -beta; Q14, e.g. AngleEstimator::tilt(), which has
// them from its own step): gcCompensateExact without its two sin/cos.
// The Q14 values carry one bit less than the Q15 ones gcCompensateExact
// computes: within a count of gcCompensateExact(roll, -pitch) for a reading
// near 1 g at +-2 g, within 5 over the full int16 range (4 measured,
// test/host/test_compensation.cpp). Never flags but GC_BAD_SCALE.
// AVR assembly: 603 cycles worst case (make bench: compensate_tilt).
uint8_t gcCompensateTilt(GcResult &out, int16_t ax, int16_t ay, int16_t az, const FxTilt &tilt, int16_t lsbPerG);

// Exact mode in sensor axes: linear_body = f - g (-sin pitch,
// sin roll cos pitch, cos roll cos pitch) with roll = alpha, pitch = -beta,
// i.e. f - g (sin beta, sin alpha cos beta, cos alpha cos beta). Counts.
// lsbPerG as in gcLinear (GC_BAD_SCALE: out = f). AVR assembly: 570
// cycles (two sin/cos, five products).
uint8_t gcLinearBody(int16_t ax, int16_t ay, int16_t az, bangle_t alpha, bangle_t beta,
                     int16_t lsbPerG, GcVector &out);

// The paper's projections from a Paper-mode matrix, counts, each rounded:
//   gcProjectionsZ: (z_x, z_y, z_z) of (8), (7), (6) for z_acc
//   gcProjectionsY: (y_x, y_y, y_z) of (16), (14), (15) for y_acc
//   gcProjectionsX: (x_x, x_y, x_z) of (22), (23), (24) for x_acc
// (positive tan form as in the equations; (28)-(30) subtract z_x, z_y, y_x,
// x_y.) Meaningless for an Exact-mode matrix.
void gcProjectionsX(const GcMatrix &mat, int16_t xAcc, GcVector &p);
void gcProjectionsY(const GcMatrix &mat, int16_t yAcc, GcVector &p);
void gcProjectionsZ(const GcMatrix &mat, int16_t zAcc, GcVector &p);

// Narrow an output to int16 for callers that want 16-bit values: clamps and
// sets GC_SATURATED in flags when it does.
int16_t gcSat16(int32_t v, uint8_t &flags);

#endif
