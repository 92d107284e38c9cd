#!/usr/bin/python3
"""result()'s division-free conversions (MPU6050Gravity::countsToMg,
umToMm) equal the rounded divisions they replace, on the AVR
(test/firmware/pipeline_conv.cpp compares them with the division itself)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import testlib  # noqa: E402
from testlib import check  # noqa: E402

rc, out, err = testlib.mpusim("pipeline_conv.elf", "--seconds", 120, timeout=600)
kv = [d for d in testlib.kv_lines(out) if "checked" in d]
check("conv: firmware ran and reported", rc == 0 and len(kv) == 1,
      "rc=%d out=%r err=%r" % (rc, out[-300:], err[-300:]))
d = kv[0] if kv else {}
# 29 edges x (1 + 4 shifts, when in range) + 8401 x 5 + 6000 x 3
check("conv: every value checked", int(d.get("checked", 0)) >= 8401 * 5 + 6000 * 3,
      "checked=%r" % d.get("checked"))
check("conv: mg equals counts * 1000 / 2^shift rounded", d.get("mg_bad") == "0",
      "mg_bad=%r %s" % (d.get("mg_bad"), out[:300]))
check("conv: mm equals um / 1000 rounded", d.get("mm_bad") == "0",
      "mm_bad=%r %s" % (d.get("mm_bad"), out[:300]))
testlib.finish()
