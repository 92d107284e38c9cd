"""Run the pipeline firmware in build/mpusim and line its output up with truth.

The firmware prints the output contract (test/firmware/pipeline.cpp) and
writes 1 to GPIOR0 after each processed sample, so the n-th marker gives the
simulated time at which sample n was finished; the truth row of that sample
is the last sample-clock tick before it.
"""
import bisect
import csv
import math
import os

import testlib

CONTRACT = ("t_ms,roll,pitch,yaw,alpha,beta,mu,x_sum,y_sum,z_sum,lin_x,lin_y,lin_z,"
            "vel_x,vel_y,vel_z,pos_x,pos_y,pos_z,flags").split(",")

# MG_* flags of src/mpu6050gravity/pipeline.h: the values are written here
# again on purpose, so a change there must be matched here.
MG_INITIALISING = 0x0001
MG_ACCEL_REJECTED = 0x0002
MG_RECOVERING = 0x0004
MG_GIMBAL = 0x0008
MG_STILL = 0x0010
MG_GYRO_SATURATED = 0x0020
MG_CLAMPED = 0x0040
MG_SATURATED = 0x0080
MG_DROPPED = 0x0100
MG_SENSOR_ERROR = 0x0200
MG_BAD = (MG_INITIALISING | MG_GIMBAL | MG_GYRO_SATURATED | MG_CLAMPED | MG_SATURATED
          | MG_SENSOR_ERROR)

F_CPU = 16e6


def write_scenario(name, directives, keyframes):
    """Write a scenario file under build/test-tmp; keyframes are 7-tuples."""
    path = testlib.tmp(name)
    with open(path, "w") as f:
        for d in directives:
            f.write("#! %s\n" % d)
        f.write("t,roll,pitch,yaw,ax,ay,az\n")
        for k in keyframes:
            f.write(",".join("%.6g" % v for v in k) + "\n")
    return path


class Run:
    """One pipeline run: rows (dicts of ints), each with its truth row."""

    def __init__(self, firmware, scenario, seconds, seed=1, extra=()):
        tag = os.path.basename(scenario).replace(".csv", "") + "-" + os.path.basename(firmware)
        self.truth_path = testlib.tmp(tag + ".truth.csv")
        self.markers_path = testlib.tmp(tag + ".markers.csv")
        self.samples_path = testlib.tmp(tag + ".samples.csv")
        rc, out, err = testlib.mpusim(firmware, "--scenario", scenario, "--seconds", seconds,
                                      "--seed", seed, "--truth", self.truth_path,
                                      "--markers", self.markers_path,
                                      "--samples", self.samples_path, *extra, timeout=900)
        self.rc, self.out, self.err = rc, out, err
        self.header = None
        self.rows = []
        for line in out.splitlines():
            if not line or line.startswith("#"):
                continue
            if self.header is None:
                self.header = line.split(",")
                continue
            vals = line.split(",")
            if len(vals) != len(self.header):
                continue
            self.rows.append({k: int(v) for k, v in zip(self.header, vals)})
        self._align()

    def _align(self):
        marks = []
        with open(self.markers_path) as f:
            next(f)
            for line in f:
                c, v = line.strip().split(",")
                if v == "1":
                    marks.append(int(c) / F_CPU)
        tt, truth = [], []
        with open(self.truth_path) as f:
            for r in csv.DictReader(f):
                tt.append(float(r["t"]))
                truth.append({k: float(v) for k, v in r.items()})
        self.marks = marks
        for row in self.rows:
            n = row.get("samples", 0)
            row["truth"] = None
            if 0 < n <= len(marks):
                t_done = marks[n - 1]
                i = bisect.bisect_right(tt, t_done) - 1
                if i >= 0:
                    row["truth"] = truth[i]
                    row["t_sim"] = t_done

    def good(self, rows=None):
        return [r for r in (rows or self.rows) if r["truth"] is not None]


def wrap180(d):
    return (d + 180.0) % 360.0 - 180.0


def angle_err(row, key):
    """Estimated minus true angle (deg), wrapped to +-180."""
    return wrap180(row[key] / 100.0 - row["truth"][key])


def rms(xs):
    return math.sqrt(sum(x * x for x in xs) / len(xs)) if xs else float("nan")
