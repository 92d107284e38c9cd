#!/usr/bin/python3
"""Wake from sleep, and every accel/gyro full-scale range against physics.

Expected values: specific force R^T (0, 0, 1 g) for roll 30 deg is
(0, +0.5, cos 30) g and for pitch 30 deg (-0.5, 0, cos 30) g; a pure Euler
rate of 100 deg/s about one axis (the others 0) is a body rate of 100 deg/s
on that axis. Scales from the register map: 16384/8192/4096/2048 LSB per g,
131/65.5/32.8/16.4 LSB per deg/s. Unit conversions are checked against exact
fractions computed here, rounded half away from zero.
"""
import math
import os
import sys
from fractions import Fraction

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, tmp, kv_lines  # noqa: E402

FW = "drv_ranges.elf"
ACCEL_LSB = [16384, 8192, 4096, 2048]
GYRO_LSB = [Fraction(131), Fraction(655, 10), Fraction(328, 10), Fraction(164, 10)]
HEADER = "#! noise none\nt,roll,pitch,yaw,ax,ay,az\n"


def round_half_away(q):
    q = Fraction(q)
    n = (abs(q.numerator) * 2 + q.denominator) // (2 * q.denominator)
    return n if q >= 0 else -n


def run(name, rows):
    path = tmp("drv_ranges_%s.csv" % name)
    with open(path, "w") as f:
        f.write(HEADER + rows)
    rc, out, err = mpusim(FW, "--scenario", path, "--seconds", "5")
    check("ranges_%s_ran" % name, rc == 0 and "done=1" in out,
          "rc=%d out=%r err=%r" % (rc, out[-300:], err[-300:]))
    return kv_lines(out)


def accel_checks(name, lines, expect_g):
    rows = [d for d in lines if "arange" in d]
    check("ranges_%s_accel_rows" % name, len(rows) == 4, "rows %r" % rows)
    for d in rows:
        i = int(d["arange"])
        lsb = ACCEL_LSB[i]
        for ax, g in zip("xyz", expect_g):
            counts = int(d["a" + ax])
            want = g * lsb
            check("ranges_%s_accel_%dg_%s_counts" % (name, 2 << i, ax), abs(counts - want) <= 2,
                  "a%s=%d counts, physics %.1f (%.4f g at %d LSB/g)" % (ax, counts, want, g, lsb))
            mg = int(d["a%s_mg" % ax])
            check("ranges_%s_accel_%dg_%s_mg" % (name, 2 << i, ax),
                  mg == round_half_away(Fraction(counts * 1000, lsb)) and abs(mg - 1000 * g) <= 1.5,
                  "a%s_mg=%d from %d counts: exact %s, physics %.1f mg"
                  % (ax, mg, counts, round_half_away(Fraction(counts * 1000, lsb)), 1000 * g))


def gyro_checks(name, lines, expect_dps):
    rows = [d for d in lines if "grange" in d]
    check("ranges_%s_gyro_rows" % name, len(rows) == 4, "rows %r" % rows)
    for d in rows:
        i = int(d["grange"])
        lsb = GYRO_LSB[i]
        for ax, w in zip("xyz", expect_dps):
            counts = int(d["g" + ax])
            want = float(w * lsb)
            check("ranges_%s_gyro_%d_%s_counts" % (name, [250, 500, 1000, 2000][i], ax),
                  abs(counts - want) <= 2,
                  "g%s=%d counts, physics %.1f (%g deg/s at %s LSB)" % (ax, counts, want, w, float(lsb)))
            cd = int(d["g%s_cdps" % ax])
            exact = round_half_away(Fraction(counts) * 100 / lsb)
            check("ranges_%s_gyro_%d_%s_cdps" % (name, [250, 500, 1000, 2000][i], ax),
                  cd == exact and abs(cd - 100 * w) <= 15,
                  "g%s_cdps=%d from %d counts: exact %d, physics %d" % (ax, cd, counts, exact, 100 * w))


# Wake: before begin() the part is asleep (PWR_MGMT_1 reset value 0x40) and
# its data registers hold their reset value 0; after begin() SLEEP is clear
# and Z reads 1 g flat.
lines = run("flat", "0,0,0,0,0,0,0\n")
pre = next((d for d in lines if "pre_pwr" in d), {})
post = next((d for d in lines if "post_pwr" in d), {})
check("wake_asleep_before_begin", pre.get("pre_pwr") == str(0x40) and pre.get("pre_az") == "0",
      "before begin(): %r (want PWR_MGMT_1 64, ACCEL_ZOUT 0)" % pre)
check("wake_awake_after_begin", post.get("post_pwr") == str(0x01), "after begin(): %r" % post)
accel_checks("flat", lines, (0.0, 0.0, 1.0))

c30, s30 = math.cos(math.radians(30)), math.sin(math.radians(30))
accel_checks("roll30", run("roll30", "0,30,0,0,0,0,0\n"), (0.0, s30, c30))
accel_checks("pitch30", run("pitch30", "0,0,30,0,0,0,0\n"), (-s30, 0.0, c30))
# Rates: 100 deg/s Euler rate on one axis, the other angles 0 at all times.
gyro_checks("yaw100", run("yaw100", "0,0,0,0,0,0,0\n10,0,0,1000,0,0,0\n"), (0, 0, 100))
gyro_checks("roll100", run("roll100", "0,0,0,0,0,0,0\n10,1000,0,0,0,0,0\n"), (100, 0, 0))
# pitch stays below 90 deg while the firmware reads (t < 0.5 s).
gyro_checks("pitch100", run("pitch100", "0,0,0,0,0,0,0\n1,0,100,0,0,0,0\n"), (0, 100, 0))
finish()
