#!/usr/bin/python3
"""The part's clock off the AVR's (sim directive clock_ppm): PS 6.6 gives
-15 %..+10 % over temperature for the internal oscillator and 1 % for the
gyro PLL. The pipeline times its rules (the missing-pulse probe after 3 T,
held results after 2 T, polling every T/4) on the AVR's clock with the
nominal period T, so a part 15 % slow (samples every 1.18 T) or 10 % fast
must still have every sample taken once and no rule firing. For the burst
reads with the pulse, the same with no INT wire (polled), and FIFO mode:
between the 100th sample taken and the last, every sample the part made
(mpusim --samples) is taken (the firmware's marker 1), nothing is dropped,
no row from 2 s on (begin() and its calibration end at 1.1..1.4 s) carries
an MG_BAD flag, and roll and pitch stay within 2 deg of the truth. (t_ms
counts samples times the nominal period, so it runs with the part's clock,
not the AVR's; yaw, from the gyro alone, carries the clock error: both are
the part's time, not a fault.)"""
import bisect
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import faultlib as fl  # noqa: E402
from testlib import check, finish  # noqa: E402

END = 5.0
KEYS = [(0, 0, 0, 0, 0, 0, 0), (1.5, 0, 0, 0, 0, 0, 0), (4.0, 20, -10, 30, 0, 0, 0), (END, 20, -10, 30, 0, 0, 0)]
RUNS = [("pipeline.elf", "", []), ("pipeline.elf", "no INT wire, ", ["fault 0 %g no_int" % (END + 1)]),
        ("pipeline_fifo.elf", "fifo, ", [])]

for ppm in (-150000, 100000):
    for firmware, tag, extra in RUNS:
        name = "clock %+d ppm, %s" % (ppm, tag or "burst reads, ")
        sc = fl.write_scenario("clk_%d_%s.csv" % (ppm, len(extra)),
                               ["noise datasheet", "seed 7", "clock_ppm %d" % ppm] + extra, KEYS)
        run = fl.FaultRun("clk_%d_%s_%s" % (ppm, len(extra), firmware.split(".")[0]), sc, END,
                          firmware=firmware, samples=True)
        if not check(name + "ran", run.ok() and len(run.sample_t) > 200, run.why()):
            continue
        made = []
        with open(run.samples_path) as f:
            next(f)
            made = [float(line.split(",", 1)[0]) for line in f if line.strip()]
        t0, t1 = run.sample_t[100], run.sample_t[-1]
        # A sample is taken after it was made: count what was made up to a
        # read's time before the window's last take.
        n_made = bisect.bisect_right(made, t1) - bisect.bisect_right(made, t0)
        n_took = sum(1 for t in run.sample_t if t0 < t <= t1)
        c = run.rows[-1]
        check(name + "every sample the part made taken once", abs(n_made - n_took) <= 1 and c["dropped"] == 0,
              "made %d, took %d, dropped %d" % (n_made, n_took, c["dropped"]))
        rows = run.between(2.0, END)
        bad = [r for r in rows if r["flags"] & fl.MG_BAD]
        check(name + "no row flagged MG_BAD", len(rows) >= 100 and not bad,
              "%d rows, %d bad, first %s" % (len(rows), len(bad), fl.describe(bad[0]) if bad else "-"))
        worst = max([fl.row_error(r)[0] for r in rows] or [99.0])
        check(name + "roll and pitch within 2 deg", worst <= 2.0, "worst %.2f deg" % worst)
finish()
