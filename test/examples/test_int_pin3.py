#!/usr/bin/python3
"""The IntOnPin3 example (the INT wire on Arduino pin 3) in the simulator,
on the scenario of ReadAngles (roll30.csv: still, then a roll to 30 deg
held from 3 s):
- the part's INT on PD3 (mpusim --int-pin 3): it starts, and no line from
  4 s on carries MG_NO_INT (the pulse arrives on pin 3) or any MG_BAD flag;
  roll within 0.5 deg of 30 and pitch within 0.5 deg of 0;
- the part's INT on PD2 (the wire on the other pin): those lines carry
  MG_NO_INT (0x800: the pulse is missing, samples are polled), still no
  MG_BAD flag, and the angles are as good.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, example_kv_rows, BUILD  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ELF = os.path.join(BUILD, "examples", "uno", "IntOnPin3", "IntOnPin3.ino.elf")
MG_NO_INT = 0x0800
# MG_BAD of src/mpu6050gravity/pipeline.h, written again on purpose.
MG_BAD = 0x0001 | 0x0008 | 0x0020 | 0x0040 | 0x0080 | 0x0200 | 0x0400


def lines(pin):
    rows = example_kv_rows("pin %s" % pin, ELF, os.path.join(HERE, "roll30.csv"), "6", "ready, INT on pin 3",
                           "roll_cdeg", "--int-pin", pin)
    return [(int(d["roll_cdeg"]), int(d["pitch_cdeg"]), int(d["flags"], 16)) for d in rows]


# Lines come every 100 ms from the end of begin() (about 1.1 s at the default
# 500 Hz with its 512 calibration samples): the last 15 lines are from after
# 4 s of a 6 s run.
for pin, want_flags in (("3", 0), ("2", MG_NO_INT)):
    rows = lines(pin)
    late = rows[-15:]
    check("pin %s: lines printed" % pin, len(rows) >= 40, "%d lines" % len(rows))
    wrong = [r for r in late if (r[2] & MG_NO_INT) != want_flags or (r[2] & MG_BAD)]
    check("pin %s: MG_NO_INT %s, no MG_BAD, on every late line" % (pin, "set" if want_flags else "clear"),
          late and not wrong,
          "first other: %r" % (wrong[0],) if wrong else "no lines")
    off = [r for r in late if abs(r[0] - 3000) > 50 or abs(r[1]) > 50]
    check("pin %s: roll 30 and pitch 0 within 0.5 deg" % pin, late and not off,
          "first off: %r" % (off[0],) if off else "no lines")
finish()
