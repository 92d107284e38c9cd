#!/usr/bin/python3
"""Displacement: a 1 m move along world X in 2 s (accelerate, decelerate),
then still. Final position error at most 10 cm; velocity back to 0 within
0.1 s of stopping (zero-velocity update). The true displacement is
integrated here from the simulator's truth (lin_x at every sample tick)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import testlib
from testlib import check
import pipeline_run as pr
import move_scenario as ms

T0 = ms.T0
path = ms.write("move1m.csv")
run = pr.Run("pipeline.elf", path, ms.END)
check("displacement: firmware ran", run.rc == 0 and len(run.rows) > 200, "rc=%d" % run.rc)

x = ms.true_distance(run.truth_path)
print("# displacement: peak acceleration %.4f g, true distance %.4f m" % (ms.PEAK_G, x))
check("displacement: scenario moves 1 m", abs(x - 1.0) < 0.01, "true distance %.4f m" % x)

rows = run.good()
final = rows[-1]
err_mm = final["pos_x"] - x * 1000.0
print("# displacement: firmware pos_x %d mm, pos_y %d mm, error %.1f mm" % (final["pos_x"], final["pos_y"], err_mm))
check("displacement: final position error <= 100 mm", abs(err_mm) <= 100.0,
      "pos_x %d mm vs %.1f mm" % (final["pos_x"], x * 1000))
check("displacement: no sideways drift beyond 100 mm", abs(final["pos_y"]) <= 100,
      "pos_y %d mm" % final["pos_y"])
stop = T0 + 2.0
after = [r for r in rows if r["t_sim"] >= stop]
zero_at = next((r["t_sim"] for r in after if r["vel_x"] == 0 and r["vel_y"] == 0), None)
stays = zero_at is not None and all(r["vel_x"] == 0 for r in after if r["t_sim"] >= zero_at + 0.2)
print("# displacement: velocity zero %.3f s after stopping" % ((zero_at or 99) - stop))
check("displacement: velocity back to 0 within 0.1 s of stopping",
      zero_at is not None and zero_at - stop <= 0.1, "zero at %s" % zero_at)
check("displacement: velocity stays 0 at rest", stays, "velocity moved again after %s" % zero_at)
mid = [r for r in rows if T0 + 0.8 <= r["t_sim"] <= T0 + 1.2]
check("displacement: moving mid-way (no false zero-velocity update)",
      mid and min(r["vel_x"] for r in mid) > 500, "vel_x mid-way %s" % [r["vel_x"] for r in mid][:5])
testlib.finish()
