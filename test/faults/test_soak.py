#!/usr/bin/python3
"""Soak: 10 simulated minutes of the pipeline firmware (the watchdog variant,
test/firmware/soak.cpp) with random faults of every kind, generated here from
a fixed seed (SOAK_SEED overrides it), on a body that keeps tilting.

Checks: no hang (a single header, so no watchdog restart, and no pause
between rows longer than GAP_BOUND_S); every bad row flagged, i.e. no row
without MG_BAD whose roll or pitch is more than 5 deg or whose linear
acceleration is more than 50 mg from truth; after every fault good rows
again within RECOVERY_S; the counters account for every injected fault.

Rate: the sensor's full 1 kHz (soak.cpp sets SMPLRT_DIV 0; SOAK_RATE_HZ
below), rows at 50 a second.
Wall time: about two minutes on one core.
"""
import os
import random
import sys

sys.path.insert(0, os.path.dirname(__file__))
import faultlib as fl  # noqa: E402
from testlib import check, finish  # noqa: E402

SECONDS = 600.0
SOAK_RATE_HZ = 1000   # test/firmware/soak.cpp: PIPELINE_DIVIDER 0
SEED = int(os.environ.get("SOAK_SEED", "20240611"))
ANGLE_DEG, LIN_MG = 5.0, 50.0
KINDS = ["absent", "nack_data", "freeze", "reset", "whoami", "saturate", "spikes", "no_int"]

rng = random.Random(SEED)
# Motion: flat and still for the calibration, then tilts of up to 30 deg at
# up to 15 deg/s with holds, and now and then a small push (linear
# acceleration up to 30 mg for half a second).
keys = [(0, 0, 0, 0, 0, 0, 0), (2.5, 0, 0, 0, 0, 0, 0)]
t, roll, pitch = 2.5, 0.0, 0.0
while t < SECONDS:
    r2, p2 = rng.uniform(-30, 30), rng.uniform(-30, 30)
    dur = max(abs(r2 - roll), abs(p2 - pitch)) / rng.uniform(5, 15) + 0.1
    t += dur
    keys.append((t, r2, p2, 0, 0, 0, 0))
    roll, pitch = r2, p2
    hold = rng.uniform(0.5, 4.0)
    if rng.random() < 0.3:
        a = rng.uniform(-0.03, 0.03)
        keys.append((t + 0.2, roll, pitch, 0, a, 0, 0))
        keys.append((t + 0.7, roll, pitch, 0, a, 0, 0))
        keys.append((t + 0.9, roll, pitch, 0, 0, 0, 0))
        hold = max(hold, 1.0)
    t += hold
    keys.append((t, roll, pitch, 0, 0, 0, 0))

# Faults: from 5 s on, one at a time, 50 ms .. 1 s long, 1.5 .. 5 s apart;
# the kinds in shuffled rounds so each comes about equally often.
faults = []
t = 5.0
order = []
while True:
    if not order:
        order = KINDS[:]
        rng.shuffle(order)
    kind = order.pop()
    dur = 0.01 if kind == "reset" else rng.uniform(0.05, 1.0)
    if t + dur > SECONDS - 2.0:
        break
    faults.append((round(t, 3), round(t + dur, 3), kind))
    t += dur + rng.uniform(1.5, 5.0)
directives = ["noise datasheet", "seed %d" % (SEED % 100000), "accel_bias_g 0.02 -0.01 0.015",
              "gyro_bias_dps 0.8 -0.5 0.3"]
for a, b, kind in faults:
    arg = {"whoami": " 0x72", "spikes": " %d" % rng.choice((10, 30, 100))}.get(kind, "")
    directives.append("fault %.3f %.3f %s%s" % (a, b, kind, arg))
sc = fl.write_scenario("soak.csv", directives, keys)
count = {k: sum(1 for f in faults if f[2] == k) for k in KINDS}
print("# soak: seed %d, %d faults %s" % (SEED, len(faults), count))

run = fl.FaultRun("soak", sc, SECONDS, firmware="soak.elf")
if check("soak: ran to the end with a single header (no restart)",
         run.ok() and run.out.count("t_ms,roll") == 1 and run.rows[-1]["t_row"] > SECONDS - 0.1,
         run.why()):
    gap, at = run.max_gap()
    check("soak: rows never pause longer than %.0f ms" % (fl.GAP_BOUND_S * 1e3), gap <= fl.GAP_BOUND_S,
          "pause of %.1f ms after the row at %.3f s" % (gap * 1e3, at or -1))
    print("# soak: %d rows, longest pause %.1f ms" % (len(run.rows), gap * 1e3))

    bad_unflagged, flagged, bad = [], 0, 0
    worst = (0.0, 0.0)
    for r in run.rows:
        ang, lin = fl.row_error(r)
        is_bad = ang > ANGLE_DEG or lin > LIN_MG
        bad += is_bad
        if r["flags"] & fl.MG_BAD:
            flagged += 1
        else:
            worst = (max(worst[0], ang), max(worst[1], lin))
            if is_bad:
                bad_unflagged.append(r)
    check("soak: every bad row flagged (no unflagged row > %g deg or > %g mg from truth)"
          % (ANGLE_DEG, LIN_MG), not bad_unflagged,
          "%d unflagged bad rows, first %s" % (len(bad_unflagged),
                                               fl.describe(bad_unflagged[0]) if bad_unflagged else "-"))
    print("# soak: %d bad rows, %d flagged rows; worst unflagged error %.2f deg, %.1f mg"
          % (bad, flagged, worst[0], worst[1]))

    # Recovery after every fault: the first unflagged row after the fault's
    # end (the reset's start: the part is back at once) within RECOVERY_S.
    slow = []
    worst_rec = {}
    for a, b, kind in faults:
        t_end = a if kind == "reset" else b
        nxt = next((r for r in run.rows if r["t_row"] is not None and r["t_row"] >= t_end
                    and not (r["flags"] & fl.FLAGGED)), None)
        rec = (nxt["t_row"] - t_end) if nxt else float("inf")
        worst_rec[kind] = max(worst_rec.get(kind, 0.0), rec)
        if rec > fl.RECOVERY_S:
            slow.append((a, b, kind, rec))
    check("soak: good rows within %.0f ms of every fault's end" % (fl.RECOVERY_S * 1e3), not slow,
          "%d slow: %r" % (len(slow), slow[:4]))
    print("# soak: worst recovery per kind (ms): %s" % ", ".join(
        "%s %.0f" % (k, v * 1e3) for k, v in sorted(worst_rec.items())))

    c = run.rows[-1]
    n_lost = count["absent"] + count["nack_data"] + count["whoami"] + count["reset"]
    print("# soak: counters %s" % {k: c[k] for k in fl.COUNTERS})
    # Each of those faults loses the sensor at least once and every loss
    # ends in a recovery. At 1 kHz a fault window can see the part come back
    # and go again before it ends (a re-initialisation between two failing
    # reads), so a fault may count twice, never more.
    check("soak: every loss of the sensor counted and recovered",
          n_lost <= c["lost"] <= 2 * n_lost and c["recoveries"] == c["lost"],
          "lost %d recoveries %d, expected %d..%d (absent+nack_data+whoami+reset)"
          % (c["lost"], c["recoveries"], n_lost, 2 * n_lost))
    check("soak: every reset, freeze and missing pulse counted once",
          c["resets"] == count["reset"] and c["freezes"] == count["freeze"] and c["noint"] == count["no_int"],
          "resets %d/%d freezes %d/%d noint %d/%d" % (c["resets"], count["reset"], c["freezes"],
                                                      count["freeze"], c["noint"], count["no_int"]))
    sat = sum((b - a) for a, b, k in faults if k == "saturate") * SOAK_RATE_HZ
    check("soak: saturated samples and spikes counted as outliers", c["outliers"] >= 0.95 * sat,
          "outliers %d, saturated samples about %d" % (c["outliers"], sat))
    check("soak: WHO_AM_I changes counted", c["badid"] >= count["whoami"],
          "badid %d for %d whoami faults" % (c["badid"], count["whoami"]))
finish()
