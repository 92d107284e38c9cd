// The paper's projections (6)-(8), (14)-(16), (22)-(24), element access of
// a compensation matrix and gcSat16 (declared in compensation.h): helpers
// for callers, kept out of compensation.cpp so that the per-sample
// compensation does not carry them.
#include "compensation.h"
#include "fixed_mul.h"

q15l_t gcElementQ15(const GcMatrix &mat, uint8_t r, uint8_t c)
{
    if (mat.ones & (1u << (3 * r + c))) return FX_Q15_ONE;
    return mat.m[r][c];
}

// round(a * v / 2^15) for a Q15 element v in [-32768, 32768], halves up.
static int32_t scaleQ15(int16_t a, q15l_t v)
{
    if (v == FX_Q15_ONE) return a;   // (a 2^15 + 2^14) >> 15 = a
    // |a v| <= 2^30; arithmetic shift (GCC): floor.
    return (fxMulSS(a, (int16_t)v) + 16384) >> 15;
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
    if (v > INT16_MAX) { flags |= GC_SATURATED; return INT16_MAX; }
    if (v < INT16_MIN) { flags |= GC_SATURATED; return INT16_MIN; }
    return (int16_t)v;
}
