#!/usr/bin/python3
"""Malformed input to the two CSV readers gets a clear error naming the
line, and nothing else: gc-eval exits 1 with "gc-eval: line N: ..." and an
empty stdout; mpusim exits 3 with "FILE:N: ..." and runs nothing. Each case
is a valid file with one defect put at a known line, so the expected line
number comes from the construction, not from the tools."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import BUILD, MPUSIM, check, finish, run, tmp  # noqa: E402

GC_EVAL = os.path.join(BUILD, "gc-eval")
GOOD_ROWS = ["0,0,16384,0,0,0", "-100,200,16000,12.5,-30,0", "5,6,7,1.25,2.5,-3"]
# (what, bad row): the bad row replaces row 2 of three (file line 3 after the header).
GC_DEFECTS = [
    ("too few fields", "1,2,3,4,5"),
    ("too many fields", "1,2,3,4,5,6,7"),
    ("empty field", "1,,3,4,5,6"),
    ("count out of int16", "32768,0,0,0,0,0"),
    ("decimal count", "1.5,0,0,0,0,0"),
    ("junk after a number", "1,2,3x,0,0,0"),
    ("not a number", "a,b,c,d,e,f"),
    ("bare sign", "-,0,0,0,0,0"),
    ("point without digit", "0,0,0,1.,0,0"),
    ("NUL byte", "0,0,\x000,0,0,0"),
    ("binary junk", "\xff\xfe,\x01,0,0,0,0"),
]
for what, bad in GC_DEFECTS:
    text = "ax,ay,az,alpha_deg,beta_deg,mu_deg\n%s\n%s\n%s\n" % (GOOD_ROWS[0], bad, GOOD_ROWS[2])
    p = __import__("subprocess").run([GC_EVAL], input=text.encode("latin-1"), capture_output=True, timeout=30)
    err = p.stderr.decode("latin-1")
    check("gc-eval refuses %s with its line" % what,
          p.returncode == 1 and p.stdout == b"" and err.startswith("gc-eval: line 3: ") and len(err.splitlines()) == 1,
          "rc=%d stdout=%r stderr=%r" % (p.returncode, p.stdout[:80], err[:200]))

HEADER = "t,roll,pitch,yaw,ax,ay,az"
# (what, lines): the defect is on the line marked with a leading '!'.
SC_DEFECTS = [
    ("unknown directive", ["#! noise datasheet", "!#! wobble 3", HEADER, "0,0,0,0,0,0,0"]),
    ("directive arguments", ["!#! seed", HEADER, "0,0,0,0,0,0,0"]),
    ("unknown fault kind", ["!#! fault 1 2 melt", HEADER, "0,0,0,0,0,0,0"]),
    ("reversed fault window", ["!#! fault 2 1 freeze", HEADER, "0,0,0,0,0,0,0"]),
    ("fault argument missing", ["!#! fault 1 2 spikes", HEADER, "0,0,0,0,0,0,0"]),
    ("malformed number", [HEADER, "0,0,0,0,0,0,0", "!1,1.2.3,0,0,0,0,0"]),
    ("nan", [HEADER, "0,0,0,0,0,0,0", "!1,nan,0,0,0,0,0"]),
    ("time not increasing", [HEADER, "0,0,0,0,0,0,0", "1,0,0,0,0,0,0", "!1,0,0,0,0,0,0"]),
    ("missing field", [HEADER, "!0,0,0,0,0,0"]),
    ("extra field", [HEADER, "0,0,0,0,0,0,0", "!1,0,0,0,0,0,0,0"]),
    ("duplicate column", ["!t,roll,roll,yaw,ax,ay,az", "0,0,0,0,0,0,0"]),
    ("unknown column", ["!t,roll,pitch,yaw,ax,ay,bz", "0,0,0,0,0,0,0"]),
    ("binary junk", [HEADER, "0,0,0,0,0,0,0", "!\x01\xff\xfe,0,0,0,0,0,0"]),
]
for i, (what, lines) in enumerate(SC_DEFECTS):
    bad_line = next(n + 1 for n, l in enumerate(lines) if l.startswith("!"))
    path = tmp("malformed%02d.csv" % i)
    with open(path, "w", encoding="latin-1") as f:
        f.write("\n".join(l[1:] if l.startswith("!") else l for l in lines) + "\n")
    rc, out, err = run([MPUSIM, "--scenario", path, "--seconds", "0.1",
                        os.path.join(BUILD, "sim-fw", "sleeper.elf")], timeout=60)
    check("scenario refuses %s at %s:%d" % (what, os.path.basename(path), bad_line),
          rc == 3 and out == "" and ("%s:%d: " % (path, bad_line)) in err,
          "rc=%d stdout=%r stderr=%r" % (rc, out[:80], err[:300]))
finish()
