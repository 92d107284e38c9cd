#!/usr/bin/python3
"""At-rest calibration recovers the scenario's biases within the noise of the mean.

Scenario: still and flat, datasheet noise, accel bias (0.02, -0.03, 0.05) g,
gyro bias (1.2, -0.7, 0.4) deg/s. Expected offsets in counts: bias * 16384
LSB/g and bias * 131 LSB/(deg/s). Tolerance: 4 standard deviations of a
256-sample mean of white noise at the product specification's densities
(accel 400 ug/sqrt(Hz), gyro 0.005 deg/s/sqrt(Hz)) over the DLPF 1 noise
bandwidth (184 / 188 Hz * pi / 2), plus 1 count of rounding. Corrected means
(64 samples) must sit at (0, 0, 1 g) and (0, 0, 0); a range change makes the
correction refuse with CalibrationMismatch; calibrate(0) is BadArgument.
calibrate(Auto) finds the axis that is up and takes the offsets against it
(flat, on its side, upside down, nose up; 5 deg of tilt is within the
tolerance and taken as flat), or none on a tilted board (10 and 20 deg);
calibrate(None) is BadArgument. A board turned during calibrate() gets
Moved (100 and 6 deg/s), one turning slower than the 5 deg/s limit (4)
does not; with the limit set to 7 deg/s a 6 deg/s turn passes, and with 0
(no test) a 100 deg/s one.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, tmp, kv_lines  # noqa: E402

AB = (0.02, -0.03, 0.05)
GB = (1.2, -0.7, 0.4)
sc = tmp("drv_calib.csv")
with open(sc, "w") as f:
    f.write("#! noise datasheet\n#! seed 7\n#! accel_bias_g %g %g %g\n#! gyro_bias_dps %g %g %g\n"
            "t,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n" % (AB + GB))
rc, out, err = mpusim("drv_calib.elf", "--scenario", sc, "--seconds", "10")
check("calib_ran", rc == 0 and "done=1" in out, "rc=%d out=%r err=%r" % (rc, out[-300:], err[-300:]))
d = {}
for line in kv_lines(out):
    d.update(line)

sig_a = 400e-6 * math.sqrt(184 * math.pi / 2) * 16384      # counts rms per sample
sig_g = 0.005 * math.sqrt(188 * math.pi / 2) * 131
tol_a256 = 4 * sig_a / math.sqrt(256) + 1
tol_g256 = 4 * sig_g / math.sqrt(256) + 1
tol_a64 = 4 * sig_a / math.sqrt(64) + 1
tol_g64 = 4 * sig_g / math.sqrt(64) + 1

check("calib_status", d.get("cal") == "Ok" and d.get("n") == "256", "cal=%s n=%s" % (d.get("cal"), d.get("n")))
for i, b in enumerate(AB):
    want = b * 16384
    got = int(d.get("ao%d" % i, 99999))
    check("calib_accel_offset_%s" % "xyz"[i], abs(got - want) <= tol_a256,
          "offset %d counts, bias %.2f counts, tolerance %.1f" % (got, want, tol_a256))
for i, b in enumerate(GB):
    want = b * 131
    got = int(d.get("gb%d" % i, 99999))
    check("calib_gyro_bias_%s" % "xyz"[i], abs(got - want) <= tol_g256,
          "bias %d counts, scenario %.2f counts, tolerance %.1f" % (got, want, tol_g256))

check("calib_corrected_status", d.get("corr") == "Ok", "corr=%s" % d.get("corr"))
for k, want, tol in (("cax", 0, tol_a64), ("cay", 0, tol_a64), ("caz", 16384, tol_a64),
                     ("cgx", 0, tol_g64), ("cgy", 0, tol_g64), ("cgz", 0, tol_g64)):
    got = int(d.get(k, 99999))
    check("calib_corrected_%s" % k, abs(got - want) <= tol + tol_a256 * (k[1] == "a"),
          "%s mean %d, expected %d within %.1f" % (k, got, want, tol))
# The raw path keeps the bias: raw Z mean is 1 g + 0.05 g.
got = int(d.get("raz", 0))
check("calib_raw_keeps_bias", abs(got - 1.05 * 16384) <= tol_a64, "raw az mean %d, expected %.0f" % (got, 1.05 * 16384))
check("calib_none_is_raw", d.get("none") == "Ok" and abs(int(d.get("naz", 0)) - 1.05 * 16384) <= 5 * sig_a,
      "samples=0 calibration: %s az=%s (raw expected ~%.0f)" % (d.get("none"), d.get("naz"), 1.05 * 16384))
check("calib_mismatch_refused", d.get("mismatch") == "CalibrationMismatch" and d.get("back") == "Ok",
      "mismatch=%s back=%s" % (d.get("mismatch"), d.get("back")))
check("calib_zero_samples_refused", d.get("zero") == "BadArgument", "zero=%s" % d.get("zero"))
check("calib_up_none_refused", d.get("noneaxis") == "BadArgument", "noneaxis=%s" % d.get("noneaxis"))

# calibrate(Auto): the axis the reading points along, within 125 mg of 1 g
# on it and of 0 on the others, and the offsets against it; none (offsets
# 0) on a tilted board. MpuAxis numbers: XPlus 0, XMinus 1, YPlus 2,
# YMinus 3, ZPlus 4, ZMinus 5, None 7. The flat run above: ZPlus, the same
# offsets as calibrate(ZPlus).
AXES = {"XPlus": 0, "XMinus": 1, "YPlus": 2, "YMinus": 3, "ZPlus": 4, "ZMinus": 5, "None": 7}


def auto_case(name, d, axis, want_g):
    """want_g: the offsets expected, in g (0 for none taken)."""
    check("calib_auto_%s_axis" % name, d.get("auto") == "Ok" and d.get("up") == str(AXES[axis]),
          "auto=%s up=%s, want %s (%d)" % (d.get("auto"), d.get("up"), axis, AXES[axis]))
    for i, w in enumerate(want_g):
        got = int(d.get("uo%d" % i, 99999))
        check("calib_auto_%s_offset_%s" % (name, "xyz"[i]), abs(got - w * 16384) <= tol_a256,
              "offset %d counts, want %.1f within %.1f" % (got, w * 16384, tol_a256))
    got = int(d.get("ug2", 99999))
    check("calib_auto_%s_gyro_bias_z" % name, abs(got - GB[2] * 131) <= tol_g256,
          "bias %d counts, scenario %.2f counts" % (got, GB[2] * 131))
    # +-16 g: 2048 counts per g, the noise in counts 8 times smaller.
    check("calib_auto16_%s_axis" % name, d.get("auto16") == "Ok" and d.get("up16") == str(AXES[axis]),
          "auto16=%s up16=%s, want %s" % (d.get("auto16"), d.get("up16"), axis))
    tol16 = 4 * sig_a / 8 / math.sqrt(256) + 1
    got16 = [int(d.get("vo%d" % i, 99999)) for i in range(3)]
    check("calib_auto16_%s_offsets" % name, all(abs(g - w * 2048) <= tol16 for g, w in zip(got16, want_g)),
          "offsets %s counts, want %s within %.1f" % (got16, [round(w * 2048, 1) for w in want_g], tol16))


auto_case("flat", d, "ZPlus", AB)
# Other poses, each a run of its own: (roll, pitch) -> the up axis, and the
# offsets: the bias, or (within the tolerance: 5 deg is 87 mg) the mean
# minus 1 g on Z, or 0 (tilted: 10 deg is 174 mg off Z, 20 deg 342 mg).
def pose_run(name, roll, pitch):
    sc = tmp("drv_calib_%s.csv" % name)
    with open(sc, "w") as f:
        f.write("#! noise datasheet\n#! seed 7\n#! accel_bias_g %g %g %g\n#! gyro_bias_dps %g %g %g\n"
                "t,roll,pitch,yaw,ax,ay,az\n0,%g,%g,0,0,0,0\n" % (AB + GB + (roll, pitch)))
    rc, out, err = mpusim("drv_calib.elf", "--scenario", sc, "--seconds", "10")
    check("calib_auto_%s_ran" % name, rc == 0 and "done=1" in out, "rc=%d err=%r" % (rc, err[-300:]))
    r = {}
    for line in kv_lines(out):
        r.update(line)
    return r


def force(roll, pitch):
    """Specific force of a still sensor (g): (-sin p, sin r cos p, cos r cos p) + the bias."""
    r, p = math.radians(roll), math.radians(pitch)
    return [-math.sin(p) + AB[0], math.sin(r) * math.cos(p) + AB[1], math.cos(r) * math.cos(p) + AB[2]]


auto_case("side", pose_run("side", -90, 0), "YMinus", AB)
auto_case("upside_down", pose_run("upside_down", 180, 0), "ZMinus", AB)
auto_case("nose_up", pose_run("nose_up", 0, 90), "XMinus", AB)
f5 = force(5, 0)
auto_case("tilt_5deg", pose_run("tilt5", 5, 0), "ZPlus", [f5[0], f5[1], f5[2] - 1])
auto_case("tilt_10deg", pose_run("tilt10", 10, 0), "None", [0, 0, 0])
auto_case("tilt_20deg_pitch", pose_run("tilt20", 0, 20), "None", [0, 0, 0])

# Turned during a calibration, from t0 to t0 + 0.2 s at deg_per_s about X,
# with noise off so the 5 deg/s limit is sharp. Early (t0 = 0.2 s): the
# run's first calibrate(), 256 samples at 1 kHz after begin()'s 130 ms, is
# the one that turns; late (t0 = 2.0 s): only the last one, 2000 samples at
# +-2000 deg/s, the calibrations before it still.
def turn_run(name, deg_per_s, t0):
    sc = tmp("drv_calib_%s.csv" % name)
    roll = deg_per_s * 0.2
    with open(sc, "w") as f:
        f.write("#! noise none\n#! accel_bias_g %g %g %g\n#! gyro_bias_dps %g %g %g\n"
                "t,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n%g,0,0,0,0,0,0\n%g,%g,0,0,0,0,0\n"
                % (AB + GB + (t0, t0 + 0.2, roll)))
        if t0 > 1:
            # Late runs: the same turn again at 4.0 s (the 7 deg/s limit's
            # calibration), and one at 100 deg/s at 6.0 s (the one with no test).
            f.write("4.0,%g,0,0,0,0,0\n4.2,%g,0,0,0,0,0\n6.0,%g,0,0,0,0,0\n6.2,%g,0,0,0,0,0\n"
                    % (roll, 2 * roll, 2 * roll, 2 * roll + 20))
    rc, out, err = mpusim("drv_calib.elf", "--scenario", sc, "--seconds", "10")
    r = {}
    for line in kv_lines(out):
        r.update(line)
    still_before = t0 < 1 or (r.get("cal") == "Ok" and r.get("auto16") == "Ok")
    check("calib_%s_ran" % name, rc == 0 and "done=1" in out and still_before,
          "rc=%d cal=%s auto16=%s err=%r" % (rc, r.get("cal"), r.get("auto16"), err[-300:]))
    return r


m = turn_run("moved", 100, 0.2)
check("calib_turned_100dps_is_Moved", m.get("cal") == "Moved", "cal=%s" % m.get("cal"))
check("calib_moved_keeps_nothing", m.get("n") == "0" and m.get("none") == "Ok" and m.get("corr") == "Ok",
      "after Moved: n=%s (out untouched: 0), corrected reads %s" % (m.get("n"), m.get("corr")))
q = turn_run("slow_turn", 4, 0.2)
check("calib_turned_4dps_is_still", q.get("cal") == "Ok", "cal=%s" % q.get("cal"))
q = turn_run("turn_6dps", 6, 0.2)
check("calib_turned_6dps_is_Moved", q.get("cal") == "Moved", "cal=%s" % q.get("cal"))
# Late: 6 deg/s is Moved and leaves the calibration, calibrationUp() and
# out as they were; 4 deg/s is still and replaces them.
q = turn_run("late_6dps", 6, 2.0)
check("calib_2000dps_turned_6dps_is_Moved_and_keeps_all", q.get("late") == "Moved" and q.get("same") == "1",
      "late=%s same=%s" % (q.get("late"), q.get("same")))
check("calib_still_limit_7dps_takes_a_6dps_turn", q.get("late7") == "Ok", "late7=%s" % q.get("late7"))
check("calib_still_limit_0_takes_a_100dps_turn", q.get("late0") == "Ok", "late0=%s" % q.get("late0"))
q = turn_run("late_4dps", 4, 2.0)
check("calib_2000dps_turned_4dps_is_still_and_replaces", q.get("late") == "Ok" and q.get("same") == "0",
      "late=%s same=%s" % (q.get("late"), q.get("same")))
finish()
