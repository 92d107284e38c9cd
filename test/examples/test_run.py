#!/usr/bin/python3
"""The examples' UNO builds run in build/mpusim; what they print is checked
against physics, the datasheet scale factors and the scenarios' truth.

Scenarios (test/examples/*.csv) say what the virtual part does; expected
values are computed here from the scenario (angles, biases, Euler-rate
kinematics, integrated truth), never copied from a run.
"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, read_csv, tmp, ROOT, BUILD  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
G = 9.80665                  # m/s^2 per g
LSB_G = 16384                # +-2 g (PS 6.2)
LSB_DPS = 131                # +-250 deg/s (PS 6.1)


def elf(name):
    return os.path.join(BUILD, "examples", "uno", name, name + ".ino.elf")


def scen(name):
    return os.path.join(HERE, name)


def sim(name, scenario, seconds, *opts):
    args = list(opts) + ["--seconds", seconds]
    if scenario:
        args = ["--scenario", scen(scenario)] + args
    rc, out, err = mpusim(elf(name), *args)
    check("%s_%s_ran" % (name, scenario or "default"), rc == 0, "mpusim rc=%d stderr=%r" % (rc, err[-300:]))
    # The time limit may cut the last line: keep complete lines only.
    out = out[:out.rfind("\n") + 1]
    check("%s_%s_line_ends" % (name, scenario or "default"), name != "GravityCompensated" or "\r" not in out,
          "CSV output with carriage returns: rows and header must end in \\n alone")
    return out.replace("\r\n", "\n")


def kv(line, sep="="):
    d = {}
    for tok in line.split():
        if sep in tok:
            k, v = tok.split(sep, 1)
            d[k] = v
    return d


def near(a, b, tol):
    return abs(a - b) <= tol


def rnd(x):
    """Round half away from zero, as the driver does."""
    return int(math.floor(abs(x) + 0.5)) * (1 if x >= 0 else -1)


def deg(s):
    return float(s)


# ---- ReadAngles: roll 30 deg ---------------------------------------------
out = sim("ReadAngles", "roll30.csv", "5")
lines = [kv(l) for l in out.splitlines() if l.startswith("roll_deg=")]
check("ReadAngles_ready", "MPU6050Gravity ready" in out, "output %r" % out[:200])
# 10 Hz from the end of begin() (reset 100 ms + wake 30 ms + 512 calibration
# samples: 0.5 s at 1 kHz, 1 s at 500 Hz) to 5 s: 36..44 lines.
check("ReadAngles_rate_10Hz", 36 <= len(lines) <= 44, "%d lines in 5 s, want 36..44 (10 Hz after a 0.6..1.2 s start-up)" % len(lines))
fmt = re.compile(r"^-?\d+\.\d\d$")
bad = [l for l in lines if not all(fmt.match(l.get(k, "")) for k in ("roll_deg", "pitch_deg", "yaw_deg"))]
check("ReadAngles_format", lines and not bad, "lines not 'roll_deg=D.DD pitch_deg=D.DD yaw_deg=D.DD': %r" % bad[:2])
if len(lines) > 8:
    first = lines[0]
    check("ReadAngles_flat_at_start", near(deg(first["roll_deg"]), 0, 0.5),
          "first line %r: the part is flat until 2 s" % first)
    for i, l in enumerate(lines[-5:]):
        check("ReadAngles_roll30_%d" % i,
              near(deg(l["roll_deg"]), 30.0, 0.5) and near(deg(l["pitch_deg"]), 0, 0.5) and near(deg(l["yaw_deg"]), 0, 0.5),
              "line %r: want roll 30 +-0.5, pitch and yaw 0 +-0.5 deg" % l)

check("ReadAngles_flat_start_no_note", "note: tilted" not in out, "a flat start printed the tilt note")

# Tilted at start: no accelerometer offset is taken (calibrationUp() None),
# the example says so, and the angles are the pose's (taking the tilt as an
# offset read 0 here).
out = sim("ReadAngles", "tilted_start.csv", "4")
lines = [kv(l) for l in out.splitlines() if l.startswith("roll_deg=")]
check("ReadAngles_tilted_start_note", "note: tilted at start, accelerometer offset not calibrated" in out,
      "output %r" % out[:300])
check("ReadAngles_tilted_start_angles", len(lines) > 10 and all(
      near(deg(l["roll_deg"]), 30.0, 0.5) and near(deg(l["pitch_deg"]), 0, 0.5) for l in lines[-10:]),
      "last lines %r: want roll 30 +-0.5, pitch 0 +-0.5 deg" % lines[-3:])

# Turned during the calibration: Moved, named with the hint; the retry
# (once a second) calibrates still, and the angles are right (a calibration
# that kept the turn's 67 deg/s as gyro bias would not be).
out = sim("ReadAngles", "moved_start.csv", "5")
lines = [kv(l) for l in out.splitlines() if l.startswith("roll_deg=")]
check("ReadAngles_moved_named", "begin failed: Moved" in out and "keep it still" in out, "output %r" % out[:300])
check("ReadAngles_moved_then_ready", out.count("begin failed: Moved") == 1 and "MPU6050Gravity ready" in out,
      "output %r" % out[:400])
check("ReadAngles_moved_angles", len(lines) > 10 and all(
      near(deg(l["roll_deg"]), 20.0, 0.5) and near(deg(l["pitch_deg"]), 0, 0.5) for l in lines[-10:]),
      "last lines %r: want roll 20 +-0.5, pitch 0 +-0.5 deg" % lines[-3:])

# A clone ID: the failure is named with the ID and the macro that accepts it,
# and begin() is retried (about once a second).
out = sim("ReadAngles", "clone98.csv", "2.5")
check("ReadAngles_badwhoami_named", "begin failed: BadWhoAmI" in out and "WHO_AM_I read 0x98" in out,
      "output %r" % out[:300])
check("ReadAngles_badwhoami_hint", "MPU6050_ACCEPT_ID_0x98" in out, "no MPU6050_ACCEPT_ID_0x98 hint in %r" % out[:300])
check("ReadAngles_retries", out.count("begin failed:") >= 2, "%d attempts in 2.5 s, want >= 2" % out.count("begin failed:"))
check("ReadAngles_no_angles_on_failure", "roll_deg=" not in out, "angles printed although begin() failed")
# Nothing at 0x68 (the part strapped to 0x69): NoAck and the wiring hint.
out = sim("ReadAngles", None, "1.5", "--addr", "0x69")
check("ReadAngles_noack_named", "begin failed: NoAck" in out and "wiring" in out and "0x69" in out,
      "output %r" % out[:300])

# ---- GravityCompensated: the output contract -------------------------------
HEADER = ("t_ms,roll,pitch,yaw,alpha,beta,mu,x_sum,y_sum,z_sum,lin_x,lin_y,lin_z,"
          "vel_x,vel_y,vel_z,pos_x,pos_y,pos_z,flags")
MG_BAD = 0x0001 | 0x0008 | 0x0020 | 0x0040 | 0x0080 | 0x0200   # pipeline.h
out = sim("GravityCompensated", "tilt_still.csv", "5")
text = out.splitlines()
hdr = [l for l in text if l.startswith("t_ms,")]
check("GravityCompensated_header", len(hdr) == 1 and hdr[0].startswith(HEADER),
      "header lines %r, want one starting %r" % (hdr, HEADER))
cols = hdr[0].split(",") if hdr else []
rows = []
badrows = []
for l in text[text.index(hdr[0]) + 1:] if hdr else []:
    if l.startswith("#"):
        continue
    f = l.split(",")
    if len(f) != len(cols) or not all(re.match(r"^-?\d+$", x) for x in f):
        badrows.append(l)
    else:
        rows.append(dict(zip(cols, map(int, f))))
# The last line may be cut by the end of the simulation.
check("GravityCompensated_rows_wellformed", len(badrows) <= 1 and (not badrows or text[-1] == badrows[0]),
      "%d malformed rows, e.g. %r" % (len(badrows), badrows[:2]))
per = re.search(r"^# sample_period_us=(\d+)$", out, re.M)
period = int(per.group(1)) if per else 0
# RM 4.2: 1 kHz / (1 + SMPLRT_DIV) with DLPF 1..6, 8 kHz / (1 + div) with 0.
check("GravityCompensated_period", period in [1000 * (1 + d) for d in range(256)] + [125 * (1 + d) for d in range(256)],
      "comment '# sample_period_us=N' %r: N must be 125 or 1000 times (1 + divider)" % (per and per.group(0)))
period = period or 1000
# The contract: at least 50 rows a second; the sketch prints one per 20 ms
# of samples (20000 / period samples).
every = max(1, 20000 // period)
step = every * period // 1000
# Rows from the end of start-up (at most 1.2 s) to 5 s.
want_rows = int(3.8e6 / (every * period))
check("GravityCompensated_row_count", len(rows) >= want_rows and want_rows >= 190,
      "%d rows in 5 s, want >= %d (one per %d samples of %d us)" % (len(rows), want_rows, every, period))
steps = sorted(set(b["t_ms"] - a["t_ms"] for a, b in zip(rows, rows[1:])))
check("GravityCompensated_every_20_ms", steps == [step] and all(r["samples"] % every == 0 for r in rows),
      "t_ms steps %s (want only %d ms: %d samples of %d us)" % (steps[:5], step, every, period))
check("GravityCompensated_no_errors", rows and rows[-1]["errors"] == 0, "errors column %r" % (rows[-1:] and rows[-1]["errors"]))
if rows:
    print("# GravityCompensated: %d samples processed, %d dropped" % (rows[-1]["samples"], rows[-1]["dropped"]))
    # The sketch never blocks on Serial, so at the default rate loop() keeps up.
    check("GravityCompensated_no_sample_missed", rows[-1]["dropped"] == 0,
          "%d samples dropped: loop() missed them (printing blocked, or update() too slow)" % rows[-1]["dropped"])
    drops = [r["dropped"] for r in rows]
    check("GravityCompensated_dropped_counted", drops == sorted(drops) and all(
        (r["flags"] & 0x100) != 0 for a, r in zip(rows, rows[1:]) if r["dropped"] > a["dropped"]),
        "dropped must only grow, and every row after a loss must carry MG_DROPPED")
# Held at roll 20, pitch -15 from 3 s: the last 20 rows (0.4 s at 1 kHz).
tail = rows[-20:]
for k, r in enumerate(tail):
    n = "GravityCompensated_tilted_%d" % k
    check(n + "_angles", near(r["roll"], 2000, 60) and near(r["pitch"], -1500, 60) and near(r["yaw"], 0, 60),
          "row %r: want roll 2000, pitch -1500, yaw 0 cdeg (+-60)" % r)
    check(n + "_alpha_beta", r["alpha"] == r["roll"] and r["beta"] == -r["pitch"] and r["mu"] == 0,
          "row %r: alpha = roll, beta = -pitch, mu = 0 (pipeline.h)" % r)
    # At rest the gravity-free acceleration is 0 and the levelled reading is
    # gravity: z_sum 1 g, whatever the tilt. Noise: 400 ug/sqrt(Hz) over
    # 94 Hz x pi/2 = 4.9 mg rms; allow 6 sigma.
    check(n + "_lin_zero", all(abs(r[c]) <= 30 for c in ("lin_x", "lin_y", "lin_z")),
          "row lin=(%d,%d,%d) mg, want |lin| <= 30 at rest" % (r["lin_x"], r["lin_y"], r["lin_z"]))
    check(n + "_z_sum_1g", near(r["z_sum"], 1000, 30), "z_sum=%d mg, want 1000 +-30" % r["z_sum"])
    check(n + "_flags_good", (r["flags"] & MG_BAD) == 0, "flags 0x%x have MG_BAD bits" % r["flags"])
if tail:
    mean = [sum(r[c] for r in tail) / len(tail) for c in ("lin_x", "lin_y", "lin_z")]
    check("GravityCompensated_lin_mean_zero", all(abs(m) <= 5 for m in mean), "mean lin %r mg, want |mean| <= 5" % mean)
    check("GravityCompensated_still_no_velocity", all(abs(tail[-1][c]) <= 20 for c in ("vel_x", "vel_y", "vel_z")),
          "velocity %r mm/s at rest" % [tail[-1][c] for c in ("vel_x", "vel_y", "vel_z")])

# Nothing at 0x68: the header, then the failure as '#' comments, no rows.
out = sim("GravityCompensated", None, "2.5", "--addr", "0x69")
lines = out.splitlines()
check("GravityCompensated_failure_comments", lines[:1] == [hdr[0] if hdr else HEADER] and len(lines) >= 3
      and all(l == "# begin failed: NoAck" for l in lines[1:]),
      "output %r: want the header, then only '# begin failed: NoAck' lines" % lines[:4])

# ---- SerialPlotter ----------------------------------------------------------
out = sim("SerialPlotter", "roll30.csv", "5")
plot = [l for l in out.splitlines() if l.startswith("roll_deg:")]
labels = ["roll_deg", "pitch_deg", "lin_x_mg", "lin_y_mg", "lin_z_mg"]
badp = [l for l in plot if [t.split(":")[0] for t in l.split(" ")] != labels
        or not all(re.match(r"^-?\d+(\.\d\d)?$", t.split(":", 1)[1]) for t in l.split(" "))]
check("SerialPlotter_format", plot and len(badp) <= 1, "lines not label:value x5: %r" % badp[:2])
check("SerialPlotter_rate_25Hz", 90 <= len(plot) <= 111, "%d lines in 5 s, want 90..111 (25 Hz after a 0.6..1.2 s start-up)" % len(plot))
for k, l in enumerate(plot[-5:]):
    d = kv(l, ":")
    check("SerialPlotter_roll30_%d" % k, near(float(d["roll_deg"]), 30, 0.5) and near(float(d["pitch_deg"]), 0, 0.5)
          and all(abs(int(d[c])) <= 30 for c in labels[2:]),
          "line %r: want roll 30, pitch 0 (+-0.5 deg), |lin| <= 30 mg" % l)

# ---- Displacement: +0.3 g then -0.3 g along X, integrated truth as reference --
truth_path = tmp("ex_push_truth.csv")
out = sim("Displacement", "push_x.csv", "5", "--truth", truth_path)
check("Displacement_reset_at_start", "motion reset" in out.splitlines()[0] if out else False, "first line %r" % out[:80])
tr = read_csv(truth_path)
v = x = 0.0
vpeak = 0.0
prev = None
for row in tr:
    t, a = float(row["t"]), float(row["lin_x"]) * G * 1000.0   # mm/s^2
    if prev is not None:
        dt = t - prev[0]
        vn = v + 0.5 * (a + prev[1]) * dt
        x += 0.5 * (v + vn) * dt
        v = vn
        vpeak = max(vpeak, v)
    prev = (t, a)
print("# Displacement reference from truth: peak %.0f mm/s, travel %.0f mm" % (vpeak, x))
pts = []
for l in out.splitlines():
    m = re.match(r"^t_ms=(\d+) vel_mm_s=(-?\d+),(-?\d+),(-?\d+) pos_mm=(-?\d+),(-?\d+),(-?\d+) still=([01])$", l)
    if m:
        pts.append([int(g) for g in m.groups()])
check("Displacement_lines", len(pts) >= 30, "%d lines of t_ms= vel_mm_s= pos_mm= still=" % len(pts))
if pts:
    check("Displacement_at_rest_first", pts[0][1:7] == [0, 0, 0, 0, 0, 0], "first line %r: motion was just reset" % pts[0])
    peak = max(p[1] for p in pts)
    last = pts[-1]
    check("Displacement_peak_velocity", near(peak, vpeak, 0.10 * vpeak), "peak vel_x %d mm/s, truth %.0f (+-10%%)" % (peak, vpeak))
    check("Displacement_travel", near(last[4], x, 0.10 * x), "final pos_x %d mm, truth %.0f (+-10%%)" % (last[4], x))
    check("Displacement_stopped", last[1:4] == [0, 0, 0] and last[7] == 1, "last line %r: at rest, still=1, velocity 0" % last)
    check("Displacement_cross_axes", abs(last[5]) <= 0.05 * x and abs(last[6]) <= 0.05 * x,
          "pos y,z = %d,%d mm for a push along X (want within 5%% of travel)" % (last[5], last[6]))

# ---- CalibrationEEPROM: save, load back, compare with the scenario's biases --
out = sim("CalibrationEEPROM", "biased.csv", "1.5")
d = {}
recs = {}
for l in out.splitlines():
    if l.split(" ")[0] in ("saved", "loaded", "using"):
        recs[l.split(" ")[0]] = kv(l)
    else:
        d.update(kv(l))
check("CalibrationEEPROM_blank_first", d.get("stored") == "Empty", "stored=%r, want Empty (mpusim starts erased)" % d.get("stored"))
check("CalibrationEEPROM_saved", d.get("save") == "Ok", "save=%r" % d.get("save"))
check("CalibrationEEPROM_loaded", d.get("load") == "Ok" and d.get("match") == "1", "load=%r match=%r" % (d.get("load"), d.get("match")))
want_gyro = [rnd(b * LSB_DPS) for b in (1.2, -0.7, 0.4)]
want_acc = [rnd(b * LSB_G) for b in (0.02, -0.03, 0.05)]
for which in ("saved", "loaded"):
    r = recs.get(which, {})
    try:
        gb = [int(x) for x in r["gyro_bias"].split(",")]
        ao = [int(x) for x in r["accel_offset"].split(",")]
        ok = all(near(a, b, 1) for a, b in zip(gb, want_gyro)) and all(near(a, b, 1) for a, b in zip(ao, want_acc)) \
            and r["samples"] == "512"
    except (KeyError, ValueError):
        ok, gb, ao = False, None, None
    check("CalibrationEEPROM_%s_values" % which, ok,
          "%s gyro_bias=%r accel_offset=%r, want %r %r (+-1 count) from the scenario's biases" % (which, gb, ao, want_gyro, want_acc))

# ---- RawSensor: counts and units at roll 30 deg, turning 10 deg/s ------------
out = sim("RawSensor", "raw_roll30_yaw10.csv", "1.5")
check("RawSensor_genuine", "WHO_AM_I=0x68 part=MPU-6050" in out, "output %r" % out[:120])
raws = [kv(l) for l in out.splitlines() if l.startswith("raw ")]
units = [kv(l) for l in out.splitlines() if l.startswith("accel_mg=")]
r30 = math.radians(30)
# Euler-rate kinematics (sim/README.md): yawdot 10 deg/s at roll 30:
# q = yawdot sin(roll), r = yawdot cos(roll).
want_raw = {"ax": 0, "ay": rnd(math.sin(r30) * LSB_G), "az": rnd(math.cos(r30) * LSB_G),
            "t": rnd((20 - 36.53) * 340), "gx": 0, "gy": rnd(10 * math.sin(r30) * LSB_DPS),
            "gz": rnd(10 * math.cos(r30) * LSB_DPS)}
check("RawSensor_lines", len(raws) >= 8 and len(units) >= 8, "%d raw / %d unit lines in 1.4 s at 10 Hz" % (len(raws), len(units)))
if raws and units:
    got = {k: int(raws[-1][k]) for k in want_raw}
    check("RawSensor_counts", got == want_raw, "raw %r, want %r (scale factors PS 6.1/6.2, RM 4.18)" % (got, want_raw))
    u = units[-1]
    mg = [int(x) for x in u["accel_mg"].split(",")]
    cdps = [int(x) for x in u["gyro_cdps"].split(",")]
    check("RawSensor_mg", mg == [rnd(got[k] * 1000 / LSB_G) for k in ("ax", "ay", "az")] and near(mg[1], 500, 1) and near(mg[2], 866, 1),
          "accel_mg %r for counts %r: want counts x 1000 / 16384, i.e. 0, 500, 866" % (mg, got))
    check("RawSensor_cdps", cdps == [rnd(got[k] * 100 / LSB_DPS) for k in ("gx", "gy", "gz")] and near(cdps[1], 500, 1) and near(cdps[2], 866, 1),
          "gyro_cdps %r for counts %r: want counts x 100 / 131, i.e. 0, 500, 866" % (cdps, got))
    check("RawSensor_temp", int(u["temp_cdegC"]) == rnd((got["t"] / 340 + 36.53) * 100) and near(int(u["temp_cdegC"]), 2000, 1),
          "temp_cdegC %s for counts %d: want (t/340 + 36.53) x 100 = 2000" % (u["temp_cdegC"], got["t"]))
out = sim("RawSensor", "clone98.csv", "0.5")
check("RawSensor_clone_named", "WHO_AM_I=0x98 part=clone answering 0x98" in out, "output %r" % out[:120])
out = sim("RawSensor", "clone11.csv", "1.5")
check("RawSensor_unknown_refused", "begin failed: BadWhoAmI WHO_AM_I=0x11" in out and "raw " not in out,
      "output %r" % out[:200])

# ---- SharedBusWire: EEPROM at 0x50 and the MPU-6050 through Wire ------------
out = sim("SharedBusWire", "raw_roll30_yaw10.csv", "2.5")
ee = [kv(l) for l in out.splitlines() if l.startswith("eeprom before=")]
check("SharedBusWire_eeprom_roundtrip", ee == [{"before": "255", "write": "0", "after": str(0x5A)}],
      "eeprom line %r: erased 0xFF, write code 0, then 0x5A = 90" % ee)
check("SharedBusWire_mpu_begin", "mpu begin=Ok who=0x68" in out, "output %r" % out[:200])
samples = [kv(l) for l in out.splitlines() if l.startswith("accel_mg=")]
check("SharedBusWire_rate", 9 <= len(samples) <= 13, "%d samples in 2.5 s at 5 per s" % len(samples))
if samples:
    s = samples[-1]
    check("SharedBusWire_mpu_values",
          s["accel_mg"] == "0,500,866" and s["gyro_cdps"] == "0,500,866" and s["temp_cdegC"] == "2000",
          "sample %r: want accel 0,500,866 mg (roll 30), gyro 0,500,866 cdeg/s (10 deg/s yaw), 2000 cdegC" % s)
checks = [l for l in out.splitlines() if l.startswith("eeprom check=")]
check("SharedBusWire_eeprom_between_samples", len(checks) >= 2 and all(l == "eeprom check=90" for l in checks),
      "EEPROM re-reads %r, want 90 each time" % checks)
# The part absent for 1.2 s: NoAck, retried, then Ok; the EEPROM unaffected.
out = sim("SharedBusWire", "absent_then_present.csv", "3")
lines = out.splitlines()
fails = [l for l in lines if l.startswith("mpu begin=NoAck")]
check("SharedBusWire_absent_noack", len(fails) >= 1, "no 'mpu begin=NoAck' while the part is absent: %r" % lines[:4])
check("SharedBusWire_absent_recovers", "mpu begin=Ok who=0x68" in out and any(l.startswith("accel_mg=0,0,1000") for l in lines),
      "no recovery after the part came back: %r" % lines[:6])
check("SharedBusWire_absent_eeprom_ok", lines and lines[0] == "eeprom before=255 write=0 after=90", "first line %r" % lines[:1])
# ---- BusyLoopFifo: loop() blocks 40 ms every 200 ms, FIFO mode ---------------
# Every sample still taken, in order: a line a second whose processed count
# grows by the sample rate (the pipeline's default, 500 a second: RM 4.2's
# 1 kHz / (1 + SMPLRT_DIV)), nothing dropped, and the roll of the scenario
# (30 deg from 3 s).
out = sim("BusyLoopFifo", "roll30.csv", "6")
rows = [kv(l) for l in out.splitlines() if l.startswith("processed=")]
check("BusyLoopFifo_lines", len(rows) >= 4, "lines %r" % out[-300:])
if len(rows) >= 4:
    steps = [int(b["processed"]) - int(a["processed"]) for a, b in zip(rows, rows[1:])]
    check("BusyLoopFifo_every_sample_taken", all(abs(st - 500) <= 2 for st in steps),
          "processed per second %s, want 500 each" % steps)
    check("BusyLoopFifo_none_dropped", all(r["dropped"] == "0" for r in rows),
          "dropped %s" % [r["dropped"] for r in rows])
    last = rows[-1]
    check("BusyLoopFifo_roll30", near(int(last["roll_cdeg"]) / 100.0, 30, 0.5) and
          near(int(last["pitch_cdeg"]) / 100.0, 0, 0.5), "last line %r" % last)

# ---- WireAngles: the per-sample modules fed from MPU6050Wire ----------------
# roll30.csv: still until 2 s (the bias is measured over the first second
# after begin()), rolled to 30 deg by 3 s. A line every 10 samples of the
# part's default 100 a second: 10 a second after "ready"; the last second's
# lines at roll 30, pitch 0 (within 0.5 deg, as the pipeline's examples),
# yaw near 0 and no acceleration left once gravity is taken out (within
# 30 mg: datasheet noise, 44 Hz DLPF, a single sample each).
out = sim("WireAngles", "roll30.csv", "6")
lines = out.splitlines()
rows = [kv(l) for l in lines if l.startswith("roll_cdeg=")]
check("WireAngles_ready", "ready" in lines and not any("mpu " in l for l in lines), "output %r" % out[:200])
check("WireAngles_rate", 40 <= len(rows) <= 52, "%d lines in 6 s, want about 10 a second after about 1.2 s" % len(rows))
if len(rows) >= 10:
    bad = []
    for r in rows[-10:]:
        lin = [abs(int(v)) for v in r["lin_mg"].split(",")]
        if not (near(int(r["roll_cdeg"]) / 100.0, 30, 0.5) and near(int(r["pitch_cdeg"]) / 100.0, 0, 0.5)
                and abs(int(r["yaw_cdeg"])) <= 100 and max(lin) <= 30 and r["still"] == "1"):
            bad.append(r)
    check("WireAngles_roll30_levelled", not bad, "lines %r" % bad[:3])
# push_x.csv: flat, then 0.3 g along world X for 0.5 s and -0.3 g for 0.5 s
# from 2 s: lin_mg X reads about +300 then -300 (lines 10 samples apart
# catch the plateaus), Y and Z stay near 0. Within 30 mg, not less: the
# first sample of each 10 ms step reaches the tilt correction before the
# rejection sees it (its test is the previous sample's acceleration), and
# at 100 Hz one correction moves pitch by 4T / (tau + 4T) = 7.4 % of the
# 17 deg the push leans the reading: 1.3 deg, 22 mg at 1 g.
out = sim("WireAngles", "push_x.csv", "4")
rows = [kv(l) for l in out.splitlines() if l.startswith("roll_cdeg=")]
lx = [int(r["lin_mg"].split(",")[0]) for r in rows]
check("WireAngles_push_x", lx and near(max(lx), 300, 30) and near(min(lx), -300, 30)
      and all(abs(int(v)) <= 20 for r in rows for v in r["lin_mg"].split(",")[1:]),
      "lin_mg X from %s to %s, lines %r" % (min(lx or [0]), max(lx or [0]), [r["lin_mg"] for r in rows][-25:]))

finish()
