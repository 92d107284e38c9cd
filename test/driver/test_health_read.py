#!/usr/bin/python3
"""MPU6050Device::startHealthRead() / healthReadResult(): the pipeline's
health check (WHO_AM_I, PWR_MGMT_1) on the interrupt-driven TWI
(test/firmware/drv_health.cpp), on a bus timed as a 400 kHz bus is.

- Refusals: NotReady before begin(); NoData with no read started; Busy
  while one runs.
- 200 reads started at offsets of 0 to 39 x 16 us after a sample was
  taken, at 1 kHz: every one that started gives Ok with 0x68 and the
  PWR_MGMT_1 the driver wrote; some overlap the next data-ready pulse (the
  reads take about 0.2 ms), and those pulses' bursts follow the reads:
  no overrun, every pulse's sample read.
- abortRead() while the reads run: Timeout, reported once.
- The part gone (absent from 1.0 s): a read ends in NoAck, reported once
  (NoData after it).
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, tmp, kv_lines  # noqa: E402

sc = tmp("drv_health.csv")
with open(sc, "w") as f:
    f.write("#! noise datasheet\n#! seed 3\n#! fault 1.0 1.2 absent\n"
            "t,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n")
rc, out, err = mpusim("drv_health.elf", "--scenario", sc, "--seconds", "4")
check("health_ran", rc == 0 and "done=1" in out, "rc=%d out=%r err=%r" % (rc, out[-300:], err[-300:]))
d = {}
for x in kv_lines(out):
    d.update(x)
for case, want in (("before_begin", "NotReady"), ("none_started", "NoData"), ("in_flight", "Busy"),
                   ("aborted", "Timeout"), ("after_abort", "NoData"),
                   ("absent", "NoAck"), ("after_absent", "NoData")):
    check("health_" + case, d.get(case) == want, "got %r, want %r" % (d.get(case), want))
n = {k: int(d.get(k, -1)) for k in ("results_ok", "wrong", "overlapped", "busy", "drdy", "completed",
                                     "overrun", "dropped", "errors")}
check("health_results_right", n["wrong"] == 0 and n["results_ok"] + n["busy"] == 200 and n["results_ok"] >= 100,
      str(n))
check("health_reads_overlap_pulses", n["overlapped"] >= 20, "only %d of the reads met a pulse" % n["overlapped"])
check("health_pulse_during_reads_not_an_overrun", n["overrun"] == 0 and n["dropped"] == 0 and n["errors"] == 0,
      str(n))
check("health_pulse_during_reads_read_after", 0 <= n["drdy"] - n["completed"] <= 1, str(n))
finish()
