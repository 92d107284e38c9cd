#!/usr/bin/python3
"""Unit conversions on the AVR against exact rational values.

accel mg = x * 1000 / (16384 >> n), gyro centi-deg/s = x * 100 / (131, 65.5,
32.8, 16.4), temperature centi-degC = (x / 340 + 36.53) * 100 (register map
4.17-4.19), each rounded to nearest with halves away from zero, computed here
with fractions; for every edge case (including -32768 and 32767) and 300
pseudo-random counts. Cycle counts of each conversion are reported.
"""
import os
import sys
from fractions import Fraction

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, tmp, kv_lines, read_csv  # noqa: E402


def rha(q):
    q = Fraction(q)
    n = (abs(q.numerator) * 2 + q.denominator) // (2 * q.denominator)
    return n if q >= 0 else -n


ACCEL = [16384, 8192, 4096, 2048]
GYRO = [Fraction(131), Fraction(131, 2), Fraction(164, 5), Fraction(82, 5)]
mk = tmp("drv_convert_markers.csv")
rc, out, err = mpusim("drv_convert.elf", "--markers", mk, "--seconds", "10")
check("convert_ran", rc == 0 and "done=1" in out, "rc=%d err=%r" % (rc, err[-300:]))
rows = [d for d in kv_lines(out) if "x" in d]
check("convert_rows", len(rows) == 37 + 300, "%d rows" % len(rows))
xs = set(int(d["x"]) for d in rows)
check("convert_extremes_covered", -32768 in xs and 32767 in xs and 0 in xs, "inputs %r" % sorted(xs)[:5])
bad = {"accel": [], "gyro": [], "temp": []}
for d in rows:
    x = int(d["x"])
    for n in range(4):
        want = rha(Fraction(x * 1000, ACCEL[n]))
        if int(d["a%d" % n]) != want:
            bad["accel"].append((x, n, d["a%d" % n], want))
        want = rha(Fraction(x * 100) / GYRO[n])
        if int(d["g%d" % n]) != want:
            bad["gyro"].append((x, n, d["g%d" % n], want))
    want = rha((Fraction(x, 340) + Fraction(3653, 100)) * 100)
    if int(d["t"]) != want:
        bad["temp"].append((x, d["t"], want))
for k, v in bad.items():
    check("convert_%s_exact" % k, not v, "%d mismatches (x, range, got, want): %r" % (len(v), v[:5]))
# Spot values a reader can verify by hand.
spot = {int(d["x"]): d for d in rows}
check("convert_accel_1g", spot[16384]["a0"] == "1000" and spot[2048]["a3"] == "1000", "%r" % spot[16384])
check("convert_accel_half_away", spot[1024]["a0"] == "63" and spot[-1024]["a0"] == "-63",
      "1024 counts = 62.5 mg -> 63; got %s / %s" % (spot[1024]["a0"], spot[-1024]["a0"]))
check("convert_gyro_extremes", spot[-32768]["g3"] == "-199805" and spot[32767]["g0"] == "25013",
      "-32768 at 16.4 LSB -> %s, 32767 at 131 LSB -> %s" % (spot[-32768]["g3"], spot[32767]["g0"]))
check("convert_temp_zero_raw", spot[0]["t"] == "3653", "raw 0 -> %s centi-degC" % spot[0]["t"])

if os.path.exists(mk):
    marks = [(int(r["cycle"]), int(r["value"])) for r in read_csv(mk)]
    spans = {5: [], 7: [], 9: []}
    for (c0, v0), (c1, v1) in zip(marks, marks[1:]):
        if v0 in spans and v1 == v0 + 1:
            spans[v0].append(c1 - c0)
    for v, label in ((7, "accel_mg"), (5, "gyro_cdps"), (9, "temp_cdegC")):
        s = spans[v]
        if check("convert_%s_cycles_measured" % label, len(s) > 0, "no marker pairs %d/%d" % (v, v + 1)):
            print("%s: %d..%d cycles (mean %.0f), call included" % (label, min(s), max(s), sum(s) / len(s)))
finish()
