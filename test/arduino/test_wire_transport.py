#!/usr/bin/python3
"""MPU6050Wire (src/mpu6050gravity/wire_transport.h) in the simulator:
argument checks, fault paths and units.

wire_faults.ino (test/arduino/sketches) tries each refusal in turn, then
brings the part up at +-4 g, +-500 deg/s, DLPF 0, divider 7 on wire_tilt.csv
(pitch -30 deg, 20 deg/s about the vertical, 30 degC). Expected values:
  - refusals: NotReady before Wire.begin() and before begin(), BadArgument
    for address 0x50, DLPF 7 (begin and setDlpf, the setting kept), 33 bytes
    (Wire's buffer is 32) and a null buffer; NoAck at 0x69 with the short
    read recorded (0x10 + 0 bytes); InterruptsOff with interrupts disabled;
  - registers as configured (RM 4.2-4.5, 4.28): ACCEL_CONFIG 0x08,
    GYRO_CONFIG 0x08, SMPLRT_DIV 7, PWR_MGMT_1 0x01 (awake, PLL X gyro);
    period 125 us x 8 = 1000 us (RM 4.2, DLPF 0: 8 kHz);
  - counts from the scenario: specific force R^T g, body rates by the
    Euler-rate kinematics of sim/README.md, temperature (T - 36.53) x 340;
    units from the datasheet scale factors;
  - readSampleIfReady() for 50 ms at 1 kHz on a 400 kHz bus (the sketch
    sets it; mpusim times the bus): on the same motion with the datasheet's
    noise (wire_tilt_noisy.csv), 50 samples (+-1), NoData between them, and
    no sample twice (all seven words equal),
    although polling back to back puts a sample inside about one poll in
    four's address bytes, where its flag comes before its data;
  - selfTest() over Wire: passed, each axis's trim as the register map's
    formula gives it for wire_tilt.csv's codes (RM 4.1), no change from it
    (the part turns at a constant rate: the same in every phase), and the
    sketch's registers back afterwards (+-4 g, +-500 deg/s, divider 7,
    DLPF 0).
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, kv_lines, BUILD  # noqa: E402
from selftest_ref import factory_trim  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
elf = os.path.join(BUILD, "arduino-sketches", "wire_faults", "wire_faults.ino.elf")
if not check("wire_faults_built", os.path.isfile(elf), "no %s (make test builds it)" % elf):
    finish()
rc, out, err = mpusim(elf, "--scenario", os.path.join(HERE, "wire_tilt.csv"), "--seconds", "2")
check("wire_faults_ran", rc == 0 and "done" in out, "rc=%d out=%r err=%r" % (rc, out[-300:], err[-300:]))
steps = {}
for line in out.splitlines():
    if " st=" in line:
        steps[line.split(" ", 1)[0]] = dict(kv_lines(line)[0])


def st(name, want, **more):
    d = steps.get(name, {})
    ok = d.get("st") == want and all(d.get(k) == v for k, v in more.items())
    check("wire_" + name, ok, "line %r, want st=%s %s" % (d, want, more))


st("no_wire_begin", "NotReady")
st("read_before_begin", "NotReady")
st("bad_address", "BadArgument")
st("bad_dlpf", "BadArgument")
st("absent_0x69", "NoAck", wire_error=str(0x10))
st("interrupts_off", "InterruptsOff")
st("begin", "Ok", who="0x68", period_us="1000")
st("set_dlpf_7", "BadArgument", dlpf="0")
st("read_33", "BadArgument")
st("read_null", "BadArgument")
st("config_regs", "Ok", accel_config="0x8", gyro_config="0x8", smplrt_div="7", config="0",
   pwr_mgmt_1="0x1")
st("self_test", "Ok", passed="1", failed="0", moved="0", accel_config="0x8", gyro_config="0x8", smplrt_div="7",
   config="0")


d = steps.get("self_test", {})
try:
    trims = [int(x) for x in d.get("trim", "").split(",")]
    changes = [int(x) for x in d.get("change", "").split(",")]
except ValueError:
    trims, changes = [], []
want = [factory_trim(i, c) for i, c in enumerate((3, 9, 27, 7, 30, 1))]
check("wire_self_test_trims", len(trims) == 6 and all(abs(a - b) <= 0.5 for a, b in zip(trims, want)),
      "trims %r, want %r" % (trims, ["%.1f" % w for w in want]))
check("wire_self_test_no_change", len(changes) == 6 and all(abs(c) <= 1 for c in changes),
      "changes %r (0.1 %%), want 0 +-1 (rounding) on a noise-free part" % changes)


def rnd(x):
    return int(math.floor(abs(x) + 0.5)) * (1 if x >= 0 else -1)


LSB_G, LSB_DPS = 8192, 65.5            # +-4 g, +-500 deg/s (PS 6.1, 6.2)
pitch = math.radians(-30)
yawdot = 20.0
want = {"ax": rnd(-math.sin(pitch) * LSB_G), "ay": 0, "az": rnd(math.cos(pitch) * LSB_G),
        "t": rnd((30 - 36.53) * 340),
        # p = rolldot - yawdot sin(pitch); q = 0 (roll 0); r = yawdot cos(roll) cos(pitch)
        "gx": rnd(-yawdot * math.sin(pitch) * LSB_DPS), "gy": 0, "gz": rnd(yawdot * math.cos(pitch) * LSB_DPS)}
s = steps.get("sample", {})
try:
    got = {k: int(s[k]) for k in want}
except (KeyError, ValueError):
    got = None
check("wire_sample_counts", s.get("st") == "Ok" and got == want, "sample %r, want counts %r" % (s, want))
if got:
    units = {"ax_mg": rnd(got["ax"] * 1000 / LSB_G), "ay_mg": rnd(got["ay"] * 1000 / LSB_G),
             "az_mg": rnd(got["az"] * 1000 / LSB_G),
             "gx_cdps": rnd(got["gx"] * 100 / LSB_DPS), "gy_cdps": 0, "gz_cdps": rnd(got["gz"] * 100 / LSB_DPS),
             "temp_cdegC": rnd((got["t"] / 340 + 36.53) * 100)}
    gotu = {k: int(s.get(k, "nan")) if s.get(k, "").lstrip("-").isdigit() else None for k in units}
    check("wire_sample_units", gotu == units, "units %r, want %r" % (gotu, units))
    check("wire_sample_physics", abs(gotu["ax_mg"] - 500) <= 1 and abs(gotu["az_mg"] - 866) <= 1
          and abs(gotu["gx_cdps"] - 1000) <= 1 and abs(gotu["gz_cdps"] - 1732) <= 1 and gotu["temp_cdegC"] == 3000,
          "units %r: want 500/866 mg, 1000/1732 cdeg/s, 3000 cdegC" % gotu)
poll = [d for d in kv_lines(out) if "got" in d]
# Noise-free, every sample equals the one before: each is read twice (the
# re-read rule above), 0.41 + 0.36 ms of a 400 kHz bus, so the rate is
# checked on the noisy run below. Here: each found sample and its re-read
# end within a period, so the next poll finds at worst the sample after
# the next one, at least one sample per 2 ms: 25..51 in 50 ms.
check("wire_poll_finds", poll and 25 <= int(poll[0]["got"]) <= 51,
      "poll %r: want samples found in 50 ms at 1 kHz" % poll)
check("wire_poll_no_error", "poll_error" not in out, "errors while polling: %r" % out[-200:])

rc, out, err = mpusim(elf, "--scenario", os.path.join(HERE, "wire_tilt_noisy.csv"), "--seconds", "2")
poll = [d for d in kv_lines(out) if "got" in d]
check("wire_poll_noisy_ran", rc == 0 and "done" in out and poll, "rc=%d out=%r err=%r" % (rc, out[-300:], err[-300:]))
check("wire_poll_rate", poll and abs(int(poll[0]["got"]) - 50) <= 1 and int(poll[0]["nodata"]) > 0,
      "poll %r: want about 50 samples in 50 ms at 1 kHz, and NoData between them" % poll)
check("wire_poll_no_sample_twice", poll and abs(int(poll[0]["got"]) - 50) <= 1 and poll[0].get("repeats") == "0",
      "poll %r: want about 50 samples in 50 ms, none equal to the one before" % poll)
finish()
