#!/usr/bin/python3
"""Static accuracy: 25 orientations within +-60 deg roll and pitch, held 5 s
each, with datasheet noise, accelerometer bias up to 50 mg and gyro bias up
to 2 deg/s. After the start-up calibration (flat, first seconds), the settled
roll and pitch (last 2 s of each hold) must be within 0.3 deg of the truth.
Also: gravity leakage at rest within +-30 deg of tilt, exact mode: RMS of
lin_x, lin_y, lin_z at most 10 mg; every row unflagged once settled."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import testlib
from testlib import check
import pipeline_run as pr

HOLD, MOVE, START = 5.0, 1.0, 3.0
ANGLES = (-60, -30, 0, 30, 60)

keys = [(0.0, 0, 0, 0, 0, 0, 0), (START, 0, 0, 0, 0, 0, 0)]
holds = []
t = START
for roll in ANGLES:
    for pitch in ANGLES:
        t += MOVE
        keys.append((t, roll, pitch, 0, 0, 0, 0))
        holds.append((t, t + HOLD, roll, pitch))
        t += HOLD
        keys.append((t, roll, pitch, 0, 0, 0, 0))
scenario = pr.write_scenario("static25.csv", [
    "noise datasheet", "seed 11", "accel_bias_g 0.05 -0.04 0.03",
    "gyro_bias_dps 2.0 -1.5 1.0"], keys)

run = pr.Run("pipeline.elf", scenario, t + 0.5)
check("static: firmware ran", run.rc == 0 and len(run.rows) > 1000,
      "rc=%d rows=%d stderr=%s" % (run.rc, len(run.rows), run.err[-300:]))
check("static: output header is the contract", run.header is not None
      and run.header[:len(pr.CONTRACT)] == pr.CONTRACT, "header=%s" % run.header)

worst = 0.0
worst_at = None
settled_rows = 0
bad_flags = 0
for (t0, t1, roll, pitch) in holds:
    rows = [r for r in run.good() if t1 - 2.0 <= r["t_sim"] <= t1]
    settled_rows += len(rows)
    for r in rows:
        for k in ("roll", "pitch"):
            e = abs(pr.angle_err(r, k))
            if e > worst:
                worst, worst_at = e, (roll, pitch, k, r["t_sim"])
        if r["flags"] & pr.MG_BAD:
            bad_flags += 1
check("static: every hold has settled rows", settled_rows >= 25 * 50,
      "settled rows %d" % settled_rows)
check("static: settled roll/pitch error <= 0.3 deg", worst <= 0.3,
      "worst %.3f deg at %s" % (worst, worst_at))
print("# static: worst settled roll/pitch error %.3f deg" % worst)
check("static: settled rows unflagged", bad_flags == 0, "%d rows with MG_BAD flags" % bad_flags)

# Gravity leakage (exact mode) at rest, |roll|, |pitch| <= 30 deg.
lx, ly, lz = [], [], []
for (t0, t1, roll, pitch) in holds:
    if abs(roll) > 30 or abs(pitch) > 30:
        continue
    for r in run.good():
        if t1 - 2.0 <= r["t_sim"] <= t1:
            lx.append(r["lin_x"]); ly.append(r["lin_y"]); lz.append(r["lin_z"])
leak = (pr.rms(lx), pr.rms(ly), pr.rms(lz))
check("static: exact-mode gravity leakage RMS <= 10 mg per axis", max(leak) <= 10.0,
      "RMS lin_x %.2f lin_y %.2f lin_z %.2f mg" % leak)
print("# static: exact leakage RMS lin_x %.2f lin_y %.2f lin_z %.2f mg" % leak)
testlib.finish()
