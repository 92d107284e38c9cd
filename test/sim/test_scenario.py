#!/usr/bin/python3
"""The scenario reader: every malformed input is refused with FILE:LINE,
exit status 3 and nothing run (empty stdout); well-formed variants are
accepted. Firmware: test/sim/fw/sleeper (prints nothing itself)."""
import os
from simtest import FW, sim, scenario, tmp, read_csv, check, finish

ELF = FW("sleeper")
HDR = "t,roll,pitch,yaw,ax,ay,az\n"

# (name, text, line, words that must appear in the message)
BAD = [
    ("unknown directive", "#! frobnicate 1\n" + HDR + "0,0,0,0,0,0,0\n", 1, ["frobnicate"]),
    ("directive without argument", HDR + "#! seed\n0,0,0,0,0,0,0\n", 2, ["seed", "1 argument"]),
    ("directive with too few arguments", "# c\n#! accel_bias_g 0.1 0.2\n" + HDR + "0,0,0,0,0,0,0\n", 2,
     ["accel_bias_g", "3"]),
    ("directive with too many arguments", "#! temp_c 25 26\n" + HDR + "0,0,0,0,0,0,0\n", 1, ["temp_c"]),
    ("malformed directive number", "#! gyro_bias_dps 1 2 x3\n" + HDR + "0,0,0,0,0,0,0\n", 1, ["x3"]),
    ("unknown noise model", "#! noise loud\n" + HDR + "0,0,0,0,0,0,0\n", 1, ["loud"]),
    ("whoami not a byte", "#! whoami 0x168\n" + HDR + "0,0,0,0,0,0,0\n", 1, ["0x168"]),
    ("number 1.2.3", HDR + "0,0,0,0,0,0,0\n1,1.2.3,0,0,0,0,0\n", 3, ["1.2.3", "roll"]),
    ("number abc", HDR + "0,0,0,abc,0,0,0\n", 2, ["abc", "yaw"]),
    ("empty field", HDR + "0,0,0,0,0,,0\n", 2, ["ay"]),
    ("trailing garbage", HDR + "0,0,0,0,0,0,1g\n", 2, ["1g"]),
    ("time going backwards", HDR + "0,0,0,0,0,0,0\n2,0,0,0,0,0,0\n1,0,0,0,0,0,0\n", 4, ["time"]),
    ("equal times", HDR + "0,0,0,0,0,0,0\n\n0,5,0,0,0,0,0\n", 4, ["time"]),
    ("missing column in a row", HDR + "0,0,0,0,0,0\n", 2, ["7 fields", "6"]),
    ("extra column in a row", HDR + "0,0,0,0,0,0,0\n1,0,0,0,0,0,0,0\n", 3, ["7 fields", "8"]),
    ("missing header", "# no header\n0,0,0,0,0,0,0\n", 2, ["header"]),
    ("header lacks a column", "t,roll,pitch,yaw,ax,ay\n0,0,0,0,0,0\n", 1, ["az"]),
    ("unknown column", "t,roll,pitch,yaw,ax,ay,az,bz\n", 1, ["bz"]),
    ("duplicate column", "t,roll,roll,yaw,ax,ay,az\n", 1, ["roll", "twice"]),
    ("no keyframe", "#! seed 3\n" + HDR + "# nothing\n", 3, ["keyframe"]),
    ("empty file", "", 1, ["header"]),
    ("fault window reversed", "#! fault 2 1 freeze\n" + HDR + "0,0,0,0,0,0,0\n", 1, ["START_S"]),
    ("fault kind unknown", HDR + "0,0,0,0,0,0,0\n#! fault 0 1 melt\n", 3, ["melt"]),
    ("fault missing argument", "#! fault 0 1 spikes\n" + HDR + "0,0,0,0,0,0,0\n", 1, ["spikes"]),
    ("fault extra argument", "#! fault 0 1 freeze 3\n" + HDR + "0,0,0,0,0,0,0\n", 1, ["freeze"]),
    ("fault malformed time", "#! fault 0 1s absent\n" + HDR + "0,0,0,0,0,0,0\n", 1, ["1s"]),
]
for i, (name, text, line, words) in enumerate(BAD):
    p = scenario("bad_%02d.csv" % i, text)
    mk = tmp("bad_%02d_markers.csv" % i)
    if os.path.exists(mk):
        os.remove(mk)
    rc, out, err = sim(ELF, "--scenario", p, "--markers", mk)
    where = "%s:%d:" % (p, line)
    ok = (rc == 3 and out == "" and err.count(where) == 1 and all(w in err for w in words)
          and not os.path.exists(mk))
    check("scenario refused: %s (line %d, exit 3)" % (name, line), ok,
          "rc=%d stdout=%r stderr=%r want %r and %s" % (rc, out[:80], err.strip(), where, words))

rc, out, err = sim(ELF, "--scenario", "/nonexistent/scn.csv")
check("missing scenario file: exit 3 naming the file", rc == 3 and "/nonexistent/scn.csv" in err and out == "",
      "rc=%d %r" % (rc, err))

# Accepted: columns in any order, comments, blank lines, CRLF, directives
# after the header, directive comments.
good = ("# leading comment\r\n#! noise none   # no noise\r\n\r\n"
        "az,ay,ax,yaw,pitch,roll,t\r\n0,0,0,0,0,30,0  # roll 30\r\n#! temp_c 20\r\n0,0,0,0,0,30,1\r\n")
p = scenario("good_order.csv", good)
tr = tmp("good_truth.csv")
rc, out, err = sim(ELF, "--scenario", p, "--seconds", 0.01, "--truth", tr)
T = read_csv(tr)
ok = rc == 0 and T and all(abs(float(r["roll"]) - 30) < 1e-9 and abs(float(r["fy"]) - 0.5) < 1e-9 for r in T)
check("columns in any order, comments, CRLF and late directives accepted", ok,
      "rc=%d err=%r first=%r" % (rc, err.strip(), T[0] if T else None))
p = scenario("good_hold.csv", HDR + "0.002,0,0,0,0,0,0\n0.004,10,0,0,0,0,0\n")
rc, out, err = sim(ELF, "--scenario", p, "--seconds", 0.006, "--truth", tr)
T = read_csv(tr)
at = lambda t: min(T, key=lambda r: abs(float(r["t"]) - t))  # noqa: E731
ok = (rc == 0 and float(at(0.001)["roll"]) == 0 and abs(float(at(0.003)["roll"]) - 5) < 1e-6
      and float(at(0.005)["roll"]) == 10 and abs(float(at(0.003)["wx"]) - 5000) < 1e-6
      and float(at(0.005)["wx"]) == 0)
check("keyframes interpolate linearly and hold outside (rate 10 deg / 2 ms inside, 0 outside)", ok,
      "roll %s %s %s wx %s" % (at(0.001)["roll"], at(0.003)["roll"], at(0.005)["roll"], at(0.003)["wx"]))
finish()
