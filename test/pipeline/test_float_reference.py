#!/usr/bin/python3
"""The fixed-point estimator against a float64 complementary filter with the
same gains (tools/est_replay.cpp), both run on the host over exactly the raw
samples the simulated sensor served in the dynamic scenario: the RMS error
ratio fixed / float must be at most 1.10. The fixed-point code on the host is
the same code as on the AVR (bit identity is tested by test/math)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import testlib
from testlib import check
import scenarios

path, end, _, _ = scenarios.dynamic60()
samples = testlib.tmp("floatref.samples.csv")
truth = testlib.tmp("floatref.truth.csv")
rc, out, err = testlib.mpusim("pipeline.elf", "--scenario", path, "--seconds", end,
                              "--samples", samples, "--truth", truth, timeout=900)
check("float reference: simulator run", rc == 0, "rc=%d %s" % (rc, err[-200:]))
rc, out, err = testlib.run([os.path.join(testlib.BUILD, "est-replay"), samples, truth,
                            "--period-us", "2000", "--calib", "512"])
check("float reference: est-replay ran", rc == 0, "rc=%d %s" % (rc, err))
vals = dict(kv.split("=") for kv in out.split()) if rc == 0 else {}
ratio = float(vals.get("ratio", "nan"))
print("# float reference: " + out.strip())
check("float reference: fixed/float RMS ratio <= 1.10", ratio <= 1.10, out.strip())
check("float reference: compared enough samples", int(vals.get("n", "0")) > 50000, out.strip())
# The replay must see the same errors as the firmware does: the float filter
# itself is accurate on this scenario (a broken reference would make the
# ratio meaningless).
check("float reference: float filter RMS <= 1.5 deg", float(vals.get("float_rms", "nan")) <= 1.5,
      out.strip())

# Fault path: a malformed samples file is refused with its line number.
bad = testlib.tmp("floatref.bad.csv")
with open(bad, "w") as f:
    f.write("t,ax,ay,az,temp,gx,gy,gz\n0.1,1,2,3,4,5,6,7\n0.2,1,2,x,4,5,6,7\n")
rc, out, err = testlib.run([os.path.join(testlib.BUILD, "est-replay"), bad, truth])
check("float reference: bad samples file refused with its line", rc == 2 and ":3:" in err,
      "rc=%d err=%s" % (rc, err))
testlib.finish()
