#!/usr/bin/python3
"""The whole pipeline on the ATmega32U4 (Leonardo, Micro): the pipeline
firmware (test/firmware/pipeline.cpp) built for it (build/firmware-32u4/,
INT on pin 7 = INT6, output on USART1) and run under mpusim --mcu
atmega32u4, against the same firmware built for the ATmega328P.

The two MCUs share the AVR core's instruction timings, the TWI unit and the
timers the firmware uses, so the same scenario must give the same rows, bit
for bit: the demo scenario (calibration, roll, pitch, a turn while tilted,
a 1 m move, a two-axis tilt; datasheet noise) for 12 simulated seconds. On
top of the equality, the 32U4 run itself: rows through to the end, samples
counted at the configured 500 Hz, none dropped, no bus error.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, read_csv, ROOT, BUILD  # noqa: E402

SCENARIO = os.path.join(ROOT, "sim", "scenarios", "demo.csv")
ELF_32U4 = os.path.join(BUILD, "firmware-32u4", "pipeline.elf")

rc1, uno, err1 = mpusim("pipeline.elf", "--scenario", SCENARIO, "--seconds", "12")
rc2, leo, err2 = mpusim(ELF_32U4, "--mcu", "atmega32u4", "--scenario", SCENARIO, "--seconds", "12")
check("both runs end at the time limit (exit 0)", rc1 == 0 and rc2 == 0,
      "rc %d %r / %d %r" % (rc1, err1[-200:], rc2, err2[-200:]))
# The time limit may cut the last row short: complete rows only.
rows = [r for r in read_csv(leo) if r.get("timeouts") is not None]
check("the 32U4 run prints its rows to the end (50 a second after begin())", len(rows) >= 500,
      "%d rows" % len(rows))
if rows:
    last = rows[-1]
    t_s = int(last["t_ms"]) / 1000.0
    samples = int(last["samples"])
    check("32U4: samples taken at 500 Hz (+-1 % of t_ms)", abs(samples - 500 * t_s) <= 0.01 * 500 * t_s,
          "%d samples at t=%.2f s" % (samples, t_s))
    check("32U4: none dropped, no bus error", last["dropped"] == "0" and last["errors"] == "0",
          "dropped=%s errors=%s" % (last["dropped"], last["errors"]))
a, b = uno.splitlines(), leo.splitlines()
diff = [(i + 1, x, y) for i, (x, y) in enumerate(zip(a, b)) if x != y]
check("the 32U4 rows equal the 328P rows, bit for bit", len(a) == len(b) and not diff and len(a) > 500,
      "%d vs %d lines, first difference %r" % (len(a), len(b), diff[:1]))
finish()
