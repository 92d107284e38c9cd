#!/usr/bin/python3
"""Bus faults injected by the scenario reach the caller as the right status, then clear.

Scenario faults: nack_data 0.3..0.4 s (address ACKed, bytes refused: TWSR
0x30 after the register byte -> DataNack), absent 0.5..0.6 s (no ACK of the
address -> NoAck), nack_data 1.4..1.5 s during the interrupt-driven phase.
Blocking reads every ~10 ms: each status change must land within one read
period after the window edge (times from the GPIOR0 marker cycles / 16 MHz).
Interrupt phase at 100 Hz (begin() default: DLPF 3, divider 9): 0.1 s of
fault = 10 failed bursts, each reported once by pollSample(), and every
interrupt accounted for.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, tmp, kv_lines, read_csv  # noqa: E402

F_CPU = 16e6
READ_PERIOD = 0.012   # 10 ms wait + the read itself, with margin
sc = tmp("drv_faults.csv")
with open(sc, "w") as f:
    f.write("#! fault 0.3 0.4 nack_data\n#! fault 0.5 0.6 absent\n#! fault 1.4 1.5 nack_data\n"
            "t,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n")
mk = tmp("drv_faults_markers.csv")
rc, out, err = mpusim("drv_faults.elf", "--scenario", sc, "--markers", mk, "--seconds", "5")
check("faults_ran", rc == 0 and "done=1" in out and "begin=Ok" in out,
      "rc=%d out=%r err=%r" % (rc, out[-300:], err[-300:]))
lines = kv_lines(out)
codes = next((d for d in lines if "DataNack" in d), {})
names = {int(v): k for k, v in codes.items()}
marks = [(int(r["cycle"]) / F_CPU, int(r["value"])) for r in read_csv(mk)] if os.path.exists(mk) else []
trans = [(t, names.get(v - 0x10, "code%d" % (v - 0x10))) for t, v in marks if 0x10 < v < 0x20 or (v == 0x10 and t > 0.2)]
want = [(0.3, "DataNack"), (0.4, "Ok"), (0.5, "NoAck"), (0.6, "Ok")]
check("faults_transitions", [n for _, n in trans] == [n for _, n in want],
      "status changes seen %r, expected %r" % (trans, want))
if len(trans) == len(want):
    for (t, n), (t0, n0) in zip(trans, want):
        check("faults_%s_at_%.1fs" % (n0, t0), n == n0 and t0 <= t <= t0 + READ_PERIOD,
              "%s seen at %.4f s, window edge %.1f s" % (n, t, t0))

auto = next((d for d in lines if "drdy" in d), None)
if check("faults_auto_present", auto is not None, "output %r" % out[-300:]):
    a = {k: int(v) for k, v in auto.items()}
    t20 = [t for t, v in marks if v == 0x20]
    t21 = [t for t, v in marks if v == 0x21]
    span = (t21[0] - t20[0]) if t20 and t21 else 0.5
    check("faults_auto_interrupts", abs(a["drdy"] - 100 * span) <= 2,
          "%d interrupts in %.3f s at 100 Hz" % (a["drdy"], span))
    check("faults_auto_errors", abs(a["errors"] - 10) <= 1, "%d failed bursts in 0.1 s of nack_data" % a["errors"])
    check("faults_auto_reported_once_each", a["reported"] == a["errors"] and a["other"] == 0,
          "pollSample reported DataNack %d times for %d errors (other %d)" % (a["reported"], a["errors"], a["other"]))
    check("faults_auto_accounted", a["completed"] + a["overrun"] + a["errors"] == a["drdy"] and a["got"] == a["completed"],
          "completed %d + overrun %d + errors %d vs drdy %d; got %d" %
          (a["completed"], a["overrun"], a["errors"], a["drdy"], a["got"]))
finish()
