#!/usr/bin/python3
"""A sketch that sleeps with MPU6050Gravity::sleepIdle() wakes for every
sample, and at once (test/firmware/pipeline_sleep.cpp, 1 kHz: 16,000
cycles a sample).

- A, the plain loop (update(), else sleepIdle()): 200 samples, each within
  a quarter period of the period after the one before (the spacing varies
  by a few hundred cycles with the interrupts that meet; a sample slept
  through would wait for the next pulse or clock tick, up to a whole
  period more), and none dropped.
- B, a read that ended after update() returned false (its sample queued):
  sleepIdle() returns without sleeping (under 200 cycles: the call, the
  tests, the return; a sleep lasts to the next interrupt, thousands), and
  the next update() takes the sample, 200 times out of 200.
- C, sleepIdle() called while a read is on the bus: it sleeps through the
  read's own TWI interrupts and returns when the sample is there (the next
  update() takes it, 200 times out of 200), within half a period (not at
  the next pulse or tick).
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, kv_lines, tmp  # noqa: E402

PERIOD = 16000   # cycles at 16 MHz, 1 kHz
N = 200

MARKS = tmp("pipeline_sleep_markers.csv")
rc, out, err = mpusim("pipeline_sleep.elf", "--seconds", "5", "--markers", MARKS)
d = {}
for x in kv_lines(out):
    d.update(x)
check("sleep_wake_ran", rc == 0 and d.get("done") == "1" and d.get("begin") == "Ok",
      "rc=%d out=%r err=%r" % (rc, out[-300:], err[-300:]))

marks = []
with open(MARKS) as f:
    header = next(f).strip()
    check("markers_header", header == "cycle,value", "got %r" % header)
    for line in f:
        c, v = (int(x) for x in line.split(","))
        marks.append((c, v))


def spans(opening, closing):
    """Cycles from each `opening` mark to the `closing` mark after it."""
    out, at = [], None
    for c, v in marks:
        if v == opening:
            at = c
        elif v == closing and at is not None:
            out.append(c - at)
            at = None
    return out


# A: the spacing of the samples the plain loop took.
taken = [c for c, v in marks if v == 0x30]
gaps = [b - a for a, b in zip(taken, taken[1:])]
check("a_every_sample", d.get("a_taken") == str(N) and len(taken) == N, "a_taken=%r marks=%d" %
      (d.get("a_taken"), len(taken)))
check("a_spacing_within_a_quarter_period", gaps and max(abs(g - PERIOD) for g in gaps) <= PERIOD // 4,
      "gaps %d..%d cycles" % (min(gaps), max(gaps)) if gaps else "no gaps")
check("a_mean_spacing_is_the_period", gaps and abs(sum(gaps) / len(gaps) - PERIOD) < 100,
      "mean %.1f" % (sum(gaps) / len(gaps)) if gaps else "no gaps")

# B: the read ended before sleepIdle(): no sleep, the sample taken.
b = spans(0x31, 0x32)
check("b_every_sample", d.get("b_taken") == str(N) and d.get("b_missed") == "0",
      "b_taken=%r b_missed=%r" % (d.get("b_taken"), d.get("b_missed")))
check("b_no_sleep_with_a_sample_queued", len(b) == N and max(b) < 200,
      "%d spans, max %s cycles" % (len(b), max(b) if b else "-"))

# C: sleepIdle() during the read: back when the sample is there.
c = spans(0x33, 0x34)
check("c_every_sample", d.get("c_taken") == str(N) and d.get("c_missed") == "0",
      "c_taken=%r c_missed=%r" % (d.get("c_taken"), d.get("c_missed")))
check("c_back_within_half_a_period", len(c) == N and max(c) < PERIOD // 2,
      "%d spans, max %s cycles" % (len(c), max(c) if c else "-"))
check("no_sample_dropped", d.get("dropped") == "0" and d.get("bus_errors") == "0",
      "dropped=%r bus_errors=%r" % (d.get("dropped"), d.get("bus_errors")))
print("sleepIdle: A gaps %d..%d cycles; B %d..%d; C %d..%d" %
      (min(gaps or [0]), max(gaps or [0]), min(b or [0]), max(b or [0]), min(c or [0]), max(c or [0])))
finish()
