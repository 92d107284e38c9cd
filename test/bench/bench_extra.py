#!/usr/bin/python3
"""Rows of build/bench.csv that are not marker brackets around a call:

- read_sample: CPU cycles in the TWI interrupt handlers for one 14-byte
  read, bus wait excluded (test/lib/isrcycles.py: mpusim's profile of 50
  reads in build/firmware/drv_isrcycles.elf, plus 4 cycles of interrupt
  response and 3 of the vector jump per interrupt, which simavr does not
  charge);
- flash_bytes, ram_bytes: the smallest sketch that uses the pipeline
  (test/bench/sketches/MinimalPipeline), as arduino-builder reports them for
  arduino:avr:uno with the Arduino core and Serial;
- flash_core_bytes, ram_core_bytes: the core and Serial alone
  (sketches/CoreAndSerial), and flash_modules_bytes, ram_modules_bytes: the
  driver, estimator, levelling and integrator wired without the pipeline
  class (sketches/ModulesWithoutPipeline): where MinimalPipeline's bytes go;
- flash_config_bytes, ram_config_bytes, flash_fifo_bytes, ram_fifo_bytes
  and flash_paper_bytes, ram_paper_bytes: MinimalPipeline through
  begin(config) with the default configuration (sketches/ConfigPipeline:
  nothing more than begin()), with useFifo (sketches/FifoPipeline) and with
  GcMode::Paper (sketches/PaperPipeline): what the FIFO code and the paper
  model add;
  flash_selftest_bytes, ram_selftest_bytes: ConfigPipeline through
  begin(config, selfTest) (sketches/SelfTestPipeline): what the self-test
  adds.

Usage: bench_extra.py [--out build/bench.csv]. Rows with the same stage
names are replaced; the others are kept.
"""
import csv
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.path.join(ROOT, "build")
sys.path.insert(0, os.path.join(ROOT, "test", "lib"))
import isrcycles  # noqa: E402


def fail(msg):
    sys.exit("bench_extra.py: " + msg)


def read_sample():
    try:
        m = isrcycles.measure(os.path.join(BUILD, "bench-tmp", "isr"))
    except isrcycles.IsrError as e:
        fail(str(e))
    if m["interrupts"] != 19 * m["reads"]:
        fail("expected 14-byte reads of 19 interrupts each, got %d for %d reads" % (m["interrupts"], m["reads"]))
    # Every read runs the same instructions (the data bytes do not change
    # the path): the profile gives their total, so min = mean = max.
    c = round(m["per_read"])
    return ("read_sample", c, m["per_read"], c)


def build_size(sketch):
    """(flash, RAM) of test/bench/sketches/SKETCH for the UNO."""
    out = os.path.join(BUILD, "bench-sketch", sketch)
    p = subprocess.run([os.path.join(ROOT, "mk", "arduino-build.sh"),
                        os.path.join(ROOT, "test", "bench", "sketches", sketch), out],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    text = p.stdout.decode("latin-1")
    fl = re.search(r"Sketch uses (\d+) bytes", text)
    ram = re.search(r"Global variables use (\d+) bytes", text)
    if p.returncode != 0 or not fl or not ram:
        fail("%s did not build:\n%s" % (sketch, text[-2000:]))
    return int(fl.group(1)), int(ram.group(1))


def sketch_size():
    rows = []
    for sketch, suffix in (("MinimalPipeline", ""), ("CoreAndSerial", "_core"),
                           ("ModulesWithoutPipeline", "_modules"), ("ConfigPipeline", "_config"),
                           ("FifoPipeline", "_fifo"), ("PaperPipeline", "_paper"), ("SelfTestPipeline", "_selftest")):
        f, r = build_size(sketch)
        rows += [("flash%s_bytes" % suffix, f, f, f), ("ram%s_bytes" % suffix, r, r, r)]
    return rows


def main():
    out = os.path.join(BUILD, "bench.csv")
    if len(sys.argv) == 3 and sys.argv[1] == "--out":
        out = sys.argv[2]
    elif len(sys.argv) != 1:
        fail("usage: bench_extra.py [--out FILE]")
    rows = [read_sample()] + sketch_size()
    kept = []
    if os.path.exists(out):
        with open(out) as f:
            kept = [r for r in csv.reader(f)][1:]
    names = set(r[0] for r in rows)
    with open(out, "w") as f:
        f.write("stage,min_cycles,mean_cycles,max_cycles\n")
        for r in kept:
            if r and r[0] not in names:
                f.write(",".join(r) + "\n")
        for name, lo, mean, hi in rows:
            f.write("%s,%d,%.1f,%d\n" % (name, lo, mean, hi))
    for name, lo, mean, hi in rows:
        print("%-34s %8d %10.1f %10d" % (name, lo, mean, hi))


if __name__ == "__main__":
    main()
