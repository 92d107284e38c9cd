#!/usr/bin/python3
"""Print the speed and size table of README.md from build/bench.csv
(written by `make bench`): cycles, microseconds at 16 MHz, and the ratio of
each float baseline to its fixed-point stage.

    make bench && /usr/bin/python3 tools/bench_table.py
"""
import csv
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PATH = os.path.join(ROOT, "build", "bench.csv")

# stage, what it is, float baseline stage (or None)
ROWS = [
    ("read_sample", "TWI interrupt handlers for one 14-byte read (bus wait excluded)", None),
    ("estimate", "complementary filter, one sample (AngleEstimator::update), moving", "estimate_float"),
    ("estimate_still", "the same at rest (gyro-bias tracking runs too)", "estimate_float"),
    ("compensate_paper", "equations (28)-(30), any mu", "compensate_paper_float"),
    ("compensate_paper_mu0", "equations (28)-(30), mu = 0 (the pipeline's case)", "compensate_paper_float"),
    ("compensate_exact", "exact levelling Ry(pitch) Rx(roll) f - g", None),
    ("compensate_tilt", "the same from the estimator's sines and cosines (the pipeline's step)", None),
    ("integrate", "velocity and position (MotionIntegrator::update)", None),
    ("pipeline", "everything per sample, exact mode (MPU6050Gravity::processSample)", "pipeline_float"),
    ("pipeline_paper", "everything per sample, paper mode", "pipeline_float"),
    ("result", "the result in units, on top (MPU6050Gravity::result(): cdeg, mg, mm/s, mm)", None),
    ("estimate_float", "baseline: atan2 filter in avr-libc float", None),
    ("compensate_paper_float", "baseline: (28)-(30) in float, tan form", None),
    ("pipeline_float", "baseline: the whole pipeline in float", None),
]


def table(data):
    """The table's lines from the rows of build/bench.csv (stage -> dict with
    max_cycles and mean_cycles as the CSV holds them)."""
    lines = ["| stage | what | max cycles | max us at 16 MHz | mean cycles | float / fixed (max) |",
             "|---|---|---|---|---|---|"]
    for name, what, base in ROWS:
        r = data.get(name)
        if r is None:
            continue
        mx = float(r["max_cycles"])
        ratio = ""
        if base and base in data:
            ratio = "%.1f" % (float(data[base]["max_cycles"]) / mx)
        lines.append("| `%s` | %s | %d | %.0f | %.0f | %s |" % (name, what, mx, mx / 16.0,
                                                             float(r["mean_cycles"]), ratio))
    return lines


def main():
    if not os.path.exists(PATH):
        sys.exit("bench_table.py: no %s: run make bench first" % os.path.relpath(PATH, ROOT))
    with open(PATH) as f:
        data = {r["stage"]: r for r in csv.DictReader(f)}
    for line in table(data):
        print(line)
    print()
    for name, what in (("flash_bytes", "flash of the smallest pipeline sketch (UNO, with the core and Serial)"),
                       ("ram_bytes", "static RAM of the same sketch"),
                       ("flash_core_bytes", "of which the core and Serial alone (CoreAndSerial)"),
                       ("ram_core_bytes", "static RAM of the core and Serial alone"),
                       ("flash_modules_bytes", "the modules without the pipeline class (ModulesWithoutPipeline)"),
                       ("ram_modules_bytes", "static RAM of the modules without the pipeline class"),
                       ("flash_config_bytes", "begin(config), default configuration (ConfigPipeline)"),
                       ("flash_fifo_bytes", "begin(config) with useFifo (FifoPipeline)"),
                       ("flash_paper_bytes", "begin(config) with GcMode::Paper (PaperPipeline)"),
                       ("flash_selftest_bytes", "begin(config, selfTest): the factory self-test (SelfTestPipeline)"),
                       ("compensation_flash_bytes", "flash of the compensation module"),
                       ("compensation_ram_bytes", "static RAM of the compensation module")):
        if name in data:
            print("- %s: %d bytes" % (what, float(data[name]["max_cycles"])))


if __name__ == "__main__":
    main()
