#!/usr/bin/python3
"""Yaw at rest: 60 s still with 1 deg/s of gyro bias on every axis (and
datasheet noise): after the start-up calibration the yaw drifts at most
0.5 deg per minute. The same scenario without calibration would drift
60 deg per minute, so the check can fail."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import testlib
from testlib import check
import pipeline_run as pr

END = 64.0
path = pr.write_scenario("yaw_rest.csv", ["noise datasheet", "seed 3", "gyro_bias_dps 1 1 1",
                                          "accel_bias_g 0.02 -0.02 0.03"],
                         [(0, 0, 0, 0, 0, 0, 0), (END, 0, 0, 0, 0, 0, 0)])
run = pr.Run("pipeline.elf", path, END)
rows = [r for r in run.good() if not r["flags"] & pr.MG_INITIALISING]
check("yaw: firmware ran", run.rc == 0 and len(rows) > 2500, "rc=%d rows=%d" % (run.rc, len(rows)))
first = next(r for r in rows if r["t_sim"] >= 2.0)
last = rows[-1]
minutes = (last["t_sim"] - first["t_sim"]) / 60.0
drift = abs(pr.wrap180((last["yaw"] - first["yaw"]) / 100.0)) / minutes
print("# yaw: drift %.3f deg/min over %.1f s (yaw %.2f -> %.2f deg)"
      % (drift, minutes * 60, first["yaw"] / 100.0, last["yaw"] / 100.0))
check("yaw: over at least 60 s", minutes >= 1.0, "%.2f min" % minutes)
check("yaw: drift at rest <= 0.5 deg/min", drift <= 0.5, "%.3f deg/min" % drift)
check("yaw: still flagged at rest", sum(1 for r in rows if r["flags"] & pr.MG_STILL) > 0.9 * len(rows),
      "rows flagged still: %d of %d" % (sum(1 for r in rows if r["flags"] & pr.MG_STILL), len(rows)))
testlib.finish()
