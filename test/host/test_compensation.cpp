// Precision and property tests of the gravity compensation (compensation.h)
// against float64 references written from the paper's equations in tan form
// (independent of the library's sin/cos form) and against test/data/vectors.csv.
#include "math_check.h"
#include "mpu6050gravity/compensation.h"

// ---- float64 references ---------------------------------------------------------

// Equations (28)-(30) in tan form, with Dx, Dy, Dz of (22), (14), (6).
static void paperRef(double ax, double ay, double az, double a, double b, double m, double out[3])
{
    const double ta = tan(a), tb = tan(b), tm = tan(m);
    const double Dx = sqrt(1 + tm * tm + tb * tb);
    const double Dy = sqrt(tm * tm + 1 + ta * ta);
    const double Dz = sqrt(tb * tb + ta * ta + 1);
    out[0] = ax / Dx - tm * ay / Dy - tb * az / Dz;
    out[1] = -tm * ax / Dx + ay / Dy - ta * az / Dz;
    out[2] = tb * ax / Dx + ta * ay / Dy + az / Dz;
}

// level = Ry(pitch) Rx(roll) f, by explicit matrix products.
static void exactRef(double fx, double fy, double fz, double roll, double pitch, double out[3])
{
    const double cr = cos(roll), sr = sin(roll), cp = cos(pitch), sp = sin(pitch);
    const double Rx[3][3] = {{1, 0, 0}, {0, cr, -sr}, {0, sr, cr}};
    const double Ry[3][3] = {{cp, 0, sp}, {0, 1, 0}, {-sp, 0, cp}};
    const double f[3] = {fx, fy, fz};
    double v[3];
    for (int i = 0; i < 3; ++i) v[i] = Rx[i][0] * f[0] + Rx[i][1] * f[1] + Rx[i][2] * f[2];
    for (int i = 0; i < 3; ++i) out[i] = Ry[i][0] * v[0] + Ry[i][1] * v[1] + Ry[i][2] * v[2];
}

static double maxErr(const GcVector &v, const double r[3])
{
    double e = fabs(v.x - r[0]);
    if (fabs(v.y - r[1]) > e) e = fabs(v.y - r[1]);
    if (fabs(v.z - r[2]) > e) e = fabs(v.z - r[2]);
    return e;
}

static bool inDomain(double deg) { return fabs(deg) <= 85.0; }

static const double kTolPaper = 8.0;   // counts at 16384 LSB/g (requirement)
static const double kTolExact = 8.0;

int main()
{
    std::vector<VecRow> rows = readVectors("test/data/vectors.csv");
    check("vectors_loaded", rows.size() == 197, "%zu rows, expected 197", rows.size());

    // ---- vectors: paper mode ----
    {
        double worstRef = 0, worstCsv = 0;
        int worstRefId = -1, worstCsvId = -1, n = 0, badFlags = 0, unflagged = 0, outside = 0;
        char badFlagRow[64] = "", unflaggedRow[64] = "";
        for (const VecRow &r : rows) {
            const bool domain = inDomain(r.alpha) && inDomain(r.beta) && inDomain(r.mu);
            const bangle_t a = degToBangle(r.alpha), b = degToBangle(r.beta), m = degToBangle(r.mu);
            GcResult res;
            const uint8_t flags = gcCompensate(res, GcMode::Paper, (int16_t)r.ax, (int16_t)r.ay,
                                               (int16_t)r.az, a, b, m, 16384);
            const bool outsideGroup = r.category == "H_exact90" || r.category == "H_beyond90";
            if (!domain || outsideGroup) {
                ++outside;
                if (!(flags & GC_CLAMPED)) {
                    ++unflagged;
                    snprintf(unflaggedRow, sizeof unflaggedRow, "id %d (%s)", r.id, r.category.c_str());
                }
                continue;
            }
            ++n;
            if (flags != 0) {
                ++badFlags;
                snprintf(badFlagRow, sizeof badFlagRow, "id %d flags 0x%02x", r.id, flags);
            }
            double ref[3];
            paperRef(r.ax, r.ay, r.az, bangleRad(a), bangleRad(b), bangleRad(m), ref);
            const double e = maxErr(res.sum, ref);
            if (e > worstRef) { worstRef = e; worstRefId = r.id; }
            const double csv[3] = {r.xs, r.ys, r.zs};
            const double ec = maxErr(res.sum, csv);
            if (ec > worstCsv) { worstCsv = ec; worstCsvId = r.id; }
        }
        printf("# vectors, paper mode: %d rows in domain, worst %.3f counts vs tan-form reference "
               "(id %d), %.3f vs the vectors' x/y/z_sum (id %d)\n",
               n, worstRef, worstRefId, worstCsv, worstCsvId);
        check("vectors_paper_vs_reference", n > 150 && worstRef <= kTolPaper,
              "%d rows, worst %.3f counts at id %d (limit %.0f)", n, worstRef, worstRefId, kTolPaper);
        check("vectors_paper_vs_csv_columns", n > 150 && worstCsv <= kTolPaper,
              "worst %.3f counts at id %d (limit %.0f)", worstCsv, worstCsvId, kTolPaper);
        check("vectors_in_domain_unflagged", badFlags == 0, "%d rows flagged, e.g. %s", badFlags, badFlagRow);
        check("vectors_out_of_domain_flagged", outside >= 7 && unflagged == 0,
              "%d of %d out-of-domain rows not flagged, e.g. %s", unflagged, outside, unflaggedRow);
    }

    // ---- vectors: exact mode against the exact_* columns (R f of the truth) ----
    {
        double worst = 0;
        int worstId = -1, n = 0, flagged = 0;
        for (const VecRow &r : rows) {
            if (isnan(r.ex) || isnan(r.roll)) continue;
            ++n;
            // alpha = roll, beta = -pitch (the convention of compensation.h).
            GcResult res;
            flagged |= gcCompensate(res, GcMode::Exact, (int16_t)r.ax, (int16_t)r.ay, (int16_t)r.az,
                                    degToBangle(r.roll), degToBangle(-r.pitch), 0, 16384);
            // The columns are R f with R = Rz(yaw) Ry Rx: turn the level
            // result by the yaw to compare.
            const double y = r.yaw * kPi / 180.0;
            const double wx = cos(y) * res.sum.x - sin(y) * res.sum.y;
            const double wy = sin(y) * res.sum.x + cos(y) * res.sum.y;
            const double e = fmax(fmax(fabs(wx - r.ex), fabs(wy - r.ey)), fabs(res.sum.z - r.ez));
            if (e > worst) { worst = e; worstId = r.id; }
        }
        printf("# vectors, exact mode: %d rows, worst %.3f counts vs exact_* (id %d)\n", n, worst, worstId);
        check("vectors_exact_vs_csv_columns", n >= 100 && worst <= kTolExact && flagged == 0,
              "%d rows, worst %.3f counts at id %d, flags 0x%02x", n, worst, worstId, flagged);
    }

    // ---- random inputs: paper mode, any mu, and the mu = 0 fast path ----
    {
        Rng rng(12345);
        double worst = 0, worst0 = 0;
        int flagged = 0;
        char where[160] = "", where0[160] = "";
        const int N = 20000;
        for (int i = 0; i < N; ++i) {
            const int16_t ax = rng.i16(), ay = rng.i16(), az = rng.i16();
            const bangle_t a = (bangle_t)rng.range(-GC_ANGLE_LIMIT, GC_ANGLE_LIMIT);
            const bangle_t b = (bangle_t)rng.range(-GC_ANGLE_LIMIT, GC_ANGLE_LIMIT);
            const bangle_t m = (bangle_t)rng.range(-GC_ANGLE_LIMIT, GC_ANGLE_LIMIT);
            GcMatrix mat;
            GcVector s;
            flagged |= gcComputeMatrix(mat, GcMode::Paper, a, b, m);
            gcApply(mat, ax, ay, az, s);
            double ref[3];
            paperRef(ax, ay, az, bangleRad(a), bangleRad(b), bangleRad(m), ref);
            double e = maxErr(s, ref);
            if (e > worst) {
                worst = e;
                snprintf(where, sizeof where, "acc (%d,%d,%d) angles (%d,%d,%d)", ax, ay, az, a, b, m);
            }
            flagged |= gcComputeMatrixMu0(mat, a, b);
            gcApply(mat, ax, ay, az, s);
            paperRef(ax, ay, az, bangleRad(a), bangleRad(b), 0.0, ref);
            e = maxErr(s, ref);
            if (e > worst0) {
                worst0 = e;
                snprintf(where0, sizeof where0, "acc (%d,%d,%d) angles (%d,%d)", ax, ay, az, a, b);
            }
        }
        printf("# random paper mode (%d inputs, full int16, |angles| <= 85 deg): worst %.3f counts "
               "at %s\n", N, worst, where);
        printf("# random paper mode, mu = 0 fast path: worst %.3f counts at %s\n", worst0, where0);
        check("random_paper_vs_reference", worst <= kTolPaper, "worst %.3f counts at %s", worst, where);
        check("random_paper_mu0_vs_reference", worst0 <= kTolPaper, "worst %.3f counts at %s", worst0, where0);
        check("random_paper_in_domain_unflagged", flagged == 0, "flags 0x%02x", flagged);
    }

    // ---- mu = 0 through gcComputeMatrix takes the fast path: same matrix ----
    {
        Rng rng(99);
        int diff = 0;
        for (int i = 0; i < 2000; ++i) {
            const bangle_t a = (bangle_t)rng.range(-20000, 20000), b = (bangle_t)rng.range(-20000, 20000);
            GcMatrix m1, m2;
            const uint8_t f1 = gcComputeMatrix(m1, GcMode::Paper, a, b, 0);
            const uint8_t f2 = gcComputeMatrixMu0(m2, a, b);
            if (f1 != f2 || memcmp(m1.m, m2.m, sizeof m1.m) != 0 || m1.ones != m2.ones) ++diff;
        }
        check("mu0_general_entry_equals_fast_path", diff == 0, "%d of 2000 matrices differ", diff);
    }

    // ---- projections (6)-(8), (14)-(16), (22)-(24), each against its own equation ----
    {
        Rng rng(777);
        double worst[3] = {0, 0, 0};
        for (int i = 0; i < 10000; ++i) {
            const int16_t acc = rng.i16();
            const bangle_t a = (bangle_t)rng.range(-GC_ANGLE_LIMIT, GC_ANGLE_LIMIT);
            const bangle_t b = (bangle_t)rng.range(-GC_ANGLE_LIMIT, GC_ANGLE_LIMIT);
            const bangle_t m = (bangle_t)rng.range(-GC_ANGLE_LIMIT, GC_ANGLE_LIMIT);
            const double ta = tan(bangleRad(a)), tb = tan(bangleRad(b)), tm = tan(bangleRad(m));
            GcMatrix mat;
            gcComputeMatrix(mat, GcMode::Paper, a, b, m);
            GcVector p;
            // (6) z_z = z/Dz, (7) z_y = tg(alpha) z/Dz, (8) z_x = tg(beta) z/Dz
            const double Dz = sqrt(tb * tb + ta * ta + 1);
            gcProjectionsZ(mat, acc, p);
            const double rz[3] = {tb * acc / Dz, ta * acc / Dz, acc / Dz};
            worst[2] = fmax(worst[2], maxErr(p, rz));
            // (14) y_y = y/Dy, (15) y_z = tg(alpha) y/Dy, (16) y_x = tg(mu) y/Dy
            const double Dy = sqrt(tm * tm + 1 + ta * ta);
            gcProjectionsY(mat, acc, p);
            const double ry[3] = {tm * acc / Dy, acc / Dy, ta * acc / Dy};
            worst[1] = fmax(worst[1], maxErr(p, ry));
            // (22) x_x = x/Dx, (23) x_y = tg(mu) x/Dx, (24) x_z = tg(beta) x/Dx
            const double Dx = sqrt(1 + tm * tm + tb * tb);
            gcProjectionsX(mat, acc, p);
            const double rx[3] = {acc / Dx, tm * acc / Dx, tb * acc / Dx};
            worst[0] = fmax(worst[0], maxErr(p, rx));
        }
        printf("# projections: worst %.3f (22)-(24), %.3f (14)-(16), %.3f (6)-(8) counts\n",
               worst[0], worst[1], worst[2]);
        check("projections_x_eq22_24", worst[0] <= 8.0, "worst %.3f counts (limit 8)", worst[0]);
        check("projections_y_eq14_16", worst[1] <= 8.0, "worst %.3f counts (limit 8)", worst[1]);
        check("projections_z_eq6_8", worst[2] <= 8.0, "worst %.3f counts (limit 8)", worst[2]);
    }

    // ---- exact mode: random roll +-180, pitch +-90, full int16 ----
    {
        Rng rng(4242);
        double worst = 0, worstBody = 0, worstMatrix = 0, worstPaths = 0, worstTilt = 0, worstTiltRef = 0;
        int flagged = 0, exactEntryDiffers = 0, tiltFlagsDiffer = 0;
        char where[160] = "";
        for (int i = 0; i < 20000; ++i) {
            const int16_t ax = rng.i16(), ay = rng.i16(), az = rng.i16();
            const bangle_t roll = rng.i16();
            const bangle_t pitch = (bangle_t)rng.range(-16384, 16384);
            const bangle_t beta = (bangle_t)(-pitch);
            GcResult res;
            flagged |= gcCompensate(res, GcMode::Exact, ax, ay, az, roll, beta, rng.i16(), 16384);
            // The Exact-only entry point: the same bits.
            GcResult only;
            const uint8_t onlyFlags =
                gcCompensateExact(only, GcMode::Paper, ax, ay, az, roll, beta, 1234, 16384);   // mode, mu not read
            if (onlyFlags != res.flags || only.flags != res.flags || only.sum.x != res.sum.x ||
                only.sum.y != res.sum.y || only.sum.z != res.sum.z || only.linear.x != res.linear.x ||
                only.linear.y != res.linear.y || only.linear.z != res.linear.z) {
                ++exactEntryDiffers;
            }
            double ref[3];
            exactRef(ax, ay, az, bangleRad(roll), bangleRad(pitch), ref);
            const double e = maxErr(res.sum, ref);
            if (e > worst) {
                worst = e;
                snprintf(where, sizeof where, "acc (%d,%d,%d) roll %d pitch %d", ax, ay, az, roll, pitch);
            }
            // linear = level - (0, 0, g)
            const double lin[3] = {ref[0], ref[1], ref[2] - 16384};
            worst = fmax(worst, maxErr(res.linear, lin));
            // From the tilt's Q14 sines and cosines (what the estimator
            // hands the pipeline): each is within one Q15 step (2^-15) of
            // the magnitude the angle form computes, so over the full int16
            // range the two differ by at most 2^-15 (|fx| + 2 |w| + |fy| +
            // |fz|) plus the roundings, under 5 counts (at 1 g: about 1).
            const FxTilt tilt = {fxSinQ14(roll), fxCosQ14(roll), fxSinQ14(pitch), fxCosQ14(pitch)};
            GcResult viaTilt;
            const uint8_t tiltFlags = gcCompensateTilt(viaTilt, ax, ay, az, tilt, 16384);
            if (tiltFlags != res.flags || viaTilt.flags != res.flags) ++tiltFlagsDiffer;
            const double levelled[3] = {(double)res.sum.x, (double)res.sum.y, (double)res.sum.z};
            const double linearAngles[3] = {(double)res.linear.x, (double)res.linear.y, (double)res.linear.z};
            worstTilt = fmax(worstTilt, fmax(maxErr(viaTilt.sum, levelled), maxErr(viaTilt.linear, linearAngles)));
            worstTiltRef = fmax(worstTiltRef, maxErr(viaTilt.sum, ref));
            // The matrix path (gcComputeMatrix + gcApply, as the pipeline
            // calls it): gcCompensate levels without the matrix, so the two
            // may differ by their roundings, not more than 2 counts.
            GcMatrix mat;
            GcVector viaMatrix;
            flagged |= gcComputeMatrix(mat, GcMode::Exact, roll, beta, 0);
            gcApply(mat, ax, ay, az, viaMatrix);
            worstMatrix = fmax(worstMatrix, maxErr(viaMatrix, ref));
            const double direct[3] = {(double)res.sum.x, (double)res.sum.y, (double)res.sum.z};
            worstPaths = fmax(worstPaths, maxErr(viaMatrix, direct));
            // linear_body = f - g (-sin pitch, sin roll cos pitch, cos roll cos pitch)
            GcVector body;
            flagged |= gcLinearBody(ax, ay, az, roll, beta, 16384, body);
            const double r = bangleRad(roll), p = bangleRad(pitch);
            const double rb[3] = {ax + 16384 * sin(p), ay - 16384 * sin(r) * cos(p),
                                  az - 16384 * cos(r) * cos(p)};
            worstBody = fmax(worstBody, maxErr(body, rb));
        }
        printf("# random exact mode (roll +-180, pitch +-90): worst %.3f counts at %s; "
               "linear_body worst %.3f\n", worst, where, worstBody);
        printf("# random exact mode, matrix path: worst %.3f counts; matrix path vs gcCompensate: "
               "worst %.0f counts\n", worstMatrix, worstPaths);
        check("random_exact_vs_reference", worst <= kTolExact, "worst %.3f counts at %s", worst, where);
        check("random_exact_matrix_path_vs_reference", worstMatrix <= kTolExact,
              "worst %.3f counts (limit %.0f)", worstMatrix, kTolExact);
        check("random_exact_paths_within_2_counts", worstPaths <= 2.0,
              "gcComputeMatrix + gcApply and gcCompensate differ by up to %.0f counts", worstPaths);
        check("random_exact_never_flagged", flagged == 0, "flags 0x%02x", flagged);
        check("random_exact_entry_equals_gcCompensate", exactEntryDiffers == 0,
              "%d of 20000 results differ", exactEntryDiffers);
        check("random_linear_body_vs_reference", worstBody <= 2.0, "worst %.3f counts (limit 2)", worstBody);
        printf("# random exact mode from the tilt (gcCompensateTilt): worst %.0f counts from the angle form, "
               "%.3f from the reference\n", worstTilt, worstTiltRef);
        check("random_tilt_entry_within_5_counts", worstTilt <= 5.0,
              "gcCompensateTilt and gcCompensateExact differ by up to %.0f counts", worstTilt);
        check("random_tilt_entry_vs_reference", worstTiltRef <= kTolExact, "worst %.3f counts (limit %.0f)",
              worstTiltRef, kTolExact);
        check("random_tilt_entry_flags", tiltFlagsDiffer == 0, "%d results flagged otherwise", tiltFlagsDiffer);
        // Fault path: a scale of 0 or below is flagged and leaves the
        // levelled reading as linear.
        GcResult bad;
        const FxTilt flat = {0, 16384, 0, 16384};
        const uint8_t bf = gcCompensateTilt(bad, 100, -200, 16000, flat, 0);
        check("tilt_entry_bad_scale", bf == GC_BAD_SCALE && bad.flags == GC_BAD_SCALE && bad.linear.x == 100 &&
                                          bad.linear.y == -200 && bad.linear.z == 16000 && bad.sum.z == 16000,
              "flags 0x%02x linear (%ld,%ld,%ld)", bf, (long)bad.linear.x, (long)bad.linear.y, (long)bad.linear.z);
    }

    // ---- physics: still sensor, one-axis tilt, paper mode removes gravity exactly ----
    {
        int bad = 0;
        char why[160] = "";
        for (int deg = -80; deg <= 80; deg += 5) {
            const double t = deg * kPi / 180.0;
            // roll only: f = g (0, sin roll, cos roll); alpha = roll
            int16_t fx = 0, fy = (int16_t)lround(16384 * sin(t)), fz = (int16_t)lround(16384 * cos(t));
            GcResult res;
            gcCompensate(res, GcMode::Paper, fx, fy, fz, degToBangle(deg), 0, 0, 16384);
            if (labs(res.linear.x) > 3 || labs(res.linear.y) > 3 || labs(res.linear.z) > 3) {
                ++bad;
                snprintf(why, sizeof why, "roll %d: linear (%ld,%ld,%ld)", deg, (long)res.linear.x,
                         (long)res.linear.y, (long)res.linear.z);
            }
            // pitch only: f = g (-sin pitch, 0, cos pitch); beta = -pitch
            fx = (int16_t)lround(-16384 * sin(t)); fy = 0; fz = (int16_t)lround(16384 * cos(t));
            gcCompensate(res, GcMode::Paper, fx, fy, fz, 0, degToBangle(-deg), 0, 16384);
            if (labs(res.linear.x) > 3 || labs(res.linear.y) > 3 || labs(res.linear.z) > 3) {
                ++bad;
                snprintf(why, sizeof why, "pitch %d: linear (%ld,%ld,%ld)", deg, (long)res.linear.x,
                         (long)res.linear.y, (long)res.linear.z);
            }
        }
        check("one_axis_tilt_gravity_removed", bad == 0, "%d cases, e.g. %s", bad, why);
        // identity at zero angles, exact
        GcResult res;
        gcCompensate(res, GcMode::Paper, -32768, 32767, -16384, 0, 0, 0, 16384);
        check("zero_angles_identity", res.sum.x == -32768 && res.sum.y == 32767 && res.sum.z == -16384,
              "got (%ld,%ld,%ld)", (long)res.sum.x, (long)res.sum.y, (long)res.sum.z);
    }

    // ---- out-of-domain angles: clamped, flagged, bounded, equal to the clamped model ----
    {
        Rng rng(31337);
        int wrongFlags = 0, mismatch = 0, unbounded = 0;
        char why[200] = "";
        for (int i = 0; i < 20000; ++i) {
            const int16_t ax = rng.i16(), ay = rng.i16(), az = rng.i16();
            const bangle_t a = rng.i16(), b = rng.i16();
            const bangle_t m = (i & 1) ? rng.i16() : 0;
            GcResult res;
            const uint8_t flags = gcCompensate(res, GcMode::Paper, ax, ay, az, a, b, m, 16384);
            const uint8_t want = (uint8_t)((abs(a) > GC_ANGLE_LIMIT ? GC_ALPHA_CLAMPED : 0) |
                                           (abs(b) > GC_ANGLE_LIMIT ? GC_BETA_CLAMPED : 0) |
                                           (abs(m) > GC_ANGLE_LIMIT ? GC_MU_CLAMPED : 0));
            if (flags != want || res.flags != want) {
                ++wrongFlags;
                snprintf(why, sizeof why, "angles (%d,%d,%d): flags 0x%02x, want 0x%02x", a, b, m, flags, want);
            }
            auto cl = [](bangle_t v) -> bangle_t {
                return v > GC_ANGLE_LIMIT ? GC_ANGLE_LIMIT : v < -GC_ANGLE_LIMIT ? (bangle_t)-GC_ANGLE_LIMIT : v;
            };
            GcResult r2;
            gcCompensate(r2, GcMode::Paper, ax, ay, az, cl(a), cl(b), cl(m), 16384);
            if (memcmp(&r2.sum, &res.sum, sizeof res.sum) != 0) ++mismatch;
            double ref[3];
            paperRef(ax, ay, az, bangleRad(cl(a)), bangleRad(cl(b)), bangleRad(cl(m)), ref);
            if (maxErr(res.sum, ref) > kTolPaper) ++unbounded;
        }
        check("out_of_domain_flags_exact", wrongFlags == 0, "%d wrong, e.g. %s", wrongFlags, why);
        check("out_of_domain_equals_clamped_model", mismatch == 0 && unbounded == 0,
              "%d differ from the clamped call, %d beyond %g counts of the clamped reference",
              mismatch, unbounded, kTolPaper);
    }

    // ---- apply: no overflow over the whole int16 input space, exact rounding ----
    {
        // Matrices with the largest row sums: all elements at +-1.0 (beyond any
        // real M) and the paper's worst row (alpha = beta = -85 deg).
        GcMatrix mats[3];
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                mats[0].m[r][c] = 0;   // every element +1.0
                mats[1].m[r][c] = ((r + c) & 1) ? INT16_MIN : 0;
            }
        mats[0].ones = 0x1FF;
        mats[1].ones = 0x155;   // +1.0 where r + c is even, -1.0 elsewhere
        gcComputeMatrix(mats[2], GcMode::Paper, -GC_ANGLE_LIMIT, -GC_ANGLE_LIMIT, -GC_ANGLE_LIMIT);
        long bad = 0;
        char why[200] = "";
        for (int k = 0; k < 3; ++k) {
            for (int32_t v = -32768; v <= 32767; v += (k == 2 ? 1 : 3)) {
                const int16_t ax = (int16_t)v, ay = (int16_t)(-1 - v), az = (int16_t)(v ^ 0x5A5A);
                const int16_t in[3][3] = {{ax, ax, ax}, {ax, ay, az}, {ax, (int16_t)-32768, ay}};
                for (int t = 0; t < 3; ++t) {
                    GcVector s;
                    gcApply(mats[k], in[t][0], in[t][1], in[t][2], s);
                    const int32_t got[3] = {s.x, s.y, s.z};
                    for (int r = 0; r < 3; ++r) {
                        // Exact integer reference: floor(sum / 2^15 + 1/2) of
                        // the halved products, as documented.
                        int64_t acc = 0;
                        for (int c = 0; c < 3; ++c) {
                            int64_t p = (int64_t)in[t][c] * gcElementQ15(mats[k], r, c);
                            acc += (p >= 0) ? p / 2 : -((-p + 1) / 2);   // floor(p / 2)
                        }
                        int64_t want = acc + 8192;
                        want = (want >= 0) ? want / 16384 : -((-want + 16383) / 16384);
                        // and close to the real-valued product
                        const double real = ((double)in[t][0] * gcElementQ15(mats[k], r, 0) +
                                             (double)in[t][1] * gcElementQ15(mats[k], r, 1) +
                                             (double)in[t][2] * gcElementQ15(mats[k], r, 2)) / 32768.0;
                        if (got[r] != want || fabs(got[r] - real) > 1.0) {
                            if (!bad)
                                snprintf(why, sizeof why, "matrix %d input (%d,%d,%d) row %d: got %ld want %lld (%.2f)",
                                         k, in[t][0], in[t][1], in[t][2], r, (long)got[r], (long long)want, real);
                            ++bad;
                        }
                    }
                }
            }
        }
        check("apply_no_overflow_full_int16", bad == 0, "%ld bad outputs, first: %s", bad, why);
        GcVector s;
        gcApply(mats[0], -32768, -32768, -32768, s);
        check("apply_extreme_value", s.x == -98304, "all -1.0 inputs x 1.0 gave %ld, want -98304", (long)s.x);
    }

    // ---- linear, bad scale, saturation flag ----
    {
        GcVector sum = {10, -20, 16384 + 100}, lin;
        uint8_t f = gcLinear(sum, 16384, lin);
        check("linear_subtracts_g", f == 0 && lin.x == 10 && lin.y == -20 && lin.z == 100,
              "flags 0x%02x linear (%ld,%ld,%ld)", f, (long)lin.x, (long)lin.y, (long)lin.z);
        f = gcLinear(sum, 0, lin);
        check("linear_bad_scale_flagged", f == GC_BAD_SCALE && lin.z == sum.z, "flags 0x%02x z %ld", f, (long)lin.z);
        GcResult res;
        f = gcCompensate(res, GcMode::Paper, 0, 0, 16384, 0, 0, 0, -1);
        check("compensate_bad_scale_flagged", (f & GC_BAD_SCALE) && res.flags == f, "flags 0x%02x", f);
        GcVector body;
        f = gcLinearBody(1, 2, 3, 0, 0, 0, body);
        check("linear_body_bad_scale_flagged", f == GC_BAD_SCALE && body.z == 3, "flags 0x%02x", f);
        uint8_t fl = 0;
        const int16_t a = gcSat16(69770, fl), b = gcSat16(-40000, fl);
        uint8_t fl2 = 0;
        const int16_t c = gcSat16(-32768, fl2);
        check("sat16_clamps_and_flags", a == 32767 && b == -32768 && fl == GC_SATURATED && c == -32768 && fl2 == 0,
              "got %d %d flags 0x%02x, %d flags 0x%02x", a, b, fl, c, fl2);
    }

    return finish();
}
