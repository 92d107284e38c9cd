#!/usr/bin/python3
"""Gravity leakage at rest in paper mode (equations (28)-(30) as printed):
for tilts within +-30 deg, the mean gravity-free acceleration of each hold
must be within 2 mg of what a float64 model of (28)-(30) gives for the same
angles (the firmware's alpha and beta) and the true specific force. The
model's own residual at two-axis tilts is tens of mg (see
test/math/model_error.py): this checks that the pipeline reproduces the
paper, not that the paper is exact. Exact mode is checked alongside: its mean
leakage stays within 2 mg of zero."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import testlib
from testlib import check
import pipeline_run as pr


def paper_linear(f, alpha, beta):
    """(28)-(30) with mu = 0, tan form, f in g; returns lin in mg."""
    ta, tb = math.tan(alpha), math.tan(beta)
    dx = math.sqrt(1 + tb * tb)            # (22) with mu = 0
    dy = math.sqrt(1 + ta * ta)            # (14) with mu = 0
    dz = math.sqrt(tb * tb + ta * ta + 1)  # (6)
    x, y, z = f
    xs = x / dx - tb * z / dz                      # (28)
    ys = y / dy - ta * z / dz                      # (29)
    zs = tb * x / dx + ta * y / dy + z / dz        # (30)
    return (xs * 1000, ys * 1000, (zs - 1) * 1000)


HOLD = 5.0
keys = [(0.0, 0, 0, 0, 0, 0, 0), (3.0, 0, 0, 0, 0, 0, 0)]
holds = []
t = 3.0
for roll in (-30, 0, 30):
    for pitch in (-30, 0, 30):
        t += 1.0
        keys.append((t, roll, pitch, 0, 0, 0, 0))
        holds.append((t + 2.0, t + HOLD, roll, pitch))
        t += HOLD
        keys.append((t, roll, pitch, 0, 0, 0, 0))
path = pr.write_scenario("leak30.csv", ["noise datasheet", "seed 21", "accel_bias_g 0.04 0.03 -0.05",
                                        "gyro_bias_dps 1 -1 0.5"], keys)

for fw, name in (("pipeline_paper.elf", "paper"), ("pipeline.elf", "exact")):
    run = pr.Run(fw, path, t + 0.2)
    check("%s leakage: firmware ran" % name, run.rc == 0 and len(run.rows) > 500, "rc=%d" % run.rc)
    worst = 0.0
    worst_at = None
    biggest_model = 0.0
    for (t0, t1, roll, pitch) in holds:
        rows = [r for r in run.good() if t0 <= r["t_sim"] <= t1]
        if not rows:
            check("%s leakage: rows in hold %d/%d" % (name, roll, pitch), False, "none")
            continue
        n = float(len(rows))
        mean = [sum(r[k] for r in rows) / n for k in ("lin_x", "lin_y", "lin_z")]
        if name == "paper":
            a = sum(r["alpha"] for r in rows) / n / 100.0
            b = sum(r["beta"] for r in rows) / n / 100.0
            f = [sum(r["truth"][k] for r in rows) / n for k in ("fx", "fy", "fz")]
            ref = paper_linear(f, math.radians(a), math.radians(b))
        else:
            ref = (0.0, 0.0, 0.0)
        biggest_model = max(biggest_model, max(abs(v) for v in ref))
        d = max(abs(m - r) for m, r in zip(mean, ref))
        if d > worst:
            worst, worst_at = d, (roll, pitch, [round(v, 2) for v in mean], [round(v, 2) for v in ref])
    print("# %s leakage: worst difference from the float64 model %.2f mg (largest model residual %.1f mg)"
          % (name, worst, biggest_model))
    check("%s leakage: mean within 2 mg of the float64 model" % name, worst <= 2.0,
          "worst %.2f mg at %s" % (worst, worst_at))
    if name == "paper":
        # The check must be able to tell the models apart: at 30/30 deg the
        # paper's residual is far above 2 mg.
        check("paper leakage: model residual at two-axis tilt is visible", biggest_model > 20,
              "largest %.1f mg" % biggest_model)
testlib.finish()
