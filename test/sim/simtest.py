"""Shared helpers of the simulator bench's tests (test/sim/test_*.py)."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import ROOT, BUILD, MPUSIM, check, finish, run, tmp, read_csv, kv_lines  # noqa: E402,F401


def SKETCH(name, board="uno"):
    """A test/sim/sketches build: build/sim-sketches (UNO) or build/sim-sketches-BOARD."""
    d = "sim-sketches" if board == "uno" else "sim-sketches-" + board
    return os.path.join(BUILD, d, name, name + ".ino.elf")


def FW(name, mcu=None):
    """A test/sim/fw build: build/sim-fw (ATmega328P) or build/sim-fw-MCU."""
    return os.path.join(BUILD, "sim-fw" if mcu is None else "sim-fw-" + mcu, name + ".elf")



# Datasheet sensitivities (MPU-6000/6050 Product Specification 6.1, 6.2).
ACCEL_LSB = [16384, 8192, 4096, 2048]
GYRO_LSB = [131, 65.5, 32.8, 16.4]


def sim(elf, *opts, timeout=300):
    return run([MPUSIM] + [str(o) for o in opts] + [elf], timeout=timeout)


def scenario(name, text):
    """Write a scenario file under build/test-tmp and return its path."""
    p = tmp(name)
    with open(p, "w") as f:
        f.write(text)
    return p


def counts(x):
    """Round half away from zero... the part rounds to nearest; saturate."""
    r = math.floor(x + 0.5)
    return max(-32768, min(32767, r))


def line_with(out, prefix):
    for l in out.splitlines():
        if l.startswith(prefix):
            return l
    return ""


def kv(out, prefix):
    """key=value pairs of the first output line starting with prefix."""
    d = {}
    for tok in line_with(out, prefix).split():
        if "=" in tok:
            k, v = tok.split("=", 1)
            d[k] = v
    return d


def near(a, b, tol):
    return abs(a - b) <= tol
