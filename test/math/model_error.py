#!/usr/bin/python3
"""Print how far the paper's model is from exact levelling, through the
fixed-point code (build/gc-eval), for a still sensor (only gravity) over tilt
envelopes of roll and pitch, mu = 0.

    /usr/bin/python3 test/math/model_error.py

Columns: envelope; worst |x_sum|, |y_sum| residual of the paper model in mg
with Euler angles fed (alpha = roll, beta = -pitch) and with the paper's
projection angles fed (tg alpha = f_y / f_z, tg beta = f_x / f_z); worst
z_sum - 1 g (mg) with Euler angles; the same residual of the exact mode.
"""
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
GC_EVAL = os.path.join(ROOT, "build", "gc-eval")
G = 16384


def gc_eval(rows, mode):
    text = "".join("%d,%d,%d,%.4f,%.4f,0\n" % r for r in rows)
    p = subprocess.run([GC_EVAL, "--mode", mode], input=text.encode(), stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE)
    if p.returncode != 0:
        sys.exit("model_error.py: gc-eval: %s" % p.stderr.decode().strip())
    return [tuple(int(v) for v in l.split(",")) for l in p.stdout.decode().splitlines()]


def main():
    if not os.path.exists(GC_EVAL):
        sys.exit("model_error.py: build/gc-eval missing (make build/gc-eval)")
    print("| tilt envelope | paper, Euler angles: X/Y | paper, projection angles: X/Y "
          "| paper: z_sum - g | exact: worst of X/Y/Z - (0,0,g) |")
    print("|---|---|---|---|---|")
    for env in (10, 20, 30, 45, 80):
        n = 41
        euler, proj = [], []
        for i in range(n):
            for j in range(n):
                roll = -env + 2.0 * env * i / (n - 1)
                pitch = -env + 2.0 * env * j / (n - 1)
                r, p = math.radians(roll), math.radians(pitch)
                f = (round(-G * math.sin(p)), round(G * math.sin(r) * math.cos(p)),
                     round(G * math.cos(r) * math.cos(p)))
                euler.append(f + (roll, -pitch))
                proj.append(f + (math.degrees(math.atan2(f[1], f[2])), math.degrees(math.atan2(f[0], f[2]))))
        pe = gc_eval(euler, "paper")
        pp = gc_eval(proj, "paper")
        ex = gc_eval(euler, "exact")
        xy_e = max(max(abs(o[0]), abs(o[1])) for o in pe) * 1000.0 / G
        xy_p = max(max(abs(o[0]), abs(o[1])) for o in pp) * 1000.0 / G
        z_e = max(o[2] - G for o in pe) * 1000.0 / G
        exact = max(max(abs(o[0]), abs(o[1]), abs(o[2] - G)) for o in ex) * 1000.0 / G
        print("| +-%d deg | %.1f mg | %.1f mg | %.1f mg | %.2f mg |" % (env, xy_e, xy_p, z_e, exact))


main()
