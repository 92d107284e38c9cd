#!/usr/bin/python3
"""mpusim --second-part: the second virtual part answers at the other address,
by its own scenario (WHO_AM_I 0x70 there, 0x68 for the first), and drives its
INT on PD3 while the first drives PD2: with only one part's DATA_RDY_EN set
at a time, only that part's pin pulses (test/firmware/drv_two_parts.cpp
counts rising edges on both pins). Without --second-part nothing answers at
0x69. With --addr 0x69 the first part moves to 0x69 and the second to 0x68.
With --int-pin 3 the first part drives PD3 (alone, or with a second part,
which then drives PD2).
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, tmp, kv_lines  # noqa: E402


def scenario(name, text):
    p = tmp(name)
    with open(p, "w") as f:
        f.write(text + "t,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n")
    return p


def run(tag, *args):
    rc, out, err = mpusim("drv_two_parts.elf", "--seconds", "2", *args)
    lines = {l.split()[0]: dict(kv_lines(l)[0]) for l in out.splitlines() if l.strip()}
    check("%s: ran" % tag, rc == 0 and "done=1" in out, "rc=%d out=%r err=%r" % (rc, out[-300:], err[-200:]))
    merged = {}
    for l in kv_lines(out):
        merged.update(l)
    return lines, merged


clone = scenario("two_parts_b.csv", "#! whoami 0x70\n")
lines, d = run("two parts", "--second-part", clone)
a_on, b_on = lines.get("a_on", {}), lines.get("b_on", {})
check("two parts: both answer, each by its own scenario (WHO_AM_I 0x68 at 0x68, 0x70 at 0x69)",
      d.get("a") == "Ok" and d.get("b") == "Ok" and d.get("a_whoami") == "104" and d.get("b_whoami") == "112", str(d))
check("two parts: the first part's pulses on PD2 only", int(a_on.get("pd2", 0)) >= 5 and a_on.get("pd3") == "0",
      str(a_on))
check("two parts: the second part's pulses on PD3 only", int(b_on.get("pd3", 0)) >= 5 and b_on.get("pd2") == "0",
      str(b_on))

lines, d = run("one part")
check("one part: nothing at 0x69, and no pulse on PD3", d.get("a") == "Ok" and d.get("b") == "NoAck"
      and lines.get("b_on", {}).get("pd3") == "0", str(d))

lines, d = run("int pin 3", "--int-pin", "3")
a_on = lines.get("a_on", {})
check("--int-pin 3: the part's pulses on PD3 only", d.get("a") == "Ok" and int(a_on.get("pd3", 0)) >= 5
      and a_on.get("pd2") == "0", str(a_on))
lines, d = run("int pin 3, two parts", "--int-pin", "3", "--second-part", clone)
a_on, b_on = lines.get("a_on", {}), lines.get("b_on", {})
check("--int-pin 3 with a second part: the first on PD3, the second on PD2",
      int(a_on.get("pd3", 0)) >= 5 and a_on.get("pd2") == "0" and int(b_on.get("pd2", 0)) >= 5
      and b_on.get("pd3") == "0", "a %s b %s" % (a_on, b_on))

lines, d = run("swapped", "--addr", "0x69", "--second-part", clone)
# (At 0x68 now: the clone, which the firmware's genuine-only begin() refuses.)
check("--addr 0x69: the first part at 0x69, the second (the clone) at 0x68",
      d.get("a") == "BadWhoAmI" and d.get("b") == "Ok" and d.get("a_whoami") == "112" and d.get("b_whoami") == "104",
      str(d))
finish()
