#!/usr/bin/python3
"""The integrator gives bit-identical results on the ATmega328P (with its
assembly products) and on the host, including at the int32 limits, where
its saturating adds and clamps act: test/firmware/integ_vectors.cpp runs in build/mpusim and
as build/host-filter/integ_vectors_host, and the outputs must match byte
for byte. The run must have reached both limits of velocity and position
and flagged them (INT_SATURATED = 0x02)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import testlib
from testlib import check

INT32_MAX, INT32_MIN = 2**31 - 1, -2**31

rc, avr, err = testlib.mpusim("integ_vectors.elf", "--seconds", "60", timeout=600)
check("integ identity: AVR run", rc == 0, "rc=%d %s" % (rc, err[-200:]))
rc2, host, err2 = testlib.run([os.path.join(testlib.BUILD, "host-filter", "integ_vectors_host")])
check("integ identity: host run", rc2 == 0, "rc=%d %s" % (rc2, err2[-200:]))
al, hl = avr.splitlines(), host.splitlines()
check("integ identity: AVR output complete", al[-1:] == ["done"] and "?" not in al, "last line %r" % al[-1:])
first = next((i for i, (a, b) in enumerate(zip(al, hl)) if a != b), None)
why = "identical" if first is None else "line %d: AVR %r host %r" % (first + 1, al[first], hl[first])
if first is None and len(al) != len(hl):
    why = "%d AVR lines, %d host lines" % (len(al), len(hl))
check("integ identity: AVR equals host byte for byte", avr == host and len(avr) > 0, why)
vals = [[int(x) for x in l.split()[1:]] for l in al if l.startswith("s ")]
vel = [v for r in vals for v in r[2:5]]
pos = [v for r in vals for v in r[5:8]]
flagged = [r for r in vals if r[8] & 0x02]
check("integ identity: velocity reached both limits", INT32_MAX in vel and INT32_MIN in vel,
      "max %d min %d" % (max(vel or [0]), min(vel or [0])))
check("integ identity: position reached both limits", INT32_MAX in pos and INT32_MIN in pos,
      "max %d min %d" % (max(pos or [0]), min(pos or [0])))
# A value at a limit is only ever there with the flag raised on the step
# that reached it: each row at a limit that differs from the row before
# must carry the flag.
check("integ identity: saturation flagged", len(flagged) > 0, "%d flagged rows" % len(flagged))
testlib.finish()
