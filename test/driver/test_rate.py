#!/usr/bin/python3
"""Data-ready interrupts per simulated time equal the rate DLPF and SMPLRT_DIV set.

Register map 4.2: sample rate = gyro output rate / (1 + SMPLRT_DIV), the gyro
output rate being 8 kHz with DLPF_CFG 0 and 1 kHz with 1..6. drv_rate.elf
counts INT0 interrupts over a Timer1 window (16 us ticks) and reports the
driver's samplePeriod_us(); INT0 must be in rising-edge mode (EICRA ISC01:0 =
3), never the low-level reset mode.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, kv_lines  # noqa: E402

TICK_S = 256 / 16e6
rc, out, err = mpusim("drv_rate.elf", "--seconds", "10")
check("rate_ran", rc == 0 and "done=1" in out, "rc=%d out=%r err=%r" % (rc, out[-300:], err[-300:]))
rows = [d for d in kv_lines(out) if "dlpf" in d]
check("rate_six_settings", len(rows) == 6, "rows: %r" % rows)
for d in rows:
    dlpf, div = int(d["dlpf"]), int(d["div"])
    rate = (8000.0 if dlpf in (0, 7) else 1000.0) / (1 + div)
    tag = "dlpf%d_div%d" % (dlpf, div)
    period = int(d["period_us"])
    check("rate_%s_period_us" % tag, period * rate == 1e6,
          "samplePeriod_us()=%d, datasheet %.3f us" % (period, 1e6 / rate))
    window = int(d["window_ticks"]) * TICK_S
    want = rate * window
    got = int(d["count"])
    check("rate_%s_interrupts" % tag, abs(got - want) <= 1,
          "%d data-ready interrupts in %.4f s, expected %.1f (%.1f Hz)" % (got, window, want, rate))
    check("rate_%s_int0_rising_edge" % tag, int(d["eicra"]) & 3 == 3 and int(d["eimsk"]) & 1 == 1,
          "EICRA=%s EIMSK=%s" % (d["eicra"], d["eimsk"]))
finish()
