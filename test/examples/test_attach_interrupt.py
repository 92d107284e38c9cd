#!/usr/bin/python3
"""MPU6050Gravity in a sketch that uses attachInterrupt().

- The WithAttachInterrupt example (MPU6050_ATTACH_INTERRUPT, the INT pin
  handed to MPU6050Gravity::dataReady, an edge counter on pin 3) on the
  scenario of ReadAngles (roll30.csv: roll 30 deg held from 3 s):
  - the part's INT on pin 2 (the default): the pulse reaches the pipeline
    through the core's handler: no late line carries MG_NO_INT or an MG_BAD
    flag, roll within 0.5 deg of 30 and pitch of 0, and pin 3 saw no edge;
  - the part's INT on pin 3 (mpusim --int-pin 3): the sketch's own handler
    counts the part's 500 pulses a second (50 a line, within 1), and the
    pipeline, without its pulse, polls: MG_NO_INT on every late line,
    angles as good.
- test/arduino/sketches/attach_conflict (the same without
  MPU6050_ATTACH_INTERRUPT) must not link, on "multiple definition of
  `__vector_1'" (INT0, ATmega328P datasheet Table 12-6: vector 2), naming
  the core's WInterrupts and the library's pipeline_int_pin.cpp: the
  message the README's troubleshooting explains.
"""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, example_kv_rows, BUILD  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ELF = os.path.join(BUILD, "examples", "uno", "WithAttachInterrupt", "WithAttachInterrupt.ino.elf")
MG_NO_INT = 0x0800
# MG_BAD of src/mpu6050gravity/pipeline.h, written again on purpose.
MG_BAD = 0x0001 | 0x0008 | 0x0020 | 0x0040 | 0x0080 | 0x0200 | 0x0400
RATE_HZ = 500      # the default configuration: DLPF 2, divider 1 (RM 4.2)
LINE_MS = 100      # the example prints every 100 ms


def lines(pin):
    rows = example_kv_rows("pin %s" % pin, ELF, os.path.join(HERE, "roll30.csv"), "6",
                           "ready, INT through attachInterrupt()", "roll_cdeg", "--int-pin", pin)
    return [(int(d["roll_cdeg"]), int(d["pitch_cdeg"]), int(d["edges"]), int(d["flags"], 16)) for d in rows]


for pin, want_flags in (("2", 0), ("3", MG_NO_INT)):
    rows = lines(pin)
    late = rows[-15:]
    check("pin %s: lines printed" % pin, len(rows) >= 40, "%d lines" % len(rows))
    wrong = [r for r in late if (r[3] & MG_NO_INT) != want_flags or (r[3] & MG_BAD)]
    check("pin %s: MG_NO_INT %s, no MG_BAD, on every late line" % (pin, "set" if want_flags else "clear"),
          late and not wrong, "first other: %r" % (wrong[0],) if wrong else "no lines")
    off = [r for r in late if abs(r[0] - 3000) > 50 or abs(r[1]) > 50]
    check("pin %s: roll 30 and pitch 0 within 0.5 deg" % pin, late and not off,
          "first off: %r" % (off[0],) if off else "no lines")
    steps = [b[2] - a[2] for a, b in zip(late, late[1:])]
    if pin == "2":
        check("pin 2: no edge on pin 3", rows and all(r[2] == 0 for r in rows), "edges %r" % [r[2] for r in rows][-5:])
    else:
        per_line = RATE_HZ * LINE_MS // 1000
        print("# pin 3: edges per line %r" % sorted(set(steps)))
        check("pin 3: the sketch's handler counts the part's %d pulses a line" % per_line,
              steps and all(abs(s - per_line) <= 1 for s in steps), "steps %r" % steps)

p = os.path.join(BUILD, "arduino-sketches", "attach_conflict.log")
if check("attach_conflict: log", os.path.isfile(p), "no %s (make test builds it)" % p):
    text = open(p, encoding="utf-8", errors="replace").read()
    m = re.search(r"arduino-build\.sh exit status (\d+)\s*$", text)
    check("attach_conflict: refused", m is not None and m.group(1) != "0",
          "the sketch built (exit status %s): it must not" % (m and m.group(1)))
    check("attach_conflict: no ELF", not os.path.exists(os.path.join(BUILD, "arduino-sketches", "attach_conflict",
                                                                    "attach_conflict.ino.elf")), "an ELF was produced")
    check("attach_conflict: INT0's vector named", "multiple definition of `__vector_1'" in text,
          "no \"multiple definition of `__vector_1'\" in the log: %r" % text[-600:])
    check("attach_conflict: both sides named", "WInterrupts" in text and "pipeline_int_pin" in text,
          "the message must name the core's WInterrupts and the library's pipeline_int_pin.cpp")
finish()
