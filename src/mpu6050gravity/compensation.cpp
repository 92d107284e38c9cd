// Gravity compensation, fixed point: equations (6)-(30) of Glebov-Avilov and
// Polevoda (2024) in their sin/cos form, and the exact tilt levelling. See
// compensation.h for the model, the angle convention, ranges and flags.
#include "compensation.h"

// Clamp an angle of the paper model to +-85 deg (GC_ANGLE_LIMIT), flagging it.
static bangle_t clampAngle(bangle_t a, uint8_t bit, uint8_t &flags)
{
    if (a > GC_ANGLE_LIMIT) { flags |= bit; return GC_ANGLE_LIMIT; }
    if (a < -GC_ANGLE_LIMIT) { flags |= bit; return (bangle_t)-GC_ANGLE_LIMIT; }
    return a;
}

// Store element (r, c) from its Q15 magnitude (0..32768) and sign; bit is
// 1 << (3 r + c), passed in by the caller (a constant there: a variable shift
// is a bit loop on the AVR).
static void setEl(GcMatrix &mat, uint8_t r, uint8_t c, uint16_t bit, uint16_t mag, bool negative)
{
    if (mag >= 32768u) {
        if (!negative) {
            mat.ones |= bit;
            mat.m[r][c] = 0;
            return;
        }
        mat.m[r][c] = INT16_MIN;
    } else {
        mat.m[r][c] = negative ? (q15_t)-(int16_t)mag : (q15_t)mag;
    }
    mat.ones &= (uint16_t)~bit;
}

q15l_t gcElementQ15(const GcMatrix &mat, uint8_t r, uint8_t c)
{
    if (mat.ones & (1u << (3 * r + c))) return FX_Q15_ONE;
    return mat.m[r][c];
}

// One column of M: the vector (n0, n1, n2) (Q30 magnitudes of products of two
// Q15 sines/cosines, signs in bits 0..2 of neg) divided by its length.
// Sab^2 = (ca cb)^2 + (sa cb)^2 + (sb ca)^2 is exactly 1 - sa^2 sb^2 (and
// likewise for Sam, Sbm), so this is the sin/cos form of (6)-(8), (14)-(16),
// (22)-(24); it never subtracts nearly equal numbers.
// Precondition: the largest n is at least 2^26 (true for |angles| <= 85 deg:
// the length is at least sqrt(1 - sin^4 85deg) = 0.123, the largest
// component at least 0.123 / sqrt 3 = 0.071 > 2^-4).
static void normColumn(GcMatrix &mat, uint8_t c, uint8_t colBit, uint32_t n0, uint32_t n1, uint32_t n2, uint8_t neg)
{
    uint32_t mx = n0 > n1 ? n0 : n1;
    if (n2 > mx) mx = n2;
    // Block scaling: r = (n << k) / 2^16 with k in 1..4 so that the largest r
    // lies in [2^14, 2^15]: 15 significant bits whatever the length.
    uint8_t k = 1;
    mx <<= 1;
    while (mx < 0x40000000UL && k < 4) {
        mx <<= 1;
        ++k;
    }
    const uint16_t r0 = (uint16_t)(((n0 << k) + 0x8000UL) >> 16);
    const uint16_t r1 = (uint16_t)(((n1 << k) + 0x8000UL) >> 16);
    const uint16_t r2 = (uint16_t)(((n2 << k) + 0x8000UL) >> 16);
    // Squared length, each square <= 2^30, the sum < 2^32.
    const uint32_t len2 = (uint32_t)r0 * r0 + (uint32_t)r1 * r1 + (uint32_t)r2 * r2;
    int8_t sh;
    const uint16_t y = fxRsqrt(len2, sh);   // 1/sqrt(len2 / 2^30) = y / 2^15 * 2^sh
    // r / sqrt(len2) in Q15 = r * y * 2^sh / 2^15 = (r * y) << (sh + 1) >> 16.
    // len2 >= 2^28, so sh <= 1; every element is at most 1, so the shifted
    // product stays below 2^31 + 2^15.
    const uint8_t up = (uint8_t)(sh + 1);
    setEl(mat, 0, c, colBit, (uint16_t)((((uint32_t)r0 * y << up) + 0x8000UL) >> 16), neg & 1);
    setEl(mat, 1, c, (uint16_t)(colBit << 3), (uint16_t)((((uint32_t)r1 * y << up) + 0x8000UL) >> 16), neg & 2);
    setEl(mat, 2, c, (uint16_t)(colBit << 6), (uint16_t)((((uint32_t)r2 * y << up) + 0x8000UL) >> 16), neg & 4);
}

// Product of two Q15 magnitudes, rounded to Q15.
static inline uint16_t mulQ15(uint16_t a, uint16_t b)
{
    return (uint16_t)fxShr15((uint32_t)a * b + 0x4000UL);
}

static bool sinNeg(uint8_t s) { return (s & FX_SIN_NEGATIVE) != 0; }
static bool cosNeg(uint8_t s) { return (s & FX_COS_NEGATIVE) != 0; }

uint8_t gcComputeMatrixMu0(GcMatrix &mat, bangle_t alpha, bangle_t beta)
{
    uint8_t flags = 0;
    alpha = clampAngle(alpha, GC_ALPHA_CLAMPED, flags);
    beta = clampAngle(beta, GC_BETA_CLAMPED, flags);
    uint16_t sa, ca, sb, cb;
    const uint8_t na = fxSinCosMag(alpha, sa, ca);
    const uint8_t nb = fxSinCosMag(beta, sb, cb);
    // |angle| <= 85 deg: the cosines are positive, only sines carry a sign.
    // Column x with mu = 0: Sbm = 1, so (1/Dx)(1, -tg mu, tg beta) = (cb, 0, sb).
    mat.ones = 0;
    setEl(mat, 0, 0, 0x001, cb, false);
    setEl(mat, 1, 0, 0x008, 0, false);
    setEl(mat, 2, 0, 0x040, sb, sinNeg(nb));
    // Column y with mu = 0: (1/Dy)(-tg mu, 1, tg alpha) = (0, ca, sa).
    setEl(mat, 0, 1, 0x002, 0, false);
    setEl(mat, 1, 1, 0x010, ca, false);
    setEl(mat, 2, 1, 0x080, sa, sinNeg(na));
    // Column z, (6)-(8): (1/Dz)(-tg beta, -tg alpha, 1) = (-sb ca, -sa cb, ca cb) / Sab.
    const uint8_t negZ = (uint8_t)((sinNeg(nb) ? 0 : 1) | (sinNeg(na) ? 0 : 2));
    normColumn(mat, 2, 4, (uint32_t)sb * ca, (uint32_t)sa * cb, (uint32_t)ca * cb, negZ);
    mat.mode = GcMode::Paper;
    mat.flags = flags;
    return flags;
}

static uint8_t computePaper(GcMatrix &mat, bangle_t alpha, bangle_t beta, bangle_t mu)
{
    if (mu == 0) return gcComputeMatrixMu0(mat, alpha, beta);
    uint8_t flags = 0;
    alpha = clampAngle(alpha, GC_ALPHA_CLAMPED, flags);
    beta = clampAngle(beta, GC_BETA_CLAMPED, flags);
    mu = clampAngle(mu, GC_MU_CLAMPED, flags);
    uint16_t sa, ca, sb, cb, sm, cm;
    // Within +-85 deg the cosines are positive: only the sine signs matter.
    const bool na = sinNeg(fxSinCosMag(alpha, sa, ca));
    const bool nb = sinNeg(fxSinCosMag(beta, sb, cb));
    const bool nm = sinNeg(fxSinCosMag(mu, sm, cm));
    // Column x, (22)-(24): (1/Dx)(1, -tg mu, tg beta) = (cb cm, -sm cb, sb cm) / Sbm.
    mat.ones = 0;
    normColumn(mat, 0, 1, (uint32_t)cb * cm, (uint32_t)sm * cb, (uint32_t)sb * cm,
               (uint8_t)((nm ? 0 : 2) | (nb ? 4 : 0)));
    // Column y, (14)-(16): (1/Dy)(-tg mu, 1, tg alpha) = (-sm ca, ca cm, sa cm) / Sam.
    normColumn(mat, 1, 2, (uint32_t)sm * ca, (uint32_t)ca * cm, (uint32_t)sa * cm,
               (uint8_t)((nm ? 0 : 1) | (na ? 4 : 0)));
    // Column z, (6)-(8): (1/Dz)(-tg beta, -tg alpha, 1) = (-sb ca, -sa cb, ca cb) / Sab.
    normColumn(mat, 2, 4, (uint32_t)sb * ca, (uint32_t)sa * cb, (uint32_t)ca * cb,
               (uint8_t)((nb ? 0 : 1) | (na ? 0 : 2)));
    mat.mode = GcMode::Paper;
    mat.flags = flags;
    return flags;
}

// level = Ry(pitch) Rx(roll) f with roll = alpha, pitch = -beta:
//   Rx f  = (fx, cr fy - sr fz, sr fy + cr fz)
//   Ry v  = (cp vx + sp vz, vy, -sp vx + cp vz)
// so with sp = -sb, cp = cb, sr = sa, cr = ca:
//   E = [[cb, -sb sa, -sb ca], [0, ca, -sa], [sb, cb sa, cb ca]].
static uint8_t computeExact(GcMatrix &mat, bangle_t alpha, bangle_t beta)
{
    uint16_t sa, ca, sb, cb;
    const uint8_t ga = fxSinCosMag(alpha, sa, ca);
    const uint8_t gb = fxSinCosMag(beta, sb, cb);
    const bool nsa = sinNeg(ga), nca = cosNeg(ga), nsb = sinNeg(gb), ncb = cosNeg(gb);
    mat.ones = 0;
    setEl(mat, 0, 0, 0x001, cb, ncb);
    setEl(mat, 0, 1, 0x002, mulQ15(sb, sa), !(nsb ^ nsa));
    setEl(mat, 0, 2, 0x004, mulQ15(sb, ca), !(nsb ^ nca));
    setEl(mat, 1, 0, 0x008, 0, false);
    setEl(mat, 1, 1, 0x010, ca, nca);
    setEl(mat, 1, 2, 0x020, sa, !nsa);
    setEl(mat, 2, 0, 0x040, sb, nsb);
    setEl(mat, 2, 1, 0x080, mulQ15(cb, sa), ncb ^ nsa);
    setEl(mat, 2, 2, 0x100, mulQ15(cb, ca), ncb ^ nca);
    mat.mode = GcMode::Exact;
    mat.flags = 0;
    return 0;
}

uint8_t gcComputeMatrix(GcMatrix &mat, GcMode mode, bangle_t alpha, bangle_t beta, bangle_t mu)
{
    if (mode == GcMode::Exact) return computeExact(mat, alpha, beta);
    return computePaper(mat, alpha, beta, mu);
}

// a * m / 2 for one element: a 16x16-bit product, or a * 2^14 for an
// element of +1.0 (from byte moves: (a << 16) as uint32, converted modulo
// 2^32 (GCC), then an arithmetic shift).
static inline int32_t halfProduct(int16_t a, q15_t m, bool one)
{
    if (one) return (int32_t)((uint32_t)(uint16_t)a << 16) >> 2;
    return ((int32_t)a * m) >> 1;
}

// floor((v + 2^13) / 2^14) from byte moves: the high word times 4 plus the
// top two bits of the low word (arithmetic shift of a negative high word:
// GCC, both targets).
static inline int32_t shrRound14(int32_t v)
{
    v += 8192;
    return (int32_t)(int16_t)(v >> 16) * 4 + (uint8_t)((uint8_t)(v >> 8) >> 6);
}

// round(sum of a_i m_i / 2^15). Each product is at most 2^30 in magnitude;
// halving each first keeps the sum of three inside int32.
static int32_t dotRow(const GcMatrix &mat, uint8_t r, int16_t a0, int16_t a1, int16_t a2)
{
    const uint16_t ones = (uint16_t)(mat.ones >> (3 * r));
    const q15_t *row = mat.m[r];
    const int32_t s = halfProduct(a0, row[0], ones & 1) + halfProduct(a1, row[1], ones & 2) +
                      halfProduct(a2, row[2], ones & 4);
    return shrRound14(s);
}

void gcApply(const GcMatrix &mat, int16_t ax, int16_t ay, int16_t az, GcVector &sum)
{
    sum.x = dotRow(mat, 0, ax, ay, az);   // (28)
    sum.y = dotRow(mat, 1, ax, ay, az);   // (29)
    sum.z = dotRow(mat, 2, ax, ay, az);   // (30)
}

uint8_t gcLinear(const GcVector &sum, int16_t lsbPerG, GcVector &linear)
{
    linear = sum;
    if (lsbPerG <= 0) return GC_BAD_SCALE;
    linear.z = sum.z - lsbPerG;
    return 0;
}

uint8_t gcCompensate(GcResult &out, GcMode mode, int16_t ax, int16_t ay, int16_t az,
                     bangle_t alpha, bangle_t beta, bangle_t mu, int16_t lsbPerG)
{
    GcMatrix mat;
    uint8_t flags = gcComputeMatrix(mat, mode, alpha, beta, mu);
    gcApply(mat, ax, ay, az, out.sum);
    flags |= gcLinear(out.sum, lsbPerG, out.linear);
    out.flags = flags;
    return flags;
}

// round(g * v / 2^15) for a Q15 value v.
static int32_t scaleQ15(int16_t g, q15l_t v)
{
    return (((int32_t)g * v) + 16384) >> 15;
}

uint8_t gcLinearBody(int16_t ax, int16_t ay, int16_t az, bangle_t alpha, bangle_t beta,
                     int16_t lsbPerG, GcVector &out)
{
    out.x = ax;
    out.y = ay;
    out.z = az;
    if (lsbPerG <= 0) return GC_BAD_SCALE;
    q15l_t sa, ca, sb, cb;
    fxSinCosQ15(alpha, sa, ca);
    fxSinCosQ15(beta, sb, cb);
    // Gravity in sensor axes: g (-sin pitch, sin roll cos pitch, cos roll cos pitch)
    // = g (sb, sa cb, ca cb).
    const int32_t sacb = (sa * cb + 16384) >> 15;
    const int32_t cacb = (ca * cb + 16384) >> 15;
    out.x -= scaleQ15(lsbPerG, sb);
    out.y -= scaleQ15(lsbPerG, sacb);
    out.z -= scaleQ15(lsbPerG, cacb);
    return 0;
}

// Column c of M times an acceleration, rounded: a * m / 2^15.
static void column(const GcMatrix &mat, uint8_t c, int16_t a, GcVector &p)
{
    p.x = scaleQ15(a, gcElementQ15(mat, 0, c));
    p.y = scaleQ15(a, gcElementQ15(mat, 1, c));
    p.z = scaleQ15(a, gcElementQ15(mat, 2, c));
}

void gcProjectionsX(const GcMatrix &mat, int16_t xAcc, GcVector &p)
{
    column(mat, 0, xAcc, p);   // (x_x, -x_y, x_z)
    p.y = -p.y;                // (23) x_y = tg(mu) x_acc / Dx
}

void gcProjectionsY(const GcMatrix &mat, int16_t yAcc, GcVector &p)
{
    column(mat, 1, yAcc, p);   // (-y_x, y_y, y_z)
    p.x = -p.x;                // (16) y_x = tg(mu) y_acc / Dy
}

void gcProjectionsZ(const GcMatrix &mat, int16_t zAcc, GcVector &p)
{
    column(mat, 2, zAcc, p);   // (-z_x, -z_y, z_z)
    p.x = -p.x;                // (8) z_x = tg(beta) z_acc / Dz
    p.y = -p.y;                // (7) z_y = tg(alpha) z_acc / Dz
}

int16_t gcSat16(int32_t v, uint8_t &flags)
{
    uint8_t sat = 0;
    const int16_t r = fxSat16(v, sat);
    if (sat) flags |= GC_SATURATED;
    return r;
}
