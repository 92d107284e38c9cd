#!/usr/bin/python3
"""Generate build/gen/gc_vectors_data.h (a PROGMEM table) from
test/data/vectors.csv for test/firmware/gc_vectors.cpp.

Degrees become binary angles by the rule gc-eval uses: round(deg * 65536 /
360), halves away from zero, exactly from the decimal text, modulo 65536.
Usage: gen_vectors_header.py VECTORS.csv OUT.h
"""
import csv
import math
import sys
from fractions import Fraction


def bangle(text, where):
    try:
        v = Fraction(text) * 65536 / 360
    except (ValueError, ZeroDivisionError):
        sys.exit("gen_vectors_header.py: %s: angle %r is not a number" % (where, text))
    q = math.floor(abs(v) + Fraction(1, 2))
    q = (-q if v < 0 else q) & 0xFFFF
    return q - 65536 if q >= 32768 else q


def count(text, where):
    try:
        v = int(text)
    except ValueError:
        sys.exit("gen_vectors_header.py: %s: count %r is not an integer" % (where, text))
    if not -32768 <= v <= 32767:
        sys.exit("gen_vectors_header.py: %s: count %d outside int16" % (where, v))
    return v


def main(src, dst):
    rows = []
    with open(src, newline="") as f:
        reader = csv.DictReader(f)
        for n, r in enumerate(reader, 2):
            where = "%s:%d" % (src, n)
            ax, ay, az = (count(r[k], where) for k in ("ax_lsb", "ay_lsb", "az_lsb"))
            a, b, m = (bangle(r[k], where) for k in ("alpha_deg", "beta_deg", "mu_deg"))
            rows.append((int(r["id"]), ax, ay, az, a, b, m))
    if not rows:
        sys.exit("gen_vectors_header.py: %s: no rows" % src)
    with open(dst, "w") as f:
        f.write("// Generated from %s by test/math/gen_vectors_header.py; do not edit.\n" % src)
        f.write("// id, ax, ay, az (counts), alpha, beta, mu (binary angles)\n")
        f.write("static const int16_t kVectors[%d][7] PROGMEM = {\n" % len(rows))
        for r in rows:
            f.write("    {%s},\n" % ", ".join(str(v) for v in r))
        f.write("};\n")
        f.write("static const uint16_t kVectorCount = %d;\n" % len(rows))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
