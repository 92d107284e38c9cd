#!/usr/bin/python3
"""begin()'s calibration on a board that is not flat (MpuAxis::Auto in
MPU6050Device::calibrate()): the accelerometer offset is taken against 1 g
on the axis that is up, or, on a tilted board, not at all.

Each run: the pipeline firmware (test/firmware/pipeline.cpp), still in the
start pose through begin()'s calibration (to 2.5 s), then turned to flat
over 1 s and held there to 8 s; datasheet noise, accelerometer bias b =
(0.03, -0.04, 0.06) g, gyro bias (1.0, -0.5, 0.8) deg/s. The firmware
prints the axis found ('# calibration up=...'). Checked in the last 3 s,
flat:
- flat (roll 0: up=+Z), on its side (roll 90 deg: +Y), upside down (roll
  180 deg: -Z), nose down (pitch -90 deg: +X): the offset is the bias, so
  roll and pitch are within 1 deg of the truth and the gravity-free
  acceleration within 30 mg;
- tilted (roll 30 deg): up=none, no offset taken. What is left is the
  part's own bias: the angles within asin(|b|) + 0.5 deg (5 deg) and the
  gravity-free acceleration within 2 |b| (156 mg; the 60 mg on Z is above
  the 50 mg rejection threshold, so the filter runs on the gyro from the
  tilted start's 3.6 deg error until its 5 s recovery).
And a board turned during the calibration: begin() returns Moved (and,
with calibrationStill_dps = 0, does not).
Taking the start pose's gravity as an offset (the behaviour before Auto)
reads the flat board 26.6 deg off (on its side) or 23.8 deg (tilted 30
deg): every case but flat fails on it.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish  # noqa: E402
import pipeline_run as pr  # noqa: E402

BIAS_G = (0.03, -0.04, 0.06)
CASES = [
    # name, start roll, start pitch, axis the firmware must name, offsets taken
    ("flat", 0, 0, "+Z", True),
    ("on its side", 90, 0, "+Y", True),
    ("upside down", 180, 0, "-Z", True),
    ("nose down", 0, -90, "+X", True),
    ("tilted 30 deg", 30, 0, "none", False),
]
for name, roll0, pitch0, axis, taken in CASES:
    keys = [(0.0, roll0, pitch0, 0, 0, 0, 0), (2.5, roll0, pitch0, 0, 0, 0, 0),
            (3.5, 0, 0, 0, 0, 0, 0), (8.0, 0, 0, 0, 0, 0, 0)]
    sc = pr.write_scenario("calup_%s.csv" % name.replace(" ", "_"),
                           ["noise datasheet", "seed 5", "accel_bias_g %g %g %g" % BIAS_G,
                            "gyro_bias_dps 1.0 -0.5 0.8"], keys)
    run = pr.Run("pipeline.elf", sc, 8.0)
    if not check(name + ": ran", run.rc == 0 and len(run.rows) > 200,
                 "rc=%d rows=%d %s" % (run.rc, len(run.rows), run.err[-200:])):
        continue
    said = [l.split("=", 1)[1] for l in run.out.splitlines() if l.startswith("# calibration up=")]
    check(name + ": calibration found up = %s" % axis, said == [axis], "firmware said %r" % said)
    flat = [r for r in run.good() if 5.0 <= r["t_sim"] <= 8.0]
    worst = max((abs(pr.angle_err(r, k)) for r in flat for k in ("roll", "pitch")), default=99)
    lin = max((abs(r[k]) for r in flat for k in ("lin_x", "lin_y", "lin_z")), default=9999)
    b = math.sqrt(sum(x * x for x in BIAS_G))
    max_deg, max_mg = (1.0, 30) if taken else (math.degrees(math.asin(b)) + 0.5, 2000 * b)
    check(name + ": flat afterwards, roll and pitch within %.1f deg of the truth (worst %.2f)" % (max_deg, worst),
          len(flat) > 100 and worst <= max_deg, "%d rows, worst %.2f deg" % (len(flat), worst))
    check(name + ": flat afterwards, gravity-free acceleration within %d mg (worst %d)" % (max_mg, lin),
          lin <= max_mg, "worst %d mg" % lin)

# Turned during the calibration (20 deg of roll from 0.3 s to 0.6 s, then
# still): begin() returns Moved and the firmware's retry calibrates still;
# with PipelineConfig::calibrationStill_dps = 0 (pipeline_nostill.elf, for
# a platform that vibrates) the first begin() takes it.
keys = [(0.0, 0, 0, 0, 0, 0, 0), (0.3, 0, 0, 0, 0, 0, 0), (0.6, 20, 0, 0, 0, 0, 0), (5.0, 20, 0, 0, 0, 0, 0)]
sc = pr.write_scenario("calup_turned.csv", ["noise datasheet", "seed 8"], keys)
for elf, refused in (("pipeline.elf", True), ("pipeline_nostill.elf", False)):
    run = pr.Run(elf, sc, 5.0)
    failed = [l for l in run.out.splitlines() if l.startswith("# begin failed")]
    want = ["# begin failed: Moved"] if refused else []
    check("%s: turned during the calibration, begin() failures %r" % (elf, want),
          run.rc == 0 and failed == want and len(run.rows) > 50, "rc=%d failures %r rows %d" % (run.rc, failed, len(run.rows)))
finish()
