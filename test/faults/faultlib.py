"""Shared helpers of the fault tests: run the pipeline firmware on a
scenario with fault windows and judge its rows against the simulator's truth.

Rows are timed by the firmware's markers (test/firmware/pipeline.cpp): the
k-th GPIOR0 = 3 is written just before row k is printed, the n-th 1 after
sample n was taken; a row's truth is the truth at its last sample (its
`samples` column). Bounds documented in src/mpu6050gravity/pipeline.h.
"""
import bisect
import csv
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import testlib  # noqa: E402

F_CPU = 16e6
# The pipeline's sample rate: PipelineConfig's default (500 Hz, DLPF 2, divider 1);
# the one constant to change when that default is raised to 1 kHz.
RATE_HZ = 500
# MG_* flags of src/mpu6050gravity/pipeline.h, written again on purpose.
MG_INITIALISING = 0x0001
MG_GIMBAL = 0x0008
MG_GYRO_SATURATED = 0x0020
MG_CLAMPED = 0x0040
MG_SATURATED = 0x0080
MG_DROPPED = 0x0100
MG_SENSOR_ERROR = 0x0200
MG_STALE = 0x0400
MG_NO_INT = 0x0800
MG_BAD = (MG_INITIALISING | MG_GIMBAL | MG_GYRO_SATURATED | MG_CLAMPED | MG_SATURATED
          | MG_SENSOR_ERROR | MG_STALE)
MG_FAULT = MG_SENSOR_ERROR | MG_STALE | MG_NO_INT
FLAGGED = MG_BAD | MG_NO_INT

# Documented bounds (pipeline.h): rows every 20 ms (10 results of 2 ms);
# the output never pauses longer than GAP_BOUND_S; a fault's end is followed
# by good rows within RECOVERY_S.
ROW_PERIOD_S = 0.020
GAP_BOUND_S = 0.050
RECOVERY_S = 0.100
COUNTERS = ("samples", "dropped", "errors", "lost", "recoveries", "resets", "badid", "freezes",
            "repeats", "outliers", "noint", "polled", "stale", "timeouts")


# The firmware a FaultRun runs unless told otherwise; test_kinds_fifo.py
# sets FAULT_FIRMWARE=pipeline_fifo.elf to run test_kinds.py again in FIFO
# mode.
DEFAULT_FIRMWARE = os.environ.get("FAULT_FIRMWARE", "pipeline.elf")


def write_scenario(name, directives, keyframes):
    path = testlib.tmp(name)
    with open(path, "w") as f:
        for d in directives:
            f.write("#! %s\n" % d)
        f.write("t,roll,pitch,yaw,ax,ay,az\n")
        for k in keyframes:
            f.write(",".join("%.6g" % v for v in k) + "\n")
    return path


class FaultRun:
    """One run of the pipeline firmware; rows are dicts of ints plus
    't_row' (simulated time the row was printed) and 'truth'."""

    def __init__(self, tag, scenario, seconds, firmware=None, seed=1, samples=False):
        firmware = firmware or DEFAULT_FIRMWARE
        if firmware != "pipeline.elf":
            tag = os.path.splitext(firmware)[0] + "_" + tag
        self.truth_path = testlib.tmp(tag + ".truth.csv")
        self.markers_path = testlib.tmp(tag + ".markers.csv")
        self.samples_path = testlib.tmp(tag + ".samples.csv") if samples else None
        opts = ["--scenario", scenario, "--seconds", seconds, "--seed", seed,
                "--truth", self.truth_path, "--markers", self.markers_path]
        if samples:
            opts += ["--samples", self.samples_path]
        self.seconds = float(seconds)
        self.rc, self.out, self.err = testlib.mpusim(firmware, *opts, timeout=900)
        self.header = None
        self.rows = []
        self.malformed = []
        lines = self.out.split("\n")
        # The time limit may cut the last row short: only whole lines count.
        self.partial = lines.pop()
        for line in lines:
            if not line or line.startswith("#"):
                continue
            if self.header is None:
                self.header = line.split(",")
                continue
            vals = line.split(",")
            try:
                if len(vals) != len(self.header):
                    raise ValueError("%d fields" % len(vals))
                self.rows.append({k: int(v) for k, v in zip(self.header, vals)})
            except ValueError as e:
                self.malformed.append((line, str(e)))
        self.sample_t, self.row_t = [], []
        if os.path.exists(self.markers_path):
            with open(self.markers_path) as f:
                next(f, None)
                for line in f:
                    c, v = line.strip().split(",")
                    if v == "1":
                        self.sample_t.append(int(c) / F_CPU)
                    elif v == "3":
                        self.row_t.append(int(c) / F_CPU)
        self.tt, self.truth = [], []
        if os.path.exists(self.truth_path):
            with open(self.truth_path) as f:
                for r in csv.DictReader(f):
                    self.tt.append(float(r["t"]))
                    self.truth.append({k: float(v) for k, v in r.items()})
        for i, row in enumerate(self.rows):
            row["t_row"] = self.row_t[i] if i < len(self.row_t) else None
            row["truth"] = None
            n = row.get("samples", 0)
            if 0 < n <= len(self.sample_t):
                j = bisect.bisect_right(self.tt, self.sample_t[n - 1]) - 1
                if j >= 0:
                    row["truth"] = self.truth[j]
                    row["t_sample"] = self.sample_t[n - 1]

    def ok(self):
        return (self.rc == 0 and self.header is not None and len(self.rows) > 10
                and not self.malformed and all(r["t_row"] is not None for r in self.rows))

    def why(self):
        return "rc=%d rows=%d malformed=%r row markers=%d stderr=%s" % (
            self.rc, len(self.rows), self.malformed[:2], len(self.row_t), self.err[-300:])

    def max_gap(self, t_from=None):
        """Longest pause between rows (and from the last row to the end), s, and where."""
        ts = [r["t_row"] for r in self.rows if r["t_row"] is not None]
        if t_from is not None:
            ts = [t for t in ts if t >= t_from]
        ts.append(self.seconds)
        worst, at = 0.0, None
        for a, b in zip(ts, ts[1:]):
            if b - a > worst:
                worst, at = b - a, a
        return worst, at

    def between(self, t0, t1):
        return [r for r in self.rows if r["t_row"] is not None and t0 <= r["t_row"] < t1]


def wrap180(d):
    return (d + 180.0) % 360.0 - 180.0


def row_error(row):
    """(worst of |roll|, |pitch| error in deg, worst |lin| error in mg) against truth."""
    tr = row["truth"]
    if tr is None:
        return float("inf"), float("inf")
    ang = max(abs(wrap180(row[k] / 100.0 - tr[k])) for k in ("roll", "pitch"))
    lin = max(abs(row[k] - 1000.0 * tr[k]) for k in ("lin_x", "lin_y", "lin_z"))
    return ang, lin


def describe(row):
    ang, lin = row_error(row)
    return "t=%.3f flags=0x%x angle err %.2f deg lin err %.1f mg" % (
        row["t_row"] or -1, row["flags"], ang, lin)
