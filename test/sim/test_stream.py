#!/usr/bin/python3
"""Streaming through the bench with test/sim/sketches/burst (+-8 g,
+-500 deg/s, DLPF 1, 1 kHz): one sampling instant per burst read, --truth
against --samples, noise at the datasheet densities, determinism."""
import math
from simtest import (SKETCH, sim, scenario, tmp, read_csv, check, finish)

ELF = SKETCH("burst")
A_LSB, G_LSB = 4096.0, 65.5          # AFS_SEL 2, FS_SEL 1 (Product Spec 6.1, 6.2)


def bursts(out):
    res = []
    for l in out.splitlines():
        if l.startswith("b "):
            h = l[2:]
            if len(h) != 28:
                res.append(None)
                continue
            v = [int(h[4 * i:4 * i + 4], 16) for i in range(7)]
            res.append([x - 65536 if x >= 32768 else x for x in v])
    return res


# ---- one sampling instant per burst ----------------------------------------
# Keyframes at 0.0625 ms + k ms (never on the 0.125 ms sample-clock grid):
# the yaw rate changes every segment, r_k = 20 * (k mod 7) deg/s (flat, so
# the body Z rate equals the yaw rate), while world az ramps at 4 g/s so
# f_z = 1 + 4 t encodes the instant. A burst whose gyro bytes came from a
# later sample than its accel bytes shows the next segment's rate.
lines = ["t,roll,pitch,yaw,ax,ay,az"]
yaw, T0, N = 0.0, 0.0000625, 1000


def rate(k):
    return 20.0 * (k % 7)


for k in range(N + 1):
    t = T0 + k * 0.001
    lines.append("%.7f,0,0,%.9f,0,0,%.9f" % (t, yaw, 4.0 * t))
    yaw += rate(k) * 0.001
sc = scenario("stream_burst.csv", "\n".join(lines) + "\n")
rc, out, err = sim(ELF, "--seconds", 0.6, "--scenario", sc)
bs = bursts(out)
check("burst sketch ran (exit 0, 300 bursts)", rc == 0 and len(bs) == 300,
      "rc=%d bursts=%d stderr=%r" % (rc, len(bs), err[-200:]))
bad, used = [], 0
for b in bs:
    if b is None:
        bad.append("short burst")
        continue
    if b[2] == 0:
        continue                      # not awake yet
    t = (b[2] / A_LSB - 1.0) / 4.0    # f_z = 1 + 4 t
    k = math.floor((t - T0) / 0.001)
    want = [0, 0, None, None, 0, 0, round(rate(k) * G_LSB)]
    used += 1
    if any(w is not None and abs(g - w) > 1 for g, w in zip(b, want)):
        bad.append("az=%d (t=%.5f s, segment %d) gz=%d want %d" % (b[2], t, k, b[6], want[6]))
check("every burst holds accel and gyro of one sampling instant", used > 250 and not bad,
      "%d bursts used, %d inconsistent: %s" % (used, len(bad), bad[:3]))
distinct = len(set(b[2] for b in bs if b))
check("bursts spread over many samples", distinct > 50, "%d distinct az values" % distinct)

# ---- --truth and --samples ---------------------------------------------------
BA, BG = (0.02, -0.03, 0.05), (1.2, -0.7, 0.4)
text = """# a tilting, turning part with datasheet noise and biases
#! noise datasheet
#! seed 7
#! accel_bias_g 0.02 -0.03 0.05   # g
#! gyro_bias_dps 1.2 -0.7 0.4
#! temp_c 30
t,roll,pitch,yaw,ax,ay,az
0,0,0,0,0,0,0
0.3,20,-10,30,0.1,0,0
0.6,-15,25,90,0,-0.2,0.1
1.0,0,0,0,0,0,0
"""
sc = scenario("stream_noise.csv", text)
tr, sa = tmp("stream_truth.csv"), tmp("stream_samples.csv")
rc, out1, err1 = sim(ELF, "--seconds", 1.0, "--scenario", sc, "--truth", tr, "--samples", sa, "--load")
check("noisy run exits 0", rc == 0, "rc=%d %r" % (rc, err1[-200:]))
with open(tr) as f:
    head_t = f.readline().strip()
with open(sa) as f:
    head_s = f.readline().strip()
check("--truth header", head_t == "t,roll,pitch,yaw,fx,fy,fz,wx,wy,wz,lin_x,lin_y,lin_z", head_t)
check("--samples header", head_s == "t,ax,ay,az,temp,gx,gy,gz", head_s)
T, S = read_csv(tr), read_csv(sa)
tmap = {r["t"]: r for r in T}
check("every sample row has a truth row at the same instant", S and all(r["t"] in tmap for r in S),
      "%d samples, %d truth rows" % (len(S), len(T)))
# Truth rows cover the whole run at the sample clock: 8 kHz before the
# sketch sets DLPF 1 (reset value 0), then 1 kHz; so between 1000 and 8000.
check("truth rows follow the sample clock", 1000 <= len(T) <= 8000 and len(S) >= 900,
      "%d truth rows, %d sample rows" % (len(T), len(S)))
# Physics spot check, independent of the bench: at t = 0.3 s the keyframe
# holds roll 20, pitch -10, yaw 30 and lin (0.1, 0, 0).
r03 = min(T, key=lambda r: abs(float(r["t"]) - 0.3))
ph, th, ps = [math.radians(float(r03[k])) for k in ("roll", "pitch", "yaw")]


def spec_force(ph, th, ps, a):
    cr, sr, cp, sp, cy, sy = math.cos(ph), math.sin(ph), math.cos(th), math.sin(th), math.cos(ps), math.sin(ps)
    R = [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
         [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
         [-sp, cp * sr, cp * cr]]
    s = [a[0], a[1], a[2] + 1.0]
    return [sum(R[i][k] * s[i] for i in range(3)) for k in range(3)]


lin = [float(r03[k]) for k in ("lin_x", "lin_y", "lin_z")]
want_f = spec_force(ph, th, ps, lin)
got_f = [float(r03[k]) for k in ("fx", "fy", "fz")]
check("truth specific force = R^T (a + g z)", all(abs(a - b) < 1e-6 for a, b in zip(got_f, want_f)),
      "t=%s got %s want %s" % (r03["t"], got_f, want_f))
# Body rates in the first segment (0..0.3 s): Euler rates 66.67, -33.33, 100 deg/s.
r01 = min(T, key=lambda r: abs(float(r["t"]) - 0.1))
ph, th = math.radians(float(r01["roll"])), math.radians(float(r01["pitch"]))
rd, pd, yd = 20 / 0.3, -10 / 0.3, 30 / 0.3
want_w = [rd - yd * math.sin(th), pd * math.cos(ph) + yd * math.sin(ph) * math.cos(th),
          -pd * math.sin(ph) + yd * math.cos(ph) * math.cos(th)]
got_w = [float(r01[k]) for k in ("wx", "wy", "wz")]
check("truth body rates from the Euler rates", all(abs(a - b) < 1e-5 for a, b in zip(got_w, want_w)),
      "t=%s got %s want %s" % (r01["t"], got_w, want_w))

# Residuals: counts - (truth + bias) * sensitivity, noise sigma from the
# datasheet densities x sqrt(DLPF 1 bandwidth x pi/2).
sig_a = 400e-6 * math.sqrt(184 * math.pi / 2) * A_LSB
sig_g = 0.005 * math.sqrt(188 * math.pi / 2) * G_LSB
res = {k: [] for k in ("ax", "ay", "az", "gx", "gy", "gz")}
for r in S:
    t = tmap[r["t"]]
    for i, k in enumerate(("ax", "ay", "az")):
        res[k].append(int(r[k]) - (float(t["f" + "xyz"[i]]) + BA[i]) * A_LSB)
    for i, k in enumerate(("gx", "gy", "gz")):
        res[k].append(int(r[k]) - (float(t["w" + "xyz"[i]]) + BG[i]) * G_LSB)
for k, v in res.items():
    n = len(v)
    mean = sum(v) / n
    sd = math.sqrt(sum((x - mean) ** 2 for x in v) / (n - 1))
    sig = sig_a if k[0] == "a" else sig_g
    check("samples %s = truth x scale + bias, mean residual ~ 0" % k, abs(mean) < 4 * sig / math.sqrt(n) + 0.5,
          "mean %.3f LSB over %d samples (sigma %.2f)" % (mean, n, sig))
    check("samples %s noise sigma matches the datasheet density" % k, 0.9 * sig < sd < 1.1 * sig,
          "sd %.3f LSB, want %.3f +-10%%" % (sd, sig))
temps = set(r["temp"] for r in S)
check("temperature counts (30 - 36.53) x 340", temps == {str(math.floor((30 - 36.53) * 340 + 0.5))},
      "temps %s" % sorted(temps)[:5])

# ---- determinism -------------------------------------------------------------
tr2, sa2 = tmp("stream_truth2.csv"), tmp("stream_samples2.csv")
rc2, out2, err2 = sim(ELF, "--seconds", 1.0, "--scenario", sc, "--truth", tr2, "--samples", sa2, "--load")
same = all(open(a, "rb").read() == open(b, "rb").read() for a, b in ((tr, tr2), (sa, sa2)))
check("two runs give identical stdout, truth, samples and cycle counts",
      rc2 == 0 and out1 == out2 and err1 == err2 and same,
      "stdout same=%s stderr %r vs %r files same=%s" % (out1 == out2, err1[-80:], err2[-80:], same))
tr3, sa3 = tmp("stream_truth3.csv"), tmp("stream_samples3.csv")
sim(ELF, "--seconds", 1.0, "--scenario", sc, "--seed", 8, "--truth", tr3, "--samples", sa3)
check("--seed changes the noise but not the truth",
      open(sa, "rb").read() != open(sa3, "rb").read() and open(tr, "rb").read() == open(tr3, "rb").read(),
      "samples differ=%s" % (open(sa, "rb").read() != open(sa3, "rb").read()))
finish()
