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

And the 1 kHz load firmware (test/firmware/load.cpp: DLPF 1, SMPLRT_DIV 0,
60 simulated seconds, CSV at 50 Hz) on both: the 32U4 takes every sample
(its end line, drdy = processed, dropped 0) with the same end line as the
328P, and its CPU awake share (mpusim --load) within 0.5 points of the
328P's.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, read_csv, tmp, ROOT, BUILD  # noqa: E402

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


def load_run(elf, *opts):
    sc = tmp("load32u4-still-noise.csv")
    with open(sc, "w") as f:
        # The part's clock 0.1 % fast, as in test/load/test_load.py: the
        # share is the mean over every phase against the AVR's timer.
        f.write("#! noise datasheet\n#! seed 5\n#! clock_ppm 1000\nt,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n")
    rc, out, err = mpusim(elf, *opts, "--scenario", sc, "--seconds", "70", "--load")
    end = [l for l in out.splitlines() if l.startswith("# end")]
    kv = dict(t.split("=") for t in err.split("load: ")[-1].split()) if "load: " in err else {}
    share = 100.0 * int(kv.get("awake", 0)) / max(1, int(kv.get("cycles", 1)))
    return rc, end, share


rc_u, end_u, share_u = load_run("load.elf")
rc_l, end_l, share_l = load_run(os.path.join(BUILD, "firmware-32u4", "load.elf"), "--mcu", "atmega32u4")
fields = dict(t.split("=") for t in end_l[0].split()[2:]) if end_l else {}
check("1 kHz load on the 32U4: every sample taken (drdy = processed, 0 dropped, 0 errors)",
      rc_l == 0 and fields.get("processed") == fields.get("drdy") and int(fields.get("processed", 0)) > 59000
      and fields.get("dropped") == "0" and fields.get("errors") == "0", "rc=%d end=%r" % (rc_l, end_l))
check("1 kHz load: the 32U4's end line equals the 328P's", rc_u == 0 and end_u == end_l and end_u,
      "328P %r, 32U4 %r" % (end_u, end_l))
print("# CPU awake at 1 kHz: 328P %.2f %%, 32U4 %.2f %%" % (share_u, share_l))
check("1 kHz load: the 32U4's CPU awake share within 0.5 points of the 328P's (%.2f vs %.2f %%)" % (share_l, share_u),
      share_u > 0 and abs(share_l - share_u) <= 0.5, "32U4 %.2f %%, 328P %.2f %%" % (share_l, share_u))
finish()
