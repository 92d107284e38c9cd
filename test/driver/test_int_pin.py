#!/usr/bin/python3
"""The INT wire on Arduino pin 3 (test/firmware/drv_int_pin.cpp, which
defines only the pin-3 handler, MPU6050_DATA_READY_ISR_PIN3).
- begin() refuses intPin 4 (BadArgument);
- with intPin 2, enableDataReadyInterrupt() refuses: INT0 has no handler in
  this program, and its first edge would reset the board (NoHandler);
- with intPin 0 (INT not wired) AutoRead starts without any handler, arms
  no interrupt (50 ms of pulses on PD2 count nothing and do not reset the
  board, which an armed INT0 without a handler would);
- with intPin 3 and the part's INT on PD3 (mpusim --int-pin 3): 200 ms of
  AutoRead at 1 kHz brings 200 samples (+-1), each pulse one read;
- the same firmware with the part's INT on PD2 sees no pulse on pin 3.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, kv_lines  # noqa: E402


def run(tag, *args):
    rc, out, err = mpusim("drv_int_pin.elf", "--seconds", "2", *args)
    d = {}
    for x in kv_lines(out):
        d.update(x)
    check(tag + ": ran", rc == 0 and d.get("done") == "1", "rc=%d out=%r err=%r" % (rc, out[-300:], err[-200:]))
    return d


d = run("wire on pin 3", "--int-pin", "3")
check("intPin 4 refused", d.get("pin4") == "BadArgument", str(d))
check("intPin 2 without its handler refused", d.get("pin2") == "NoHandler", str(d))
check("intPin 3 with its handler accepted", d.get("pin3") == "Ok", str(d))
d2 = run("wire on pin 2, intPin 0", "--int-pin", "2")
check("intPin 0: no handler needed, no pulse counted", d2.get("pin0") == "Ok" and d2.get("pin0_drdy") == "0", str(d2))
n = {k: int(d.get(k, -1)) for k in ("drdy", "completed", "got")}
check("pin 3: every pulse read, 200 in 200 ms", abs(n["got"] - 200) <= 1 and n["drdy"] == n["completed"]
      and n["got"] == n["completed"], str(n))
d = run("wire on pin 2", "--int-pin", "2")
check("pin 3 configured, wire on pin 2: no pulse seen", d.get("pin3") == "Ok" and d.get("drdy") == "0"
      and d.get("got") == "0", str(d))
finish()
