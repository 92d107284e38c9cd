#!/usr/bin/python3
"""MPU6050Device::startPolledRead(): AutoRead without the data-ready pulse
(test/firmware/drv_polled.cpp).

Scenario: no INT pulse at all (fault no_int), roll turning at 1000 deg/s
with no noise, so at 1 kHz consecutive samples are exactly 1 deg of roll
apart: a sample read twice shows as a 0 deg step, one lost as 2 deg, and a
burst that mixed two instants misses |(ay, az)| = 16384 (as in
test_burst.py). The part is absent from 1.0 s to 1.2 s.
- Refusals: NotReady before begin(); BadArgument with the interrupt off
  and in CountOnly mode; Busy while a poll is in flight.
- 200 ms of polls: 200 samples (+-1), none from a pulse (drdy 0), every
  completed burst taken, nothing dropped, overrun or failed; each sample
  one instant; every roll step 1 deg.
- A FIFO overflow flag that a poll read (and so cleared) in INT_STATUS is
  kept for readFifoOverflow(): false before the FIFO runs, true after it
  overflowed during the polls and was stopped.
- The part gone: pollSample() reports NoAck (the poll's failed status
  read), counted in errorCount(), each failed poll exactly once (over
  100 ms of failing polls, the errors reported equal errorCount()'s rise);
  when the part is back, samples come again.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, tmp, kv_lines  # noqa: E402

sc = tmp("drv_polled.csv")
with open(sc, "w") as f:
    f.write("#! noise none\n#! fault 0 100 no_int\n#! fault 1.0 1.2 absent\n"
            "t,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n10,10000,0,0,0,0,0\n")
rc, out, err = mpusim("drv_polled.elf", "--scenario", sc, "--seconds", "6")
check("polled_ran", rc == 0 and "done=1" in out, "rc=%d out=%r err=%r" % (rc, out[-300:], err[-300:]))
d = {}
for line in out.splitlines():
    if not line.startswith("p "):
        for x in kv_lines(line):
            d.update(x)
samples = [kv_lines(l)[0] for l in out.splitlines() if l.startswith("p ")]

for case, want in (("refuse_before_begin", "NotReady"), ("refuse_interrupt_off", "BadArgument"),
                   ("refuse_count_only", "BadArgument"), ("first", "Ok"), ("refuse_in_flight", "Busy")):
    check("polled_" + case, d.get(case) == want, "got %r, want %r" % (d.get(case), want))

n = {k: int(d.get(k, -1)) for k in ("drdy", "completed", "overrun", "dropped", "errors", "got", "other")}
check("polled_sample_count", abs(n["got"] - 200) <= 1, "got %d in 200 ms at 1 kHz" % n["got"])
check("polled_no_pulse_counted", n["drdy"] == 0, "drdy %d" % n["drdy"])
check("polled_every_burst_taken", n["completed"] == n["got"] and n["dropped"] == 0 and n["overrun"] == 0,
      str(n))
check("polled_no_error", n["errors"] == 0 and n["other"] == 0, str(n))
check("polled_samples_printed", len(samples) == min(200, n["got"]), "%d lines" % len(samples))
worst = max([abs(math.hypot(int(s["ay"]), int(s["az"])) - 16384) for s in samples] or [99])
check("polled_one_instant", worst <= 4, "worst | |(ay,az)| - 16384 | = %.1f counts" % worst)
rolls = [math.degrees(math.atan2(int(s["ay"]), int(s["az"]))) for s in samples]
steps = [((b - a + 180) % 360) - 180 for a, b in zip(rolls, rolls[1:])]
off = [(i, round(st, 3)) for i, st in enumerate(steps) if abs(st - 1.0) > 0.05]
check("polled_each_sample_once", steps and not off,
      "%d steps not 1 deg (0: read twice, 2: lost): %s" % (len(off), off[:5]))

check("polled_fifo_overflow_kept", d.get("oflow_before") == "0" and d.get("oflow_kept") == "1",
      "oflow_before=%r oflow_kept=%r" % (d.get("oflow_before"), d.get("oflow_kept")))
check("polled_absent_reported", d.get("absent_err") == "NoAck" and int(d.get("absent_errors", 0)) >= 10,
      "absent_err=%r absent_errors=%r" % (d.get("absent_err"), d.get("absent_errors")))
check("polled_absent_each_failure_reported_once", d.get("absent_reported") == d.get("absent_errors"),
      "reported %r, errorCount() rose by %r" % (d.get("absent_reported"), d.get("absent_errors")))
check("polled_back_after_absent", d.get("back") == "20", "back=%r" % d.get("back"))
finish()
