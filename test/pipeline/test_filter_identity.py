#!/usr/bin/python3
"""The wide products, the angle estimator and the integrator give
bit-identical results on the ATmega328P and on the host: the same source
(test/firmware/filter_vectors.cpp) runs in build/mpusim and as
build/host-filter/filter_vectors_host, and the outputs must match byte for
byte. (The host build is what tools/est_replay.cpp and the host unit tests
exercise, so this is what makes their results valid for the firmware.)"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import testlib
from testlib import check

rc, avr, err = testlib.mpusim("filter_vectors.elf", "--seconds", "120", timeout=600)
check("filter identity: AVR run", rc == 0, "rc=%d %s" % (rc, err[-200:]))
rc2, host, err2 = testlib.run([os.path.join(testlib.BUILD, "host-filter", "filter_vectors_host")])
check("filter identity: host run", rc2 == 0, "rc=%d %s" % (rc2, err2[-200:]))
al, hl = avr.splitlines(), host.splitlines()
check("filter identity: AVR output complete", al[-1:] == ["done"], "last line %r" % al[-1:])
counts = {k: sum(1 for l in al if l[:1] == k) for k in "mgehk"}
check("filter identity: all inputs covered", counts["m"] == 3000 and counts["g"] == 1000 and counts["e"] == 6000
      and counts["h"] == 252 and counts["k"] == 13, "%s" % counts)
first = next((i for i, (a, b) in enumerate(zip(al, hl)) if a != b), None)
why = "identical" if first is None else "line %d: AVR %r host %r" % (first + 1, al[first], hl[first])
if first is None and len(al) != len(hl):
    why = "%d AVR lines, %d host lines" % (len(al), len(hl))
check("filter identity: AVR equals host byte for byte", avr == host and len(avr) > 0, why)
# The stream must have exercised the estimator's branches.
flags = 0
for l in al:
    if l.startswith("e "):
        flags |= int(l.split()[4])
check("filter identity: rejection, stillness and saturation all seen",
      (flags & 0x02) and (flags & 0x10) and (flags & 0x20), "flags seen 0x%x" % flags)
testlib.finish()
