#!/usr/bin/python3
"""The test firmware's decimal output (fw_put_u32 / fw_put_i32, used by
every CSV row the pipeline tests read) against Python's own formatting of
the same values: fixed edge values (digit-count and 16-bit boundaries,
extremes) and 600 pseudo-random values of every magnitude, regenerated here
with the firmware's xorshift32."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim  # noqa: E402

FIXED = [0, 1, 9, 10, 11, 99, 100, 999, 1000, 9999, 10000, 10001, 65535, 65536, 99999, 100000,
         999999999, 1000000000, 4294967295]


def s32(v):
    v &= 0xFFFFFFFF
    return v - (1 << 32) if v >= (1 << 31) else v


def expected():
    out = []
    for v in FIXED:
        out += ["u %d" % v, "i %d" % s32(v)]
    x = 12345
    for n in range(600):
        x ^= (x << 13) & 0xFFFFFFFF
        x ^= x >> 17
        x ^= (x << 5) & 0xFFFFFFFF
        v = x >> (n & 31)
        out += ["u %d" % v, "i %d" % s32(v if n & 1 else -v)]
    return out + ["end"]


def main():
    rc, out, err = mpusim("fw_numbers.elf", "--seconds", "5")
    got = out.splitlines()
    want = expected()
    check("numbers_run", rc == 0 and got[-1:] == ["end"], "rc=%d err=%s last=%r" % (rc, err[-200:], got[-1:]))
    bad = [(k, g, w) for k, (g, w) in enumerate(zip(got, want)) if g != w]
    check("numbers_lines", len(got) == len(want), "%d lines, expected %d" % (len(got), len(want)))
    check("numbers_match", not bad, "first mismatch (line, got, expected): %r" % (bad[:3],))
    finish()


if __name__ == "__main__":
    main()
