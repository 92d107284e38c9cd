#!/usr/bin/python3
"""One scenario per fault kind of the simulator (sim/README.md), run on the
pipeline firmware: the output keeps its rate through the fault (no pause
between rows longer than GAP_BOUND_S), the rows of the fault window are
flagged (after the documented detection latency), the rows from RECOVERY_S
after the fault's end on are unflagged and close to truth, and the counters
report the fault. The body tilts during every fault (roll 15 -> 25 deg), so
an estimate carried over from before the fault would be wrong afterwards.
Two controls: the same motion without a fault (no counter moves, no row
flagged once settled), and a noise-free still run (the freeze rule stays off:
identical samples are not taken for frozen data). test_kinds_fifo.py runs
the same file in FIFO mode (FAULT_FIRMWARE=pipeline_fifo.elf)."""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import faultlib as fl  # noqa: E402
from testlib import check, finish  # noqa: E402

# The sections that name both firmwares run them in the default pass only;
# the FIFO pass (test_kinds_fifo.py) runs every other section in FIFO mode.
BOTH = [("pipeline.elf", ""), ("pipeline_fifo.elf", "fifo ")] if fl.DEFAULT_FIRMWARE == "pipeline.elf" else []
T = 1.0 / fl.RATE_HZ   # sample period
F0, F1 = 3.5, 4.0  # fault window
END = 5.0
KEYS = [(0, 0, 0, 0, 0, 0, 0), (1.6, 0, 0, 0, 0, 0, 0), (3.0, 15, -10, 0, 0, 0, 0),
        (3.4, 15, -10, 0, 0, 0, 0), (4.1, 25, -5, 0, 0, 0, 0), (END, 25, -5, 0, 0, 0, 0)]
# Detection latency after the window opens (pipeline.h): a failed burst at
# the next sample; a repeat at the second frozen sample; a full-scale sample
# at once; the missing pulse or the sleeping part after 3 T plus a probe
# period; a changed WHO_AM_I at the next health check (25 T).
LATENCY = {"absent": 2 * T, "nack_data": 2 * T, "freeze": 3 * T, "saturate": 2 * T,
           "no_int": 5 * T, "whoami 0x70": 27 * T, "reset": 5 * T}
ACCURACY_DEG, ACCURACY_MG = 2.0, 50.0


def common(name, run, t_fault):
    if not check(name + ": ran", run.ok(), run.why()):
        return False
    gap, at = run.max_gap()
    check(name + ": rows never pause longer than %.0f ms" % (fl.GAP_BOUND_S * 1e3),
          gap <= fl.GAP_BOUND_S, "pause of %.1f ms after the row at %.3f s" % (gap * 1e3, at or -1))
    after = run.between(t_fault + fl.RECOVERY_S, END)
    bad = [r for r in after if (r["flags"] & fl.FLAGGED) or max(
        a / b for a, b in zip(fl.row_error(r), (ACCURACY_DEG, ACCURACY_MG))) > 1.0]
    check(name + ": good rows from %.0f ms after the fault" % (fl.RECOVERY_S * 1e3),
          len(after) >= 40 and not bad,
          "%d rows after, %d bad, first %s" % (len(after), len(bad), fl.describe(bad[0]) if bad else "-"))
    return True


def window_flagged(name, run, kind, t1):
    rows = run.between(F0 + LATENCY[kind], t1)
    unflagged = [r for r in rows if not (r["flags"] & fl.FLAGGED)]
    check(name + ": rows of the fault window flagged", len(rows) >= 3 and not unflagged,
          "%d rows in window, %d unflagged, first %s" % (
              len(rows), len(unflagged), fl.describe(unflagged[0]) if unflagged else "-"))


def last(run):
    return run.rows[-1] if run.rows else {k: -1 for k in fl.COUNTERS}


def window_samples():
    return (F1 - F0) / T


# ---- bus faults: absent, nack_data -----------------------------------------
# Both read paths: the burst of AutoRead, and FIFO mode's reads of FIFO_COUNT
# and the frames (pipeline_fifo.elf), which run on the TWI interrupt too; and
# FIFO mode beside a sketch that calls the driver's pollSample() itself,
# which takes each failed read's error first (pipeline_fifo_poke.elf): the
# pipeline must still see a failed read, not wait for ever.
for kind in ("absent", "nack_data"):
    for firmware, tag in BOTH + ([("pipeline_fifo_poke.elf", "fifo poke ")] if BOTH else []):
        name = tag + kind
        sc = fl.write_scenario("fk_%s.csv" % kind, ["noise datasheet", "seed 5",
                                                     "fault %g %g %s" % (F0, F1, kind)], KEYS)
        run = fl.FaultRun("fk_" + name.replace(" ", "_"), sc, END, firmware=firmware)
        if common(name, run, F1):
            window_flagged(name, run, kind, F1)
            c = last(run)
            # Re-init tries every 10 ms through the window: 50, each a failed read.
            check(name + ": counted (errors, lost once, recovered once)",
                  c["errors"] >= 40 and c["lost"] == 1 and c["recoveries"] == 1 and c["resets"] == 0,
                  "errors %d lost %d recoveries %d resets %d" % (c["errors"], c["lost"], c["recoveries"],
                                                                 c["resets"]))
            rec = [r for r in run.between(F1, END) if not (r["flags"] & fl.FLAGGED)]
            check(name + ": first good row within %.0f ms of the end" % (fl.RECOVERY_S * 1e3),
                  rec and rec[0]["t_row"] - F1 <= fl.RECOVERY_S,
                  "first good row at %s" % (rec[0]["t_row"] if rec else None))

# ---- freeze -----------------------------------------------------------------
sc = fl.write_scenario("fk_freeze.csv", ["noise datasheet", "seed 6",
                                         "fault %g %g freeze" % (F0, F1)], KEYS)
run = fl.FaultRun("fk_freeze", sc, END)
if common("freeze", run, F1):
    window_flagged("freeze", run, "freeze", F1)
    c = last(run)
    n = window_samples()
    check("freeze: one freeze, every frozen sample skipped as a repeat",
          c["freezes"] == 1 and n - 3 <= c["repeats"] <= n + 1 and c["lost"] == 0,
          "freezes %d repeats %d (window %d samples) lost %d" % (c["freezes"], c["repeats"], n, c["lost"]))
    mid = run.between(F0 + 12 * T + fl.ROW_PERIOD_S, F1)
    check("freeze: MG_SENSOR_ERROR once 10 repeats make a freeze",
          mid and all(r["flags"] & fl.MG_SENSOR_ERROR for r in mid),
          "flags %s" % [hex(r["flags"]) for r in mid[:5]])

# ---- reset (the part restarts at F0, asleep, every register at default) ------
sc = fl.write_scenario("fk_reset.csv", ["noise datasheet", "seed 7",
                                        "fault %g %g reset" % (F0, F0 + 0.01)], KEYS)
run = fl.FaultRun("fk_reset", sc, END)
if common("reset", run, F0):
    c = last(run)
    check("reset: counted once, recovered once", c["resets"] == 1 and c["recoveries"] == 1 and c["lost"] == 1,
          "resets %d recoveries %d lost %d" % (c["resets"], c["recoveries"], c["lost"]))
    rows = run.between(F0 + LATENCY["reset"], F0 + 0.040)
    check("reset: rows until the re-initialised part is warm are flagged",
          rows and all(r["flags"] & fl.MG_BAD for r in rows), "flags %s" % [hex(r["flags"]) for r in rows])

# ---- whoami change ------------------------------------------------------------
sc = fl.write_scenario("fk_whoami.csv", ["noise datasheet", "seed 8",
                                         "fault %g %g whoami 0x70" % (F0, F1)], KEYS)
run = fl.FaultRun("fk_whoami", sc, END)
if common("whoami", run, F1):
    window_flagged("whoami", run, "whoami 0x70", F1)
    c = last(run)
    check("whoami: refused IDs counted, recovered once",
          c["badid"] >= 40 and c["recoveries"] == 1 and c["lost"] == 1,
          "badid %d recoveries %d lost %d" % (c["badid"], c["recoveries"], c["lost"]))

# ---- saturate ------------------------------------------------------------------
sc = fl.write_scenario("fk_saturate.csv", ["noise datasheet", "seed 9",
                                           "fault %g %g saturate" % (F0, F1)], KEYS)
run = fl.FaultRun("fk_saturate", sc, END)
if common("saturate", run, F1):
    window_flagged("saturate", run, "saturate", F1)
    mid = run.between(F0 + 2 * T + fl.ROW_PERIOD_S, F1)
    check("saturate: MG_SATURATED and MG_GYRO_SATURATED in the window",
          mid and all((r["flags"] & (fl.MG_SATURATED | fl.MG_GYRO_SATURATED)) ==
                      (fl.MG_SATURATED | fl.MG_GYRO_SATURATED) for r in mid),
          "flags %s" % [hex(r["flags"]) for r in mid[:5]])
    c = last(run)
    n = window_samples()
    check("saturate: every saturated sample counted as an outlier", n - 2 <= c["outliers"] <= n + 1,
          "outliers %d, window %d samples" % (c["outliers"], n))

# ---- spikes ---------------------------------------------------------------------
sc = fl.write_scenario("fk_spikes.csv", ["noise datasheet", "seed 10",
                                         "fault %g %g spikes 60" % (F0, F1)], KEYS)
run = fl.FaultRun("fk_spikes", sc, END, samples=True)
if common("spikes", run, F1):
    # The spikes the part produced: samples with a word at full scale.
    spikes = []
    with open(run.samples_path) as f:
        next(f)
        for line in f:
            v = line.strip().split(",")
            if any(int(x) in (32767, -32768) for i, x in enumerate(v[1:]) if i != 3):
                spikes.append(float(v[0]))
    c = last(run)
    check("spikes: the scenario made spikes, each counted as an outlier",
          len(spikes) >= 10 and c["outliers"] == len(spikes) and c["dropped"] == 0,
          "%d spikes in the samples, outliers %d, dropped %d" % (len(spikes), c["outliers"], c["dropped"]))
    missed = []
    for ts in spikes:
        # The firmware's sample of that tick, then the row that holds it.
        n = next((i + 1 for i, t in enumerate(run.sample_t) if t >= ts), None)
        row = next((r for r in run.rows if n is not None and r["samples"] >= n), None)
        if row is None or not (row["flags"] & (fl.MG_SATURATED | fl.MG_GYRO_SATURATED)) or \
                not (row["flags"] & fl.MG_STALE):
            missed.append((ts, row and hex(row["flags"])))
    check("spikes: every row holding a spike is flagged", not missed, "unflagged %r" % missed[:5])
    clean = [r for r in run.between(F0, F1) if not (r["flags"] & fl.FLAGGED)]
    worst = max([fl.row_error(r)[0] for r in clean] or [0.0])
    check("spikes: rows without a spike stay accurate (spikes kept out of the filter)",
          len(clean) >= 5 and worst <= ACCURACY_DEG, "%d clean rows, worst angle error %.2f deg" % (len(clean), worst))

# ---- no_int -------------------------------------------------------------------
sc = fl.write_scenario("fk_no_int.csv", ["noise datasheet", "seed 11",
                                         "fault %g %g no_int" % (F0, F1)], KEYS)
# Both AutoRead and FIFO mode (which polls FIFO_COUNT while the pulse is
# missing, and goes back to the pulse when it returns).
for firmware, tag in BOTH:
    name = tag + "no_int"
    run = fl.FaultRun("fk_" + name.replace(" ", "_"), sc, END, firmware=firmware)
    if common(name, run, F1):
        window_flagged(name, run, "no_int", F1)
        c = last(run)
        n = window_samples()
        # FIFO mode: n + 1, a FIFO_COUNT poll started just before the pulse
        # returned may read the sample made as it did (the count and the
        # frames take about 0.5 ms of a 400 kHz bus).
        most = n + 1 if "fifo" in tag else n
        check(name + ": detected once, the window's samples polled",
              c["noint"] == 1 and 0.9 * n <= c["polled"] <= most and c["lost"] == 0 and c["dropped"] == 0,
              "noint %d polled %d (window %d samples) lost %d dropped %d" % (c["noint"], c["polled"], n,
                                                                             c["lost"], c["dropped"]))
        rows = run.between(F0 + LATENCY["no_int"] + fl.ROW_PERIOD_S, F1)
        worst = max([fl.row_error(r)[0] for r in rows] or [99.0])
        check(name + ": polled samples keep the estimate accurate", worst <= ACCURACY_DEG,
              "worst angle error %.2f deg in the window" % worst)

# ---- no INT wire at all ---------------------------------------------------------
# A board with only SDA and SCL wired: the pulse never comes, so every sample
# is polled. AutoRead polls INT_STATUS on the interrupt-driven TWI and
# reads the data in a burst started when DATA_RDY_INT is set: a sample that
# comes during the poll's address bytes sets the flag at once while its data
# wait for the STOP, which the burst after it reads (a burst that passed the
# previous sample on would be skipped as a repeat and flagged MG_STALE: 8 of
# 149 rows with an earlier one-burst poll). FIFO mode polls
# FIFO_COUNT: its frames must not be taken for pulses (that made it flap
# between polled and pulsed, inserting a held MG_STALE result for about
# every third sample and running t_ms 30 % ahead of the clock). So, in
# both: rows flagged MG_NO_INT and nothing of MG_BAD once settled, no
# repeat, every sample polled and taken, t_ms keeping time with the rows,
# the estimate as accurate as with the pulse.
sc = fl.write_scenario("fk_no_wire.csv", ["noise datasheet", "seed 11",
                                          "fault 0 %g no_int" % (END + 1)], KEYS)
for firmware, tag in BOTH:
    name = tag + "no INT wire"
    run = fl.FaultRun("fk_" + name.replace(" ", "_"), sc, END, firmware=firmware)
    if not check(name + ": ran", run.ok(), run.why()):
        continue
    c = last(run)
    rows = run.between(2.0, END)
    bad = [r for r in rows if (r["flags"] & fl.MG_BAD) or not (r["flags"] & fl.MG_NO_INT)]
    check(name + ": rows flagged MG_NO_INT only, once settled", len(rows) >= 100 and not bad,
          "%d rows, %d others, first %s" % (len(rows), len(bad), fl.describe(bad[0]) if bad else "-"))
    check(name + ": no sample read twice or lost, all polled",
          c["repeats"] == 0 and c["dropped"] == 0 and c["noint"] == 1 and c["polled"] >= c["samples"] - 10,
          "repeats %d dropped %d noint %d polled %d of %d" % (c["repeats"], c["dropped"], c["noint"],
                                                             c["polled"], c["samples"]))
    span = (rows[-1]["t_ms"] - rows[0]["t_ms"]) / 1000.0 if rows else 0.0
    took = rows[-1]["samples"] - rows[0]["samples"] if rows else 0
    check(name + ": a sample every period", rows and abs(took - span / T) <= 2,
          "%d samples in %.3f s of t_ms (%.0f periods)" % (took, span, span / T))
    clock = rows[-1]["t_row"] - rows[0]["t_row"] if rows else 0.0
    check(name + ": t_ms keeps time with the clock", rows and abs(span - clock) <= fl.ROW_PERIOD_S,
          "t_ms advanced %.3f s while the rows took %.3f s" % (span, clock))
    worst = max([fl.row_error(r)[0] for r in rows] or [99.0])
    check(name + ": the estimate as accurate as with the pulse", worst <= ACCURACY_DEG,
          "worst angle error %.2f deg" % worst)

# ---- no INT wire, and the part resets -----------------------------------------
# Re-initialised after a reset, the pipeline waits out the gyro's start-up
# (Warmup) until a sample comes; without the pulse none came, so it stayed
# there, every row held and MG_STALE, for good. Now the probe puts a part
# that answers into polled mode once the warm-up time is over, and counts
# polled mode's time from there (the 30 ms warm-up is longer than 10 T): one
# loss, one recovery, and good rows again, in both modes.
sc = fl.write_scenario("fk_no_wire_reset.csv", ["noise datasheet", "seed 5", "fault 0 %g no_int" % (END + 1),
                                                "fault %g %g reset" % (F0, F0 + 0.01)], KEYS)
for firmware, tag in BOTH:
    name = tag + "no INT wire, reset"
    run = fl.FaultRun("fk_" + name.replace(" ", "_").replace(",", ""), sc, END, firmware=firmware)
    if not check(name + ": ran", run.ok(), run.why()):
        continue
    c = last(run)
    check(name + ": counted once, lost and recovered once", c["resets"] == 1 and c["recoveries"] == 1
          and c["lost"] == 1, "resets %d recoveries %d lost %d" % (c["resets"], c["recoveries"], c["lost"]))
    rows = run.between(F0 + fl.RECOVERY_S, END)
    bad = [r for r in rows if (r["flags"] & fl.MG_BAD) or fl.row_error(r)[0] > ACCURACY_DEG]
    check(name + ": good polled rows from %.0f ms after the reset" % (fl.RECOVERY_S * 1e3),
          len(rows) >= 40 and not bad and all(r["flags"] & fl.MG_NO_INT for r in rows),
          "%d rows, %d bad, first %s" % (len(rows), len(bad), fl.describe(bad[0]) if bad else "-"))
    took = rows[-1]["samples"] - rows[0]["samples"] if rows else 0
    span = (rows[-1]["t_ms"] - rows[0]["t_ms"]) / 1000.0 if rows else 0.0
    check(name + ": a sample every period after it", rows and abs(took - span / T) <= 2,
          "%d samples in %.3f s of t_ms" % (took, span))

# ---- controls -------------------------------------------------------------------
sc = fl.write_scenario("fk_none.csv", ["noise datasheet", "seed 5"], KEYS)
run = fl.FaultRun("fk_none", sc, END)
if common("control", run, 2.0):
    c = last(run)
    moved = {k: c[k] for k in fl.COUNTERS if k != "samples" and c[k] != 0}
    check("control: no fault counter moves without a fault", not moved, "counters %r" % moved)
sc = fl.write_scenario("fk_quiet.csv", ["noise none"], [(0, 0, 0, 0, 0, 0, 0)])
run = fl.FaultRun("fk_quiet", sc, 3.0)
if check("noise-free: ran", run.ok(), run.why()):
    c = last(run)
    late = [r for r in run.between(2.0, 3.0) if r["flags"] & fl.FLAGGED]
    check("noise-free: identical samples are not taken for a freeze",
          c["repeats"] == 0 and c["freezes"] == 0 and not late,
          "repeats %d freezes %d flagged rows %d" % (c["repeats"], c["freezes"], len(late)))
finish()
