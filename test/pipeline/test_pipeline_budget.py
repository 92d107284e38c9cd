#!/usr/bin/python3
"""Guard the cycle budget of one whole sample (MPU6050Gravity::processSample:
calibration, estimate, compensation, integration and the bookkeeping) with
the simulator's exact cycle counts (test/bench/bench.py on
build/firmware/bench_pipeline.elf and, for the float baseline,
build/firmware/bench_filter.elf).

TARGET: the project's budget, 4,000 cycles worst case in exact mode (a
quarter of a 1 kHz sample period), and the float pipeline at least 5 times
slower. GUARD: what the code must not get worse than: the target itself for
exact mode (met: 3,987 measured), just above today's worst case for paper
mode, which has no target of its own (a regression fails)."""
import os
import sys

HERE = os.path.dirname(__file__)
sys.path.insert(0, os.path.join(HERE, "..", "lib"))
from testlib import check, finish, BUILD  # noqa: E402
import budget  # noqa: E402

ELFS = [os.path.join(BUILD, "firmware", "bench_pipeline.elf"),
        os.path.join(BUILD, "firmware", "bench_filter.elf")]

TARGET = {"pipeline": 4000}
GUARD = {
    "pipeline": 4000,         # the target; measured 3,987
    "pipeline_paper": 5400,   # measured 5,374
}
TARGET_RATIO = 5.0


def main():
    by = budget.stages(ELFS, "pipeline-budget", ("pipeline", "pipeline_paper", "pipeline_float"), "pipeline")
    budget.guards(by, GUARD, TARGET)
    if "pipeline" in by and "pipeline_float" in by:
        ratio = by["pipeline_float"][3] / float(by["pipeline"][3])
        print("# pipeline_float / pipeline (worst cases): %.2f, target %.1f" % (ratio, TARGET_RATIO))
        check("float_ratio_ge_%.0f" % TARGET_RATIO, ratio >= TARGET_RATIO,
              "float %d / fixed %d = %.2f" % (by["pipeline_float"][3], by["pipeline"][3], ratio))
    finish()


main()
