#!/usr/bin/python3
"""A burst read is one sampling instant; the interrupt-driven path loses nothing silently.

Scenario: roll turning at 1000 deg/s, no noise, so between two accelerometer
updates (1 kHz) the roll moves 1 deg. The specific force is (0, sin r, cos r)
g: within one instant ay^2 + az^2 = (16384)^2 at +-2 g whatever r, while
ay and az taken from two instants 1 deg apart miss it by up to ~140 counts.
The gyro reads the roll rate, 1000 deg/s * 16.4 LSB at +-2000 deg/s.
Interrupt path: every data-ready interrupt is either a completed read, an
overrun (counted) or an error; every completed sample is either taken by
pollSample() or counted as dropped. Rates from the register map (1 kHz with
DLPF 1, 8 kHz with DLPF 0, divider 0) over the Timer1 windows of the firmware.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, tmp, kv_lines  # noqa: E402

sc = tmp("drv_burst.csv")
with open(sc, "w") as f:
    f.write("#! noise none\nt,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n10,10000,0,0,0,0,0\n")
rc, out, err = mpusim("drv_burst.elf", "--scenario", sc, "--seconds", "10")
check("burst_ran", rc == 0 and "done=1" in out, "rc=%d out=%r err=%r" % (rc, out[-300:], err[-300:]))
bursts = [kv_lines(l)[0] for l in out.splitlines() if l.startswith("b ")]
check("burst_count", len(bursts) == 300, "%d bursts printed" % len(bursts))
worst, worst_at = 0.0, None
gx_bad = []
rolls = []
for i, d in enumerate(bursts):
    ay, az, gx = int(d["ay"]), int(d["az"]), int(d["gx"])
    dev = abs(math.hypot(ay, az) - 16384)
    if dev > worst:
        worst, worst_at = dev, (i, ay, az)
    if abs(gx - 16400) > 2:
        gx_bad.append((i, gx))
    rolls.append(math.degrees(math.atan2(ay, az)))
check("burst_one_instant_accel", worst <= 4,
      "worst | |(ay,az)| - 16384 | = %.1f counts at burst %r" % (worst, worst_at))
check("burst_gyro_rate", not gx_bad, "gx != 16400 (1000 deg/s): %r" % gx_bad[:5])
# The roll seen by the bursts must move (the check above is only meaningful
# when the orientation changes between reads): at least 90 deg covered.
steps = [((b - a + 180) % 360) - 180 for a, b in zip(rolls, rolls[1:])]
check("burst_orientation_moves", sum(steps) > 90 and all(s >= 0 for s in steps),
      "roll advanced %.1f deg over the bursts, min step %.2f" % (sum(steps), min(steps) if steps else 0))

cases = {}
for line in out.splitlines():
    if line.startswith("case="):
        d = kv_lines(line)[0]
        cases[d["case"]] = {k: (int(v) if k != "case" else v) for k, v in d.items()}
# At 8 kHz the TWI handlers of one read need more CPU than the 125 us
# period has, so the INT0 flag can be set again before its handler runs and
# two edges coalesce (the AVR latches one pending edge): a few edges in 400
# may go uncounted there, depending on the phase of the window. At 1 kHz
# none may.
for name, want_drdy, slack, expect_overrun in (("auto1k", 200, 1, False), ("auto8k", 400, 4, True)):
    d = cases.get(name)
    if not check("%s_present" % name, d is not None, "output %r" % out[-400:]):
        continue
    check("%s_interrupt_count" % name, abs(d["drdy"] - want_drdy) <= slack,
          "%d data-ready interrupts, expected %d +- %d" % (d["drdy"], want_drdy, slack))
    check("%s_every_interrupt_accounted" % name, d["completed"] + d["overrun"] + d["errors"] == d["drdy"],
          "completed %d + overrun %d + errors %d != drdy %d" % (d["completed"], d["overrun"], d["errors"], d["drdy"]))
    check("%s_every_sample_accounted" % name, d["got"] == d["completed"] - d["dropped"],
          "taken %d != completed %d - dropped %d" % (d["got"], d["completed"], d["dropped"]))
    check("%s_no_errors" % name, d["errors"] == 0 and d["other"] == 0, "errors %d other %d" % (d["errors"], d["other"]))
    check("%s_samples_one_instant" % name, d["bad"] == 0, "%d samples off 1 g" % d["bad"])
    if expect_overrun:
        check("%s_overrun_counted" % name, d["overrun"] > 0 and d["completed"] > 0,
              "overrun %d completed %d: a 14-byte read outlasts the 125 us period" % (d["overrun"], d["completed"]))
    else:
        check("%s_no_overrun" % name, d["overrun"] == 0 and d["dropped"] == 0,
              "overrun %d dropped %d at 1 kHz" % (d["overrun"], d["dropped"]))
finish()
