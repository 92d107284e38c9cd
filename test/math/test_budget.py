#!/usr/bin/python3
"""Guard the speed and size of the compensation with the exact, repeatable
cycle counts of the simulator (test/bench/bench.py on
build/firmware/bench_gc.elf) and avr-size of the module's objects.

Two sets of limits. TARGET: the budgets the project set itself (paper model
2,000 cycles worst case, exact 800, flash 2,048 bytes, static RAM 32 bytes).
GUARD: what the code must not get worse than. Where a target is met the
guard is the target; where it is not met yet (flash: the straight-line
assembly that keeps the paper model under 2,000 cycles costs flash) the
guard sits just above today's figure, so a regression fails, and the gap to
the target is printed on every run."""
import os
import subprocess
import sys

HERE = os.path.dirname(__file__)
sys.path.insert(0, os.path.join(HERE, "..", "lib"))
sys.path.insert(0, os.path.join(HERE, "..", "bench"))
from testlib import check, finish, BUILD  # noqa: E402
import bench  # noqa: E402

ELF = os.path.join(BUILD, "firmware", "bench_gc.elf")
OBJS = [os.path.join(BUILD, "avr", "mpu6050gravity", n) for n in ("fixed_point.o", "compensation.o")]

TARGET = {  # stage: max cycles (worst case)
    "compensate_paper": 2000,
    "compensate_exact": 800,
}
GUARD = {
    "compensate_paper": 2000,   # measured 1,979: target met
    "compensate_exact": 800,    # measured 758: target met
    "compensate_tilt": 620,     # measured 603 (no target: the pipeline's Exact step)
}
TARGET["compensate_tilt"] = 800   # what it replaces in the pipeline: compensate_exact's budget
# Measured 3,560 bytes: gcCompensateTilt added 190 (the pipeline's
# levelling from the estimator's sines and cosines, 155 cycles a sample less
# than compensate_exact); fxSinCosMag and the 1/sqrt start table (98), which
# the compensation does not link on the AVR, moved to fixed_scalar.o.
TARGET_FLASH, GUARD_FLASH = 2048, 3600
TARGET_RAM = GUARD_RAM = 32


def main():
    try:
        rows = bench.bench([ELF], OBJS, tmpdir=os.path.join(BUILD, "test-tmp", "budget"))
    except bench.BenchError as e:
        check("bench_runs", False, str(e))
        finish()
    by = {r[0]: r for r in rows}
    for name in ("compensate_paper", "compensate_paper_mu0", "compensate_exact", "compensate_paper_float",
                 "compensate_tilt"):
        check("stage_%s_measured" % name, name in by and by[name][4] >= 1000,
              "samples: %s" % (by[name][4] if name in by else "none"))
    for name, limit in GUARD.items():
        if name in by:
            mx = by[name][3]
            print("# %s: worst case %d cycles, target %d (%s)"
                  % (name, mx, TARGET[name], "met" if mx <= TARGET[name] else "not met"))
            check("%s_max_le_%d_cycles" % (name, limit), mx <= limit,
                  "worst case %d cycles (mean %.0f), guard %d" % (mx, by[name][2], limit))
    if "compensate_paper" in by and "compensate_paper_float" in by:
        check("paper_faster_than_float", by["compensate_paper"][3] < by["compensate_paper_float"][1],
              "fixed worst %d vs float best %d" % (by["compensate_paper"][3], by["compensate_paper_float"][1]))
    # The counted objects must be all the compensation needs: every symbol
    # they leave undefined is defined by one of them, or is a libgcc /
    # avr-libc helper (names starting with "__").
    nm = subprocess.run(["avr-nm"] + OBJS, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    defined, undefined = set(), set()
    for line in nm.stdout.decode().splitlines():
        f = line.split()
        if len(f) == 2 and f[0] == "U":
            undefined.add(f[1])
        elif len(f) == 3 and f[1] in "TtDdRrBb":
            defined.add(f[2])
    missing = sorted(u for u in undefined - defined if not u.startswith("__"))
    check("counted_objects_self_contained", nm.returncode == 0 and len(defined) > 5 and not missing,
          "avr-nm exit %d; needed from elsewhere: %s" % (nm.returncode, missing[:5]))
    flash = by.get("compensation_flash_bytes", (0, -1))[1]
    ram = by.get("compensation_ram_bytes", (0, -1))[1]
    print("# compensation flash %d bytes, target %d (%s); static RAM %d bytes, target %d"
          % (flash, TARGET_FLASH, "met" if flash <= TARGET_FLASH else "not met", ram, TARGET_RAM))
    check("compensation_flash_le_%d_bytes" % GUARD_FLASH, 0 < flash <= GUARD_FLASH,
          "%d bytes (fixed_point.o + compensation.o)" % flash)
    check("compensation_static_ram_le_%d_bytes" % GUARD_RAM, 0 <= ram <= GUARD_RAM, "%d bytes" % ram)
    finish()


main()
