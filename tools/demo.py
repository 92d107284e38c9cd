#!/usr/bin/python3
"""make demo: run the pipeline firmware in the simulator on a scenario, show
what it printed as a readable table, summarise its errors against the truth,
and draw build/demo.png (gnuplot).

    tools/demo.py [SCENARIO]      (default sim/scenarios/demo.csv)

Both models run: build/firmware/pipeline.elf (exact levelling) and
build/firmware/pipeline_paper.elf (equations (28)-(30) of Glebov-Avilov and
Polevoda). Angles from the exact run (the estimator is the same in both)."""
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "test", "lib"))
import pipeline_run as pr  # noqa: E402
import testlib  # noqa: E402

scenario = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "sim", "scenarios", "demo.csv")
if not os.path.exists(scenario):
    sys.exit("demo: no scenario file %s" % scenario)
# The scenario's last keyframe time, plus a second.
end = 0.0
with open(scenario) as f:
    for line in f:
        line = line.split("#", 1)[0].strip()
        if line and not line.startswith("t,") and line[0].isdigit():
            end = max(end, float(line.split(",")[0]))
end += 1.0

runs = {}
for name, fw in (("exact", "pipeline.elf"), ("paper", "pipeline_paper.elf")):
    run = pr.Run(fw, scenario, end)
    if run.rc != 0 or not run.rows:
        sys.exit("demo: %s run failed (status %d): %s" % (fw, run.rc, run.err.strip()))
    runs[name] = run
ex, pa = runs["exact"], runs["paper"]

print("MPU6050Gravity demo: %s, %.0f simulated seconds, %d output rows a model"
      % (os.path.relpath(scenario, ROOT), end, len(ex.rows)))
print()
hdr = ("  t[s]  roll true/est   pitch true/est    yaw true/est   lin_x lin_y lin_z [mg]"
       "  vel_x vel_y [mm/s]  pos_x pos_y [mm]  flags")
print(hdr)
last = -1.0
for r in ex.good():
    if r["t_sim"] - last < 0.5:
        continue
    last = r["t_sim"]
    tr = r["truth"]
    print("%6.2f  %6.1f %6.1f   %6.1f %6.1f   %6.1f %6.1f   %5d %5d %5d   %6d %6d   %6d %6d   0x%03x"
          % (r["t_sim"], tr["roll"], r["roll"] / 100.0, tr["pitch"], r["pitch"] / 100.0,
             tr["yaw"], r["yaw"] / 100.0, r["lin_x"], r["lin_y"], r["lin_z"],
             r["vel_x"], r["vel_y"], r["pos_x"], r["pos_y"], r["flags"]))

# Summary against the truth.
def summary(run):
    rows = [r for r in run.good() if not r["flags"] & pr.MG_INITIALISING]
    e = [pr.angle_err(r, k) for r in rows for k in ("roll", "pitch")]
    ey = [pr.angle_err(r, "yaw") for r in rows]
    el = []
    for r in rows:
        for k in ("lin_x", "lin_y", "lin_z"):
            el.append(r[k] - r["truth"][k] * 1000.0)
    return rows, e, ey, el

print()
print("Errors against the truth (after start-up):")
for name, run in (("exact", ex), ("paper", pa)):
    rows, e, ey, el = summary(run)
    print("  %-5s  roll/pitch RMS %.2f deg worst %.2f | yaw RMS %.2f deg | linear acc. RMS %.1f mg worst %.0f mg"
          % (name, pr.rms(e), max(abs(x) for x in e), pr.rms(ey), pr.rms(el), max(abs(x) for x in el)))
# Displacement: truth integrated from lin at every tick.
tt = testlib.read_csv(ex.truth_path)
vx = vy = px = py = 0.0
prev = None
for r in tt:
    t = float(r["t"])
    if prev is not None:
        dt = t - prev
        vx += float(r["lin_x"]) * 9.80665 * dt
        vy += float(r["lin_y"]) * 9.80665 * dt
        px += vx * dt
        py += vy * dt
    prev = t
for name, run in (("exact", ex), ("paper", pa)):
    f = run.rows[-1]
    print("  %-5s  final position (%d, %d) mm, true (%.0f, %.0f) mm; samples %d, dropped %d, read errors %d"
          % (name, f["pos_x"], f["pos_y"], px * 1000, py * 1000, f["samples"], f["dropped"], f["errors"]))

# Plot data.
data = testlib.tmp("demo.dat")
samples = testlib.read_csv(ex.samples_path)
raw = {}
for s in samples:
    raw[round(float(s["t"]), 6)] = s
with open(data, "w") as f:
    f.write("# t roll_true pitch_true roll pitch raw_x raw_y raw_z exact_x exact_y exact_z paper_x paper_y paper_z vel_x vel_y pos_x pos_y true_lin_x true_lin_y\n")
    for r, q in zip(ex.good(), pa.good()):
        tr = r["truth"]
        s = raw.get(round(tr["t"], 6))
        rx = [int(s[k]) / 16.384 for k in ("ax", "ay", "az")] if s else [float("nan")] * 3
        f.write(" ".join("%.5g" % v for v in (
            r["t_sim"], tr["roll"], tr["pitch"], r["roll"] / 100.0, r["pitch"] / 100.0,
            rx[0], rx[1], rx[2] - 1000.0, r["lin_x"], r["lin_y"], r["lin_z"],
            q["lin_x"], q["lin_y"], q["lin_z"], r["vel_x"], r["vel_y"], r["pos_x"], r["pos_y"],
            tr["lin_x"] * 1000, tr["lin_y"] * 1000)) + "\n")
png = os.path.join(ROOT, "build", "demo.png")
gp = """
set terminal pngcairo size 1200,1400 font 'Sans,10'
set output '%(png)s'
set multiplot layout 4,1 title 'MPU6050Gravity in the simulator (%(scen)s)'
set grid
set key outside right
set xlabel 'time [s]'
set ylabel 'angle [deg]'
set title 'Roll and pitch: truth and estimate (fixed-point complementary filter)'
plot '%(d)s' u 1:2 w l lw 2 t 'roll true', '' u 1:4 w l dt 2 lw 2 t 'roll est.', \
     '' u 1:3 w l lw 2 t 'pitch true', '' u 1:5 w l dt 2 lw 2 t 'pitch est.'
set ylabel 'acceleration [mg]'
set title 'Sensor X axis: raw reading vs gravity-free (paper model and exact levelling)'
plot '%(d)s' u 1:6 w l t 'raw a_x (sensor)', '' u 1:12 w l t 'paper lin_x', '' u 1:9 w l t 'exact lin_x', '' u 1:19 w l lw 2 t 'true lin_x'
set title 'Z: raw reading minus 1 g vs gravity-free'
plot '%(d)s' u 1:8 w l t 'raw a_z - 1 g', '' u 1:14 w l t 'paper lin_z', '' u 1:11 w l t 'exact lin_z'
set ylabel 'mm/s, mm'
set title 'Velocity and displacement (world X, Y), exact mode'
plot '%(d)s' u 1:15 w l t 'vel_x [mm/s]', '' u 1:16 w l t 'vel_y [mm/s]', '' u 1:17 w l lw 2 t 'pos_x [mm]', '' u 1:18 w l lw 2 t 'pos_y [mm]'
unset multiplot
""" % {"png": png, "d": data, "scen": os.path.basename(scenario)}
p = subprocess.run(["gnuplot"], input=gp.encode(), stdout=subprocess.PIPE, stderr=subprocess.PIPE)
if p.returncode != 0:
    sys.exit("demo: gnuplot failed: %s" % p.stderr.decode())
print()
print("Plot: %s" % os.path.relpath(png, ROOT))
