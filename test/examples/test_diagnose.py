#!/usr/bin/python3
"""The Diagnose example against boards with one thing wrong each, in the
simulator (the UNO build of test_builds.py). Each line the example prints is
checked against what the scenario makes the part do; expected figures come
from the scenario and the datasheet, not from a run:
  - good: every check passes, "diagnosis: all good"; the rate 1 kHz within
    0.1 %; noise at the datasheet's densities over DLPF 1 (PS 6.1, 6.2:
    accel 400 ug/sqrt(Hz) x sqrt(184 pi / 2), gyro 0.005 deg/s/sqrt(Hz) x
    sqrt(188 pi / 2)) within 25 % (256 samples: about 4 sigma); gravity
    1000 mg within 2; the temperature the scenario sets;
  - no INT wire (fault no_int for the whole run): the INT line is a
    PROBLEM, the rate still measured (by polling);
  - INT wired to pin 3 (mpusim --int-pin 3): its pulses counted there and
    cfg.sensor.intPin = 3 named, not a problem, all good;
  - the part's clock 5 % slow (clock_ppm -50000): the rate -5.0 % and a
    PROBLEM (more than 2 % off);
  - AD0 high (mpusim --addr 0x69): found at 0x69, all good;
  - a clone (WHO_AM_I 0x70): named, the self-test skipped;
  - accel Z's self-test response 30 % above its trim: a PROBLEM naming
    accel Z and its change, +30 % within 0.5 %;
  - nothing on the bus (fault absent): the bus PROBLEM and nothing else;
  - the accelerometer reading 0.2 g high on Z (accel_bias_g): gravity
    1200 mg, a PROBLEM;
  - vibration along X (a 100 Hz triangle of +-0.05 g from 1.3 s on, while
    the board is measured at rest): 29 mg rms, more than 3 times the
    datasheet's noise, a PROBLEM;
  - a character sent at 3 s runs it all again.
"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, tmp, BUILD  # noqa: E402

ELF = os.path.join(BUILD, "examples", "uno", "Diagnose", "Diagnose.ino.elf")
NOISE_MG = 400e-6 * math.sqrt(184 * math.pi / 2) * 1000
NOISE_DPS = 0.005 * math.sqrt(188 * math.pi / 2)


def run(tag, directives, *opts, seconds="4", again=False, rows="0,0,0,0,0,0,0\n"):
    sc = tmp("diagnose_%s.csv" % tag)
    with open(sc, "w") as f:
        f.write("#! noise datasheet\n#! seed 4\n" + directives + "t,roll,pitch,yaw,ax,ay,az\n" + rows)
    args = ["--scenario", sc, "--seconds", seconds] + list(opts)
    if again:
        si = tmp("diagnose_%s_in.csv" % tag)
        with open(si, "w") as f:
            f.write("t,text\n3.0,x\n")
        args += ["--serial-in", si]
    rc, out, err = mpusim(ELF, *args)
    out = out.replace("\r\n", "\n")
    check("%s: ran" % tag, rc == 0 and "diagnosis:" in out, "rc=%d out=%r err=%r" % (rc, out[-300:], err[-200:]))
    # The lines by their label (first 13 columns); a continuation line (blank
    # label) joins the line before it.
    lines, last = {}, None
    for l in out.splitlines():
        key = l[:13].strip()
        if key and not l.startswith("diagnosis"):
            last = key
            lines[key] = l[13:]
        elif l.startswith("diagnosis"):
            lines["diagnosis"] = l.split(":", 1)[1].strip()
        elif last:
            lines[last] += " | " + l[13:]
    return lines, out


def rate(line):
    m = re.search(r"(\d+) samples in (\d+) us at 1 kHz: the part's clock ([+-]?\d+\.\d) %", line or "")
    return (int(m.group(1)), int(m.group(2)), float(m.group(3))) if m else None


# good
d, out = run("good", "#! temp_c 31.5\n", seconds="6", again=True)
check("good: bus at 0x68, genuine, self-test passed",
      "a device at 0x68 (AD0 low)" in d.get("bus", "") and "a genuine MPU-6050" in d.get("WHO_AM_I", "")
      and d.get("self-test", "").startswith("passed"), str(d))
check("good: 100 pulses in 100 ms, connected", d.get("INT wire", "").startswith("100 data-ready pulses")
      and "connected" in d.get("INT wire", ""), d.get("INT wire"))
r = rate(d.get("sample rate"))
check("good: about 1000 samples a second, the clock within 0.1 %",
      r and abs(r[0] * 1e6 / r[1] - 1000) <= 1 and abs(r[2]) <= 0.1, d.get("sample rate"))
m = re.search(r"noise accel (\d+\.\d) mg, gyro (\d+\.\d+) deg/s rms", d.get("at rest", ""))
check("good: noise as the datasheet's densities give (accel %.1f mg, gyro %.3f deg/s) within 25 %%"
      % (NOISE_MG, NOISE_DPS), m and abs(float(m.group(1)) / NOISE_MG - 1) <= 0.25
      and abs(float(m.group(2)) / NOISE_DPS - 1) <= 0.25, d.get("at rest"))
m = re.search(r"gravity (\d+) mg", d.get("at rest", ""))
check("good: gravity 1000 mg within 2", m and abs(int(m.group(1)) - 1000) <= 2, d.get("at rest"))
check("good: the temperature the scenario sets (31.5 degC)", d.get("temperature", "").strip() == "31.5 degC",
      d.get("temperature"))
check("good: all good", d.get("diagnosis") == "all good", d.get("diagnosis"))
check("good: a character runs it again", out.count("MPU-6050 diagnosis") == 2 and out.count("all good") == 2,
      "%d runs" % out.count("MPU-6050 diagnosis"))

# no INT wire
d, out = run("no_int", "#! fault 0 100 no_int\n")
check("no INT wire: the INT line is a PROBLEM naming intPin = 0", "no pulse on pin 2 or 3" in d.get("INT wire", "")
      and "intPin = 0" in d.get("INT wire", "")
      and "PROBLEM" in d.get("INT wire", ""), d.get("INT wire"))
r = rate(d.get("sample rate"))
check("no INT wire: the rate still measured by polling, within 0.1 %", r and abs(r[2]) <= 0.1,
      d.get("sample rate"))
check("no INT wire: 1 problem", d.get("diagnosis") == "1 problem(s)", d.get("diagnosis"))

# INT wired to pin 3: named, with what to set, and not a problem
d, out = run("pin3", "", "--int-pin", "3")
m = re.match(r"(\d+) data-ready pulses in 100 ms on pin 3, none on pin 2", d.get("INT wire", ""))
check("INT on pin 3: its pulses counted (100 in 100 ms, +-3: millis() steps by 1 or 2 ms) and the setting named",
      m and abs(int(m.group(1)) - 100) <= 3 and "cfg.sensor.intPin = 3" in d.get("INT wire", "")
      and "PROBLEM" not in d.get("INT wire", ""), d.get("INT wire"))
r = rate(d.get("sample rate"))
check("INT on pin 3: the rate measured by polling, within 0.1 %", r and abs(r[2]) <= 0.1, d.get("sample rate"))
check("INT on pin 3: all good", d.get("diagnosis") == "all good", d.get("diagnosis"))

# the part's clock 5 % slow
d, out = run("slow", "#! clock_ppm -50000\n")
r = rate(d.get("sample rate"))
check("clock 5 % slow: -5.0 % and a PROBLEM", r and r[2] == -5.0 and "PROBLEM" in d.get("sample rate", ""),
      d.get("sample rate"))
check("clock 5 % slow: 95 pulses in 100 ms", d.get("INT wire", "").startswith("95 data-ready"), d.get("INT wire"))

# AD0 high
d, out = run("ad0_high", "", "--addr", "0x69")
check("AD0 high: found at 0x69, all good", "a device at 0x69 (AD0 high)" in d.get("bus", "")
      and d.get("diagnosis") == "all good", str(d))

# a clone
d, out = run("clone", "#! whoami 0x70\n")
check("clone 0x70: named, the self-test skipped", "0x70: an MPU-6500 or a clone" in d.get("WHO_AM_I", "")
      and d.get("self-test", "").startswith("skipped"), str(d))

# a bad accelerometer Z
d, out = run("bad_z", "#! self_test_error_pct 0 0 30 0 0 0\n")
m = re.search(r"accel Z (\d+\.\d) % off its trim; PROBLEM", d.get("self-test", ""))
check("accel Z 30 % strong: a PROBLEM naming accel Z at +30 % (within 0.5)", m and
      abs(float(m.group(1)) - 30.0) <= 0.5 and "accel X" not in d.get("self-test", ""), d.get("self-test"))

# nothing on the bus
d, out = run("absent", "#! fault 0 100 absent\n")
check("absent: the bus PROBLEM and nothing else", "PROBLEM: nothing answers at 0x68 or 0x69" in d.get("bus", "")
      and "WHO_AM_I" not in d and d.get("diagnosis") == "1 problem(s)", str(d))

# the accelerometer 0.2 g high on Z
d, out = run("gravity", "#! accel_bias_g 0 0 0.2\n")
m = re.search(r"gravity (\d+) mg", d.get("at rest", ""))
check("accel Z 0.2 g high: gravity 1200 mg and a PROBLEM", m and abs(int(m.group(1)) - 1200) <= 2
      and "PROBLEM: gravity reads more than 10 %" in d.get("at rest", ""), d.get("at rest"))

# vibration: +-0.05 g along X, a 100 Hz triangle, from 1.3 s to 4 s
rows = "0,0,0,0,0,0,0\n1.3,0,0,0,0,0,0\n" + "".join(
    "%.4f,0,0,0,%g,0,0\n" % (1.3 + 0.005 * (k + 1), 0.05 if k % 2 == 0 else -0.05) for k in range(540))
d, out = run("vibration", "", rows=rows)
m = re.search(r"noise accel (\d+\.\d) mg", d.get("at rest", ""))
check("vibration: accel noise about 0.05 / sqrt(3) g = 29 mg rms and a PROBLEM",
      m and 20 <= float(m.group(1)) <= 40 and "PROBLEM: more than 3 times" in d.get("at rest", ""),
      d.get("at rest"))
finish()
