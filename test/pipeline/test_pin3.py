#!/usr/bin/python3
"""MPU6050Gravity with the INT wire on Arduino pin 3, or declared absent.
- test/firmware/pipeline_pin3.cpp (cfg.sensor.intPin = 3 and
  MPU6050_DATA_READY_ISR_PIN3(imu.device())), 1 s at 1 kHz:
  - the part's INT on PD3 (mpusim --int-pin 3): every sample taken by the
    pulse (Running, nothing polled, dropped or held);
  - the part's INT on PD2 (a wire on the other pin): the pulse is found
    missing once and every sample is polled (Polled, MG_NO_INT), none lost.
- test/firmware/pipeline_nohandler.cpp (intPin 3 without the handler):
  begin() returns NoHandler and nothing runs (state Idle, no result).
- test/firmware/pipeline_nowire.cpp (cfg.sensor.intPin = 0: INT not
  wired), burst and FIFO mode, 1 s at 1 kHz each, with the part pulsing
  PD2 (ignored: no interrupt armed) and with no pulse at all: polled from
  the first sample, so no held result at the start (stale 0), every
  sample taken, none dropped, and no result flagged MG_NO_INT (polling is
  the configuration, not a fault: noint 0) or MG_BAD after 100 ms.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, kv_lines, tmp  # noqa: E402


def run(tag, firmware, *args):
    rc, out, err = mpusim(firmware, "--seconds", "4", *args)
    d = {}
    for x in kv_lines(out):
        d.update(x)
    check(tag + ": ran", rc == 0 and d.get("done") == "1", "rc=%d out=%r err=%r" % (rc, out[-300:], err[-200:]))
    return d


def num(d, k):
    return int(d.get(k, -1))


d = run("wire on pin 3", "pipeline_pin3.elf", "--int-pin", "3")
check("wire on pin 3: every sample from the pulse", d.get("begin") == "Ok" and num(d, "state") == 1
      and abs(num(d, "samples") - 1000) <= 2 and num(d, "polled") == 0 and num(d, "noint") == 0
      and num(d, "dropped") == 0 and num(d, "stale") == 0, str(d))
d = run("wire on pin 2", "pipeline_pin3.elf", "--int-pin", "2")
check("wire on the other pin: found missing once, every sample polled", d.get("begin") == "Ok"
      and num(d, "state") == 2 and num(d, "noint") == 1 and num(d, "polled") == num(d, "samples")
      and abs(num(d, "samples") - 1000) <= 6 and num(d, "dropped") == 0, str(d))
d = run("no pin-3 handler", "pipeline_nohandler.elf", "--int-pin", "3")
check("no pin-3 handler: begin() refuses, nothing runs", d.get("begin") == "NoHandler"
      and num(d, "updates") == 0 and num(d, "state") == 0, str(d))
for tag, extra in (("part pulsing PD2", []), ("no pulse", ["fault 0 100 no_int"])):
    sc = tmp("nowire_%d.csv" % len(extra))
    with open(sc, "w") as f:
        f.write("#! noise datasheet\n#! seed 2\n" + "".join("#! %s\n" % e for e in extra) +
                "t,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n")
    rc, out, err = mpusim("pipeline_nowire.elf", "--scenario", sc, "--seconds", "6")
    modes = {}
    for line in out.splitlines():
        if line.startswith("mode="):
            d = kv_lines(line)[0]
            modes[d["mode"]] = d
    check("intPin 0, %s: ran" % tag, rc == 0 and "done=1" in out and len(modes) == 2,
          "rc=%d out=%r err=%r" % (rc, out[-300:], err[-200:]))
    for mode, d in sorted(modes.items()):
        name = "intPin 0, %s, %s" % (tag, mode)
        check(name + ": polled from the first sample, every sample, unflagged",
              d.get("begin") == "Ok" and num(d, "state") == 2 and abs(num(d, "samples") - 1000) <= 3
              and num(d, "polled") == num(d, "samples") and num(d, "noint") == 0 and num(d, "stale") == 0
              and num(d, "dropped") == 0 and num(d, "flagged") == 0 and num(d, "bad") == 0, str(d))
finish()
