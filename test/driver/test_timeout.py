#!/usr/bin/python3
"""TWI master fault paths: time-outs, interrupts off, owner abort, Busy.

Expectations from the contract in twi_master.h: twiCheckTimeout(100) ends a
never-serviced transaction with Timeout on its 101st call and calls the
callback once; a blocking call with interrupts off returns InterruptsOff; a
blocking 14-byte read whose interrupt is switched off returns Timeout after
waiting its bound twiTimeoutBound_us(14) = 500 + 18 * 45 us (400 kHz), not
less and not much more (interrupt time on top, < 150 us); after every fault
the next transaction works (WHO_AM_I reads 0x68); a second start while one
runs returns Busy and the first completes untouched.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, tmp, kv_lines, read_csv  # noqa: E402

F_CPU = 16000000
BOUND14_US = 500 + (14 + 4) * 45
mk = tmp("drv_timeout_markers.csv")
rc, out, err = mpusim("drv_timeout.elf", "--markers", mk, "--seconds", "5")
check("timeout_ran", rc == 0 and "done=1" in out, "rc=%d out=%r err=%r" % (rc, out[-300:], err[-300:]))
lines = kv_lines(out)
names = {int(v): k for k, v in lines[0].items()} if lines else {}
code = {k: int(v) for k, v in lines[0].items()} if lines else {}
cases = {}
for line in out.splitlines():
    if line.startswith("case="):
        d = kv_lines(line)[0]
        cases[d["case"]] = d


def name(d, key):
    return names.get(int(d.get(key, -1)), d.get(key))


def case(c):
    d = cases.get(c)
    check("timeout_case_%s_present" % c, d is not None, "output %r" % out[-400:])
    return d or {}


d = case("A")
check("nonblocking_timeout_result", name(d, "result") == "Timeout", "result %s" % name(d, "result"))
check("nonblocking_timeout_after_bound", d.get("checks") == "101", "ended after %s checks, want 101" % d.get("checks"))
check("nonblocking_timeout_callback_once", d.get("callbacks") == "1" and name(d, "cb_result") == "Timeout",
      "callbacks=%s cb_result=%s" % (d.get("callbacks"), name(d, "cb_result")))
check("nonblocking_timeout_recovers", name(d, "recover") == "Ok" and d.get("whoami") == str(0x68),
      "after the abort: %s whoami=%s" % (name(d, "recover"), d.get("whoami")))

d = case("B")
check("blocking_interrupts_off_refused", name(d, "result") == "InterruptsOff", "result %s" % name(d, "result"))

d = case("C")
check("blocking_timeout_result", name(d, "result") == "Timeout", "result %s" % name(d, "result"))
check("blocking_timeout_bound_documented", d.get("bound_us") == str(BOUND14_US),
      "twiTimeoutBound_us(14)=%s, header says %d" % (d.get("bound_us"), BOUND14_US))
check("blocking_timeout_recovers", name(d, "recover") == "Ok" and d.get("whoami") == str(0x68),
      "after the time-out: %s whoami=%s" % (name(d, "recover"), d.get("whoami")))
marks = read_csv(mk) if os.path.exists(mk) else []
c3 = [int(r["cycle"]) for r in marks if r["value"] == "3"]
c4 = [int(r["cycle"]) for r in marks if r["value"] == "4"]
if check("blocking_timeout_markers", len(c3) == 1 and len(c4) == 1, "markers %r" % marks):
    took = c4[0] - c3[0]
    lo = BOUND14_US * F_CPU // 1000000
    hi = lo + 150 * F_CPU // 1000000
    print("blocking time-out: %d cycles (%.1f us), bound %d us" % (took, took * 1e6 / F_CPU, BOUND14_US))
    check("blocking_timeout_waits_the_bound", lo <= took <= hi,
          "time-out after %d cycles, expected %d..%d" % (took, lo, hi))

d = case("D")
check("abort_started", name(d, "start") == "Ok", "start %s" % name(d, "start"))
check("abort_result", name(d, "result") == "Timeout" and d.get("callbacks") == "1" and name(d, "cb_result") == "Timeout",
      "twiAbort -> %s, callbacks=%s cb=%s" % (name(d, "result"), d.get("callbacks"), name(d, "cb_result")))
check("abort_recovers", name(d, "recover") == "Ok" and d.get("whoami") == str(0x68),
      "after the abort: %s whoami=%s" % (name(d, "recover"), d.get("whoami")))

d = case("E")
check("busy_second_start_refused", name(d, "second") == "Busy", "second start %s" % name(d, "second"))
check("busy_first_untouched", name(d, "first") == "Ok" and d.get("whoami") == str(0x68) and d.get("callbacks") == "1",
      "first %s whoami=%s callbacks=%s" % (name(d, "first"), d.get("whoami"), d.get("callbacks")))
finish()
