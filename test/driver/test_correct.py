#!/usr/bin/python3
"""MPU6050Device::correctAxes() (the per-sample calibration subtraction,
assembly on the AVR) against its definition: every result of
test/firmware/drv_correct.cpp recomputed from the printed sample and
calibration as a - b clamped to [-32768, 32767]; with no calibration
(samples 0) the raw counts and Ok; with other ranges than the
calibration's the raw counts and CalibrationMismatch."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim  # noqa: E402

OK, MISMATCH = 0, None


def sat(v):
    return max(-32768, min(32767, v))


def main():
    import re
    hdr = open(os.path.join(os.path.dirname(__file__), "..", "..", "src", "mpu6050gravity", "mpu6050.h")).read()
    body = hdr[hdr.index("enum class MpuStatus"):]
    body = body[body.index("{") + 1:body.index("}")]
    names = [re.match(r"\s*(\w+)", l).group(1) for l in body.split("\n") if re.match(r"\s*\w+", l)]
    mismatch = names.index("CalibrationMismatch")
    rc, out, err = mpusim("drv_correct.elf", "--seconds", "20")
    lines = [l for l in out.splitlines() if l.startswith("c ")]
    check("correct_ran", rc == 0 and out.rstrip().endswith("done") and len(lines) == 1300,
          "rc=%d %d lines err=%s" % (rc, len(lines), err[-200:]))
    bad = []
    saturated = 0
    for k, l in enumerate(lines):
        f = l.split()
        st = int(f[1].split("=")[1])
        v = [int(x) for x in f[2:]]
        raw, off, res = v[0:6], v[6:12], v[12:18]
        if k < 1200:
            want, want_st = [sat(a - b) for a, b in zip(raw, off)], OK
            saturated += sum(1 for a, b in zip(raw, off) if a - b != sat(a - b))
        elif k < 1250:
            want, want_st = raw, OK
        else:
            want, want_st = raw, mismatch
        if res != want or st != want_st:
            bad.append((k, l, want, want_st))
    check("correct_matches_definition", not bad, "first: %r" % (bad[:2],))
    check("correct_saturation_exercised", saturated >= 50, "%d saturated subtractions" % saturated)
    finish()


if __name__ == "__main__":
    main()
