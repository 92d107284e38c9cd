#!/usr/bin/python3
"""Dynamic accuracy: 60 s of rotations up to 200 deg/s (about all three
axes, yaw while tilted) and bursts of 0.5 g linear acceleration, datasheet
noise and biases. RMS roll and pitch error at most 1.5 deg, worst at most
5 deg. Then the same run with accelerometer rejection off: both RMS values
are reported, and rejection must not make it worse."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import testlib
from testlib import check
import pipeline_run as pr
import scenarios


path, end, max_rate, nkeys = scenarios.dynamic60()
print("# dynamic: %d keyframes, %.1f s, fastest rotation %.0f deg/s" % (nkeys, end, max_rate))
check("dynamic: scenario reaches 200 deg/s (body rate)", 190 <= max_rate <= 200.5, "max rate %.1f" % max_rate)


def errors(run):
    e = []
    for r in run.good():
        if r["t_sim"] < 3.0 or r["flags"] & pr.MG_INITIALISING:
            continue
        e.append(pr.angle_err(r, "roll"))
        e.append(pr.angle_err(r, "pitch"))
    return e


on = pr.Run("pipeline.elf", path, end + 0.5)
e_on = errors(on)
check("dynamic: firmware ran", on.rc == 0 and len(e_on) > 4000,
      "rc=%d errors=%d %s" % (on.rc, len(e_on), on.err[-200:]))
rms_on = pr.rms(e_on)
worst_on = max(abs(x) for x in e_on) if e_on else float("nan")
check("dynamic: RMS roll/pitch error <= 1.5 deg", rms_on <= 1.5, "RMS %.3f deg" % rms_on)
check("dynamic: worst roll/pitch error <= 5 deg", worst_on <= 5.0, "worst %.3f deg" % worst_on)
dropped = on.rows[-1]["dropped"] if on.rows else -1
check("dynamic: no sample dropped", dropped == 0, "dropped=%d" % dropped)

off = pr.Run("pipeline_norej.elf", path, end + 0.5)
e_off = errors(off)
rms_off = pr.rms(e_off)
worst_off = max(abs(x) for x in e_off) if e_off else float("nan")
print("# dynamic: rejection on:  RMS %.3f deg, worst %.3f deg" % (rms_on, worst_on))
print("# dynamic: rejection off: RMS %.3f deg, worst %.3f deg" % (rms_off, worst_off))
check("dynamic: rejection does not make it worse", rms_on <= rms_off * 1.02,
      "on %.3f off %.3f" % (rms_on, rms_off))
testlib.finish()
