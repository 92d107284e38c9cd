#!/usr/bin/python3
"""Guard the cycle budget of the angle estimator (one AngleEstimator::update
call) with the exact, repeatable cycle counts of the simulator
(test/bench/bench.py on build/firmware/bench_filter.elf: a wandering attitude
with pushes for "estimate", the sensor at rest with bias tracking for
"estimate_still").

Two limits per stage. TARGET: the budget the project set itself, 1,200
cycles worst case (75 us at 16 MHz) for both. GUARD: what the code must not
get worse than; the target is not met yet, so the guard sits just above
today's worst case (a regression fails) and the gap to the target is
printed on every run."""
import os
import sys

HERE = os.path.dirname(__file__)
sys.path.insert(0, os.path.join(HERE, "..", "lib"))
from testlib import check, finish, BUILD  # noqa: E402
import budget  # noqa: E402

ELF = os.path.join(BUILD, "firmware", "bench_filter.elf")

TARGET = {  # stage: max cycles (worst case)
    "estimate": 1200,
    "estimate_still": 1200,
}
GUARD = {
    "estimate": 1660,         # measured 1,640
    "estimate_still": 1700,   # measured 1,673
}


def main():
    by = budget.stages([ELF], "filter-budget", ("estimate", "estimate_still", "estimate_float"), "filter")
    budget.guards(by, GUARD, TARGET)
    # The fixed-point filter must stay well ahead of the float baseline
    # (avr-libc float, atan2 per sample) it replaces.
    if "estimate" in by and "estimate_float" in by:
        check("estimate_faster_than_float", by["estimate"][3] * 3 < by["estimate_float"][1],
              "fixed worst %d vs float best %d" % (by["estimate"][3], by["estimate_float"][1]))
    finish()


main()
