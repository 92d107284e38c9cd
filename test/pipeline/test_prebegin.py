#!/usr/bin/python3
"""MPU6050Gravity before a successful begin() (test/firmware/pipeline_prebegin.cpp).

The object's constructor leaves every byte zero, so a global one is placed
with the zeroed variables (.bss) and needs no initial data in flash (about
500 bytes on every sketch); the symbols of the firmware's two objects must
be in .bss. That zero state must still read as the header says:
- before begin(), and after a begin() that failed (NoAck: nothing at 0x69),
  update() is false, result() carries MG_INITIALISING, state() is Idle,
  mode() is Exact, the estimator reports EST_INITIALISING, the driver's
  poll time-out is its documented default of 2000, no sample processed;
- after a good begin(), the first result carries MG_INITIALISING and the
  next nineteen (at rest, flat) none of the MG_BAD flags;
- sleepIdle() returns at once while the pipeline is not running.
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, kv_lines, tmp, BUILD  # noqa: E402

ELF = os.path.join(BUILD, "firmware", "pipeline_prebegin.elf")
MARKS = tmp("pipeline_prebegin_markers.csv")
rc, out, err = mpusim("pipeline_prebegin.elf", "--seconds", "5", "--markers", MARKS)
d = {}
for x in kv_lines(out):
    d.update(x)
check("prebegin_ran", rc == 0 and d.get("done") == "1", "rc=%d out=%r err=%r" % (rc, out[-300:], err[-300:]))

expect = {"absent_begin": "NoAck", "begin": "Ok", "results": "20", "first_initialising": "1",
          "later_initialising": "0", "later_bad": "0", "running_state": "1"}
for tag in ("fresh", "absent"):
    expect.update({tag + "_update": "0", tag + "_initialising": "1", tag + "_state": "0", tag + "_exact": "1",
                   tag + "_est_initialising": "1", tag + "_poll_timeout": "2000", tag + "_processed": "0"})
for k, v in expect.items():
    check(k, d.get(k) == v, "got %r, expected %r" % (d.get(k), v))

# sleepIdle() before a successful begin() returns at once: the cycles
# between the firmware's marks 0x10 and 0x11, once per object. A sleep
# would last to the next interrupt (the firmware's 1 ms clock: 16,000
# cycles); the call, a state test and the return take a few dozen.
spans, opened = [], None
with open(MARKS) as f:
    next(f)
    for line in f:
        c, v = (int(x) for x in line.split(","))
        if v == 0x10:
            opened = c
        elif v == 0x11 and opened is not None:
            spans.append(c - opened)
            opened = None
check("sleep_idle_returns_at_once_before_begin", len(spans) == 2 and max(spans) < 100, "cycles %r" % spans)

# Where the linker put the two objects: type b/B is .bss (d/D would be
# initialised data, copied from flash at start-up).
nm = subprocess.run(["avr-nm", ELF], stdout=subprocess.PIPE, universal_newlines=True)
types = {}
for line in nm.stdout.splitlines():
    parts = line.split()
    if len(parts) == 3:
        types[parts[2]] = parts[1]
for sym in ("_ZL3imu", "_ZL6absent"):
    check("%s_in_bss" % sym, types.get(sym) in ("b", "B"), "avr-nm type %r" % types.get(sym))
finish()
