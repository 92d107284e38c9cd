#!/usr/bin/python3
"""Print the secant table of src/mpu6050gravity/estimator.cpp (kSecQ12).

    /usr/bin/python3 tools/gen_sec_table.py

sec(theta) in Q12 (4096 = 1.0) for theta = k * 90/256 deg, k = 0..256, with
theta clamped at 85 deg (the estimator's gimbal limit), rounded to nearest.
The table is committed in the source, so that an Arduino build needs no
generator; this script shows where the numbers come from and lets a test
compare them.
"""
import math

vals = [int(round(4096 / math.cos(math.radians(min(k * 90.0 / 256, 85.0))))) for k in range(257)]
lines = []
for i in range(0, len(vals), 12):
    lines.append("    " + ", ".join(str(v) for v in vals[i:i + 12]) + ",")
print("\n".join(lines))
