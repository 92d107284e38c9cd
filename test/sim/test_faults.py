#!/usr/bin/python3
"""Scenario faults (#! fault START END KIND [ARG]) and the second device on
the bus (EEPROM at 0x50), seen by test/sim/sketches/monitor, which reports
bus codes, WHO_AM_I, PWR_MGMT_1, a burst and INT edges every 20 ms, and by
--samples. Wire codes: 0 ok, 2/3 NACK (simavr reports 0x30 after an
unanswered SLA+W, issue 137, so an absent part gives 3)."""
from simtest import SKETCH, sim, scenario, tmp, read_csv, check, finish

ELF = SKETCH("monitor")
W = {  # kind: (start, end)
    "absent": (0.10, 0.20), "nack_data": (0.25, 0.35), "freeze": (0.40, 0.50),
    "whoami": (0.55, 0.65), "saturate": (0.70, 0.80), "no_int": (0.85, 0.95),
    "spikes": (1.00, 1.50), "reset": (1.60, 1.70),
}
text = "#! noise datasheet\n#! seed 11\n"
for k, (a, b) in W.items():
    arg = {"whoami": " 0x98", "spikes": " 200"}.get(k, "")
    text += "#! fault %.2f %.2f %s%s\n" % (a, b, k, arg)
# Yaw at 90 deg/s, flat: gz = 90 x 131 counts at +-250 deg/s.
text += "t,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n2,0,0,180,0,0,0\n"
sc = scenario("faults.csv", text)
sa = tmp("faults_samples.csv")
rc, out, err = sim(ELF, "--scenario", sc, "--seconds", 1.8, "--samples", sa)
check("monitor run exits 0", rc == 0, "rc=%d %r" % (rc, err[-200:]))

lines = []
for l in out.splitlines():
    d = dict(t.split("=", 1) for t in l.split() if "=" in t)
    if l.startswith("t="):
        lines.append({k: int(v) for k, v in d.items()})
ee = dict(t.split("=", 1) for t in next((l for l in out.splitlines() if l.startswith("ee ")), "").split()[1:])


def inside(kind, l, margin=0.003, need_period=False):
    a, b = W[kind]
    t = l["t"] / 1000.0
    lo = (t - 0.020) if need_period else (t - margin)
    return a < lo and t < b


def outside(l):
    t = l["t"] / 1000.0
    return all(not (a - 0.003 < t and t - 0.021 < b + 0.003) for a, b in W.values())


def seg(kind, **kw):
    return [l for l in lines if inside(kind, l, **kw)]


quiet = [l for l in lines if outside(l)]
check("outside fault windows the part answers normally",
      len(quiet) >= 8 and all(l["p"] == 0 and l["wc"] == 0 and l["n"] == 14 and l["w"] == 0x68 for l in quiet),
      "%d quiet lines, bad: %s" % (len(quiet), [l for l in quiet if l["p"] or l["wc"] or l["n"] != 14 or l["w"] != 0x68][:2]))
check("outside fault windows the data follow the motion (gz = 90 x 131)",
      all(abs(l["gz"] - 11790) < 80 for l in quiet), "gz %s" % [l["gz"] for l in quiet][:8])
ab = seg("absent")
check("fault absent: no ACK on the address, no data",
      len(ab) >= 4 and all(l["p"] in (2, 3) and l["n"] == 0 and l["w"] == 0xEE for l in ab), str(ab[:2]))
nd = seg("nack_data")
check("fault nack_data: address ACKed, written bytes NACKed",
      len(nd) >= 4 and all(l["p"] == 0 and l["wc"] == 3 and l["n"] == 0 for l in nd), str(nd[:2]))
fr = seg("freeze")
vals = set((l["ax"], l["ay"], l["az"], l["gz"]) for l in fr)
check("fault freeze: data registers stop updating (noisy input, identical reads)",
      len(fr) >= 4 and len(vals) == 1 and all(l["n"] == 14 for l in fr), "values %s" % vals)
qv = set((l["ax"], l["ay"], l["az"], l["gz"]) for l in quiet)
check("noise makes every unfrozen read differ", len(qv) == len(quiet), "%d distinct of %d" % (len(qv), len(quiet)))
wh = seg("whoami")
check("fault whoami 0x98: WHO_AM_I answers 0x98", len(wh) >= 4 and all(l["w"] == 0x98 for l in wh), str(wh[:2]))
sat = seg("saturate")
check("fault saturate: readings pinned at full scale",
      len(sat) >= 4 and all(l[k] == 32767 for l in sat for k in ("ax", "ay", "az", "gz")), str(sat[:2]))
ni = seg("no_int", need_period=True)
check("fault no_int: no data-ready edges while it lasts", len(ni) >= 3 and all(l["e"] == 0 for l in ni),
      "edges %s" % [l["e"] for l in ni])
check("fault no_int: data still update", len(set(l["az"] for l in ni)) == len(ni) and all(l["n"] == 14 for l in ni),
      "az %s" % [l["az"] for l in ni])
check("data-ready edges at 1 kHz otherwise (20 per 20 ms)", all(abs(l["e"] - 20) <= 2 for l in quiet[1:]),
      "edges %s" % [l["e"] for l in quiet][:10])
after = [l for l in lines if l["t"] >= 1600]
check("fault reset: the part is found asleep (PWR_MGMT_1 0x40) after START_S",
      after and after[0]["pw"] == 0x40 and after[0]["az"] == 0, str(after[:1]))
check("fault reset: the firmware re-initialises it and data return",
      "reinit" in out and len(after) > 3 and all(l["pw"] == 1 and l["n"] == 14 for l in after[1:]),
      str(after[1:3]))

S = read_csv(sa)
full = lambda r: [k for k in ("ax", "ay", "az", "gx", "gy", "gz") if int(r[k]) in (32767, -32768)]  # noqa: E731
a, b = W["spikes"]
sp = [r for r in S if a <= float(r["t"]) < b]
spiked = [r for r in sp if full(r)]
# 200 spikes a second for 0.5 s: 100 expected, Poisson sd 10.
check("fault spikes 200: about 100 single-sample outliers in 0.5 s", 60 <= len(spiked) <= 140,
      "%d spiked samples of %d" % (len(spiked), len(sp)))
check("fault spikes: each outlier hits one axis", all(len(full(r)) == 1 for r in spiked),
      str([full(r) for r in spiked if len(full(r)) != 1][:3]))
a2, b2 = W["saturate"]
clean = [r for r in S if not (a <= float(r["t"]) < b) and not (a2 <= float(r["t"]) < b2)]
check("no full-scale sample outside the spikes and saturate windows", clean and not any(full(r) for r in clean),
      "%d" % sum(1 for r in clean if full(r)))

check("EEPROM at 0x50 answers, reads erased 0xFF, stores a byte",
      ee.get("p") == "0" and ee.get("before") == "255" and ee.get("wc") == "0" and ee.get("after") == "90"
      and ee.get("next") == "255", str(ee))
check("the MPU-6050 is untouched by EEPROM traffic", ee.get("who") == "104" and ee.get("smplrt") == "0", str(ee))
finish()
