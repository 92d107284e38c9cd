#!/usr/bin/python3
"""build/gc-eval: correct rows against a float64 reference computed here from
the paper's equations (28)-(30) (tan form) and from the exact levelling;
malformed rows refused with their line numbers; header; --mode."""
import math
import os
import random
import sys
from fractions import Fraction

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, run, BUILD  # noqa: E402

GC_EVAL = os.path.join(BUILD, "gc-eval")
HEADER = "ax,ay,az,alpha_deg,beta_deg,mu_deg"


def bangle(deg_text):
    """Degrees (decimal text) -> binary angle, round half away from zero, mod 65536."""
    v = Fraction(deg_text) * 65536 / 360
    q = math.floor(abs(v) + Fraction(1, 2))
    q = -q if v < 0 else q
    q &= 0xFFFF
    return q - 65536 if q >= 32768 else q


def rad(b):
    return b * 2 * math.pi / 65536


def paper_ref(ax, ay, az, a, b, m):
    ta, tb, tm = math.tan(a), math.tan(b), math.tan(m)
    dx = math.sqrt(1 + tm * tm + tb * tb)   # (22)
    dy = math.sqrt(tm * tm + 1 + ta * ta)   # (14)
    dz = math.sqrt(tb * tb + ta * ta + 1)   # (6)
    return (ax / dx - tm * ay / dy - tb * az / dz,      # (28)
            -tm * ax / dx + ay / dy - ta * az / dz,     # (29)
            tb * ax / dx + ta * ay / dy + az / dz)      # (30)


def exact_ref(fx, fy, fz, roll, pitch):
    cr, sr, cp, sp = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch)
    vx, vy, vz = fx, cr * fy - sr * fz, sr * fy + cr * fz          # Rx(roll) f
    return (cp * vx + sp * vz, vy, -sp * vx + cp * vz)            # Ry(pitch) v


def gc_eval(text, *args):
    return run([GC_EVAL] + list(args), stdin=text.encode())


def parse_out(out):
    return [tuple(int(v) for v in line.split(",")) for line in out.splitlines()]


LIMIT = 15474   # 85 deg


def main():
    rng = random.Random(2024)
    rows = []
    for _ in range(3000):
        ax, ay, az = (rng.randint(-32768, 32767) for _ in range(3))
        angs = ["%.3f" % rng.uniform(-85, 85) for _ in range(3)]
        if rng.random() < 0.2:
            angs[2] = "0"
        rows.append((ax, ay, az, angs))
    # out-of-domain rows, all must be flagged
    bad_rows = [(100, 200, 16000, ["90", "0", "0"]), (0, 0, 16384, ["-120.5", "30", "0"]),
                (5, 5, 5, ["10", "85.01", "0"]), (1, 2, 3, ["0", "0", "-89.999"])]
    text = HEADER + "\n" + "".join("%d,%d,%d,%s,%s,%s\n" % (r[0], r[1], r[2], *r[3]) for r in rows + bad_rows)

    rc, out, err = gc_eval(text)
    check("paper_runs", rc == 0 and not err, "exit %d, stderr %r" % (rc, err[:200]))
    got = parse_out(out) if rc == 0 else []
    check("paper_one_row_per_input", len(got) == len(rows) + len(bad_rows),
          "%d output rows for %d inputs" % (len(got), len(rows) + len(bad_rows)))
    if len(got) == len(rows) + len(bad_rows):
        worst, where, flagged = 0.0, "", 0
        for (ax, ay, az, angs), g in zip(rows, got):
            b = [bangle(a) for a in angs]
            ref = paper_ref(ax, ay, az, *(rad(x) for x in b))
            e = max(abs(g[i] - ref[i]) for i in range(3))
            if e > worst:
                worst, where = e, "%r -> %r, reference %r" % ((ax, ay, az, angs), g, ref)
            flagged |= g[3]
        print("# gc-eval paper mode: worst %.3f counts over %d rows" % (worst, len(rows)))
        check("paper_rows_match_reference", worst <= 8.0, "worst %.3f counts: %s" % (worst, where))
        check("paper_in_domain_unflagged", flagged == 0, "flags %d" % flagged)
        want_flags = []
        for (ax, ay, az, angs) in bad_rows:
            f = 0
            for bit, a in zip((1, 2, 4), angs):
                if abs(bangle(a)) > LIMIT:
                    f |= bit
            want_flags.append(f)
        got_flags = [g[3] for g in got[len(rows):]]
        check("paper_out_of_domain_flagged", got_flags == want_flags and all(want_flags),
              "flags %r, want %r" % (got_flags, want_flags))

    # exact mode: alpha = roll, beta = -pitch, mu ignored; roll +-180, pitch +-90
    erows = []
    for _ in range(2000):
        ax, ay, az = (rng.randint(-32768, 32767) for _ in range(3))
        erows.append((ax, ay, az, ["%.2f" % rng.uniform(-180, 180), "%.2f" % rng.uniform(-90, 90),
                                   "%.1f" % rng.uniform(-180, 180)]))
    rc, out, err = gc_eval("".join("%d,%d,%d,%s,%s,%s\n" % (r[0], r[1], r[2], *r[3]) for r in erows),
                           "--mode", "exact")
    got = parse_out(out) if rc == 0 else []
    check("exact_runs", rc == 0 and len(got) == len(erows), "exit %d, %d rows, stderr %r" % (rc, len(got), err[:200]))
    if len(got) == len(erows):
        worst, where = 0.0, ""
        for (ax, ay, az, angs), g in zip(erows, got):
            roll, beta = rad(bangle(angs[0])), rad(bangle(angs[1]))
            ref = exact_ref(ax, ay, az, roll, -beta)
            e = max(abs(g[i] - ref[i]) for i in range(3))
            if e > worst:
                worst, where = e, "%r -> %r, reference %r" % ((ax, ay, az, angs), g, ref)
        print("# gc-eval exact mode: worst %.3f counts over %d rows" % (worst, len(erows)))
        check("exact_rows_match_reference", worst <= 8.0, "worst %.3f counts: %s" % (worst, where))
        check("exact_never_flagged", all(g[3] == 0 for g in got), "some rows flagged")

    # header only on line 1; without header too
    rc, out, err = gc_eval("0,0,16384,0,0,0\n")
    check("no_header_ok", rc == 0 and out.strip() == "0,0,16384,0", "exit %d out %r err %r" % (rc, out, err))
    rc, out, err = gc_eval("0,0,16384,0,0,0\n" + HEADER + "\n")
    check("header_later_refused", rc != 0 and "line 2:" in err and out == "", "exit %d err %r" % (rc, err))

    # malformed rows: each refused with its line number, nothing on stdout
    good = "1,2,3,4,5,6\n"
    cases = [
        ("too_few_fields", "1,2,3,4,5", "5 fields"),
        ("too_many_fields", "1,2,3,4,5,6,7", "7 fields"),
        ("empty_field", "1,,3,4,5,6", "empty field"),
        ("empty_angle", "1,2,3,4,5,", "empty field"),
        ("non_number", "1,2,abc,4,5,6", "not a number"),
        ("trailing_junk", "1,2,3,4,5,6x", "trailing junk"),
        ("count_decimal", "1.5,2,3,4,5,6", "trailing junk"),
        ("count_too_big", "1,2,32768,4,5,6", "outside int16"),
        ("count_too_small", "-32769,2,3,4,5,6", "outside int16"),
        ("two_dots", "1,2,3,4.5.6,5,6", "trailing junk"),
        ("bare_sign", "1,2,3,-,5,6", "not a number"),
        ("empty_line", "", "empty line"),
    ]
    for name, row, what in cases:
        text = HEADER + "\n" + good + good + row + "\n" + good
        rc, out, err = gc_eval(text)
        check("refuses_" + name, rc == 1 and out == "" and ("gc-eval: line 4: " in err) and what in err,
              "row %r: exit %d, stdout %r, stderr %r" % (row, rc, out[:80], err.strip()))

    # --mode
    rc, out, err = gc_eval(good, "--mode", "fast")
    check("bad_mode_refused", rc == 2 and "fast" in err and out == "", "exit %d err %r" % (rc, err))
    rc, out, err = gc_eval(good, "--frobnicate")
    check("unknown_option_refused", rc == 2 and "frobnicate" in err, "exit %d err %r" % (rc, err))
    rc1, out1, _ = gc_eval("1000,2000,15000,30,40,0\n", "--mode", "paper")
    rc2, out2, _ = gc_eval("1000,2000,15000,30,40,0\n", "--mode", "exact")
    check("modes_differ_for_two_axis_tilt", rc1 == 0 and rc2 == 0 and out1 != out2, "%r %r" % (out1, out2))
    finish()


main()
