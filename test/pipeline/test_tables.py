#!/usr/bin/python3
"""The secant table committed in src/mpu6050gravity/estimator.cpp is what
tools/gen_sec_table.py computes from its definition, entry for entry."""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import testlib
from testlib import check

src = open(os.path.join(testlib.ROOT, "src", "mpu6050gravity", "estimator.cpp")).read()
m = re.search(r"kSecQ12\[257\] PROGMEM = \{([^}]*)\}", src)
check("secant table found in estimator.cpp", m is not None, "no kSecQ12[257] table")
table = [int(v) for v in re.findall(r"\d+", m.group(1))] if m else []
rc, out, err = testlib.run(["/usr/bin/python3", os.path.join(testlib.ROOT, "tools", "gen_sec_table.py")])
gen = [int(v) for v in re.findall(r"\d+", out)]
check("secant table generator ran", rc == 0 and len(gen) == 257, "rc=%d n=%d %s" % (rc, len(gen), err))
diff = [i for i, (a, b) in enumerate(zip(table, gen)) if a != b]
check("secant table equals its generator", len(table) == 257 and not diff,
      "%d entries, first difference at %s" % (len(table), diff[:1]))
testlib.finish()
