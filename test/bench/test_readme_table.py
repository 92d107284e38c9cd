#!/usr/bin/python3
"""The README's speed and size figures are what `make bench` measures today.

Runs the same benchmark firmware as `make bench` (bench_gc, bench_filter,
bench_pipeline in build/mpusim), the TWI handler profile (read_sample), the
smallest pipeline sketch's build (and the sketches that split its size:
the core alone, the modules without the pipeline class; and what
begin(config), the FIFO mode and the paper model add), avr-size of
the compensation objects,
formats the table with tools/bench_table.py's own code and checks that
README.md holds that table line for line and the size figures in its
bullets. A change that makes a stage faster or slower, or the library larger
or smaller, fails here until the README says so (rerun `make bench` and paste
its table). Also: begin(config) with the default configuration, in a retry
loop, links neither the FIFO code nor the paper model (avr-nm)."""
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "test", "lib"))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, "tools"))
from testlib import check, finish, BUILD  # noqa: E402
import bench  # noqa: E402
import bench_extra  # noqa: E402
import bench_table  # noqa: E402

ELFS = [os.path.join(BUILD, "firmware", n + ".elf") for n in ("bench_gc", "bench_filter", "bench_pipeline")]
SIZE_OBJS = [os.path.join(BUILD, "avr", "mpu6050gravity", n + ".o") for n in ("fixed_point", "compensation")]


def readme_table(text):
    lines = text.splitlines()
    try:
        start = next(i for i, l in enumerate(lines) if l.startswith("| stage | what | max cycles"))
    except StopIteration:
        return []
    out = []
    for l in lines[start:]:
        if not l.startswith("|"):
            break
        out.append(l)
    return out


def grouped(n):
    return "{:,}".format(n)


def main():
    text = open(os.path.join(ROOT, "README.md"), encoding="utf-8").read()
    try:
        rows = bench.bench(ELFS, tmpdir=os.path.join(BUILD, "test-tmp", "readme-bench"))
        flash_c, ram_c = bench.avr_size(SIZE_OBJS)
    except bench.BenchError as e:
        check("bench_runs", False, str(e))
        finish()
    try:
        extra = [bench_extra.read_sample()] + bench_extra.sketch_size()
    except SystemExit as e:
        check("bench_extra_runs", False, str(e))
        finish()
    # As build/bench.csv holds them: max as an integer, mean to 0.1.
    data = {r[0]: {"max_cycles": "%d" % r[3], "mean_cycles": "%.1f" % r[2]} for r in rows}
    for name, lo, mean, hi in extra:
        data[name] = {"max_cycles": "%d" % hi, "mean_cycles": "%.1f" % mean}
    want = bench_table.table(data)
    got = readme_table(text)
    check("readme_has_table", len(got) > 2, "README.md has no '| stage | what | max cycles' table")
    diff = [(w, g) for w, g in zip(want, got) if w != g]
    check("readme_table_rows", len(want) == len(got), "README has %d table lines, make bench gives %d"
          % (len(got), len(want)))
    check("readme_table_matches_bench", not diff,
          "first difference: README %r, make bench %r" % (diff[0][1], diff[0][0]) if diff else "")
    flash, ram = int(data["flash_bytes"]["max_cycles"]), int(data["ram_bytes"]["max_cycles"])
    sketch = "%s bytes; static RAM %s bytes" % (grouped(flash), grouped(ram))
    check("readme_sketch_size", sketch in re.sub(r"\s+", " ", text),
          "README should say '%s' for MinimalPipeline" % sketch)
    for key, label, sketch in (("core", "(`CoreAndSerial`):", "CoreAndSerial"),
                               ("modules", "unit conversions):", "ModulesWithoutPipeline")):
        f, r = int(data["flash_%s_bytes" % key]["max_cycles"]), int(data["ram_%s_bytes" % key]["max_cycles"])
        want_text = "%s %s bytes; static RAM %s bytes" % (label, grouped(f), grouped(r))
        check("readme_%s_size" % key, want_text in re.sub(r"\s+", " ", text),
              "README should say '%s' for %s" % (want_text, sketch))
    # begin(config) with the defaults, in the examples' retry loop, links
    # neither the FIFO mode nor the paper model (the hooks are chosen where
    # the sketch's configuration is known: pipeline.h, fifoFor()); the FIFO
    # and paper sketches do link theirs (the names are the functions only
    # those hooks reach).
    def linked(sketch):
        elf = os.path.join(BUILD, "bench-sketch", sketch, sketch + ".ino.elf")
        p = subprocess.run(["avr-nm", "-C", elf], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        names = p.stdout.decode("latin-1")
        if p.returncode != 0 or " est_step" not in names:
            return None   # no ELF, or not the pipeline's: nothing to judge by
        return {"fifo": "MPU6050Gravity::fifoTakeFrame" in names, "paper": "MPU6050Gravity::paperStep" in names}
    got_links = {s: linked(s) for s in ("ConfigPipeline", "FifoPipeline", "PaperPipeline")}
    check("config_links_neither_fifo_nor_paper", got_links["ConfigPipeline"] == {"fifo": False, "paper": False},
          "ConfigPipeline links %r: begin(config) linked code for a configuration that leaves it off"
          % got_links["ConfigPipeline"])
    check("fifo_and_paper_sketches_link_theirs",
          bool(got_links["FifoPipeline"] and got_links["FifoPipeline"]["fifo"] and got_links["PaperPipeline"] and
               got_links["PaperPipeline"]["paper"]), "%r" % got_links)
    for key, label, sketch in (("config", "`ConfigPipeline`:", "ConfigPipeline"),
                               ("fifo", "`config.useFifo = true`:", "FifoPipeline"),
                               ("paper", "`config.mode = GcMode::Paper`:", "PaperPipeline"),
                               ("selftest", "`begin(config, selfTest)`, `SelfTestPipeline`:", "SelfTestPipeline")):
        want_text = "%s %s bytes" % (label, grouped(int(data["flash_%s_bytes" % key]["max_cycles"])))
        check("readme_%s_size" % key, want_text in re.sub(r"\s+", " ", text),
              "README should say '%s' for %s" % (want_text, sketch))
    comp = "modes): %s bytes; static RAM %s bytes" % (grouped(flash_c), grouped(ram_c))
    check("readme_compensation_size", comp in re.sub(r"\s+", " ", text),
          "README should say '%s' for the compensation module" % comp)
    finish()


main()
