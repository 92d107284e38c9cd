#!/usr/bin/python3
"""The driver inside an Arduino sketch (Arduino core running: Timer0, Serial).

drv_arduino.ino, built by arduino-builder for the UNO, runs 1.5 simulated
seconds flat and still: begin() must succeed with the default 100 Hz rate
(DLPF 3: 1 kHz / (1 + 9), register map 4.2), every data-ready interrupt must
yield a sample (n == drdy, no overrun) and Z must read 1 g = 1000 mg. The
Mega build is a compile check of the ATmega2560 paths (INT4, PD0/PD1).
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, kv_lines, BUILD  # noqa: E402

uno = os.path.join(BUILD, "drv-sketches", "uno", "drv_arduino", "drv_arduino.ino.elf")
mega = os.path.join(BUILD, "drv-sketches", "mega", "drv_arduino", "drv_arduino.ino.elf")
check("arduino_mega_builds", os.path.exists(mega), "no %s (make driver)" % mega)
rc, out, err = mpusim(uno, "--seconds", "1.5")
check("arduino_ran", rc == 0, "rc=%d err=%r" % (rc, err[-300:]))
check("arduino_begin_ok", "begin=Ok" in out, "output %r" % out[:200])
d = {}
for x in kv_lines(out):
    d.update(x)
check("arduino_period", d.get("period_us") == "10000", "period_us=%s, want 10000" % d.get("period_us"))
rows = [x for x in kv_lines(out) if "n" in x]
check("arduino_samples_flow", len(rows) >= 6, "%d progress lines in 1.5 s (want >= 6 at 100 Hz)" % len(rows))
check("arduino_no_error", "error=" not in out, "output %r" % out[-300:])
for x in rows:
    n = int(x["n"])
    check("arduino_sample_%d" % n,
          x["az_mg"] == "1000" and x["drdy"] == x["n"] and x["overrun"] == "0",
          "line %r: want az_mg=1000, drdy == n, overrun 0" % x)
finish()
