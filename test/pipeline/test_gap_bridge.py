#!/usr/bin/python3
"""Lost samples do not lose time: the 1 m move of test_displacement with a
loop that blocks for 20 ms after every row (pipeline_block.cpp), so that the
4-sample queue overflows and about 6 samples of every 16 are lost (counted,
MG_DROPPED). The sample after a gap bridges it (MPU6050Gravity::
bridgeGap: time goes on by the lost periods, and the integrator holds that
sample's acceleration over them), so:
  - t_ms keeps the sensor's time: within 12 ms of the simulated time at
    every row (the queue holds 8 ms: a row's sample is taken up to that
    late), where counting only the samples taken would fall 37 % behind;
  - the displacement is still within 100 mm of the true 1 m, and the
    velocity mid-way within 10 % of the truth.
The same in FIFO mode with 250 ms blocks (pipeline_block_fifo.cpp: the FIFO
overflows at every block, about 125 samples lost, more than the 64 periods
the integrator bridges, so time alone goes on past them) and a loop that
also reads result() whenever update() returns false, between an overflow
and the next frame: t_ms is (samples + dropped) x 2 ms on every row and
within 2 ms a block of the simulated time.
And the blocked loop through a fault: the part absent for 0.6 s (lost,
held results, restored): t_ms is (samples + dropped + stale) x 2 ms on
every row (up to one sample behind: a row's dropped count may hold a loss
the next sample bridges), so the held results of the Lost
spell and the losses after it are neither counted twice nor cancelled
against each other, and droppedSamples() never goes down."""
import bisect
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check
import testlib
import pipeline_run as pr
import move_scenario as ms

MG_DROPPED = 0x0100
PERIOD_MS = 2   # the default configuration: 500 Hz
path = ms.write("move1m-gaps.csv")
run = pr.Run("pipeline_block.elf", path, ms.END)
rows = run.good()
check("gaps: firmware ran", run.rc == 0 and len(rows) > 100, "rc=%d, %d rows" % (run.rc, len(rows)))
final = rows[-1]
lost_share = final["dropped"] / float(final["samples"] + final["dropped"])
print("# gaps: %d samples taken, %d lost (%.1f %%), %d rows flagged MG_DROPPED" %
      (final["samples"], final["dropped"], 100 * lost_share, sum(1 for r in rows if r["flags"] & MG_DROPPED)))
check("gaps: the blocked loop loses samples (over 25 %)", lost_share > 0.25, "%.3f" % lost_share)
check("gaps: every row after a gap is flagged MG_DROPPED",
      all(r["flags"] & MG_DROPPED for r in rows[1:] if r["dropped"] != rows[rows.index(r) - 1]["dropped"]))

# t_ms against the simulated time of the row's sample (its marker).
first = rows[0]
worst = max(rows, key=lambda r: abs((r["t_ms"] - first["t_ms"]) - 1000.0 * (r["t_sim"] - first["t_sim"])))
lag = (worst["t_ms"] - first["t_ms"]) - 1000.0 * (worst["t_sim"] - first["t_sim"])
print("# gaps: t_ms off the simulated time by %.1f ms at worst (t_sim %.3f s)" % (lag, worst["t_sim"]))
check("gaps: t_ms within 12 ms of the simulated time", abs(lag) <= 12.0,
      "%.1f ms at t_sim %.3f s" % (lag, worst["t_sim"]))

x = ms.true_distance(run.truth_path)
err_mm = final["pos_x"] - x * 1000.0
print("# gaps: pos_x %d mm against %.1f mm (error %.1f mm)" % (final["pos_x"], x * 1000, err_mm))
check("gaps: final position error <= 100 mm", abs(err_mm) <= 100.0, "%.1f mm" % err_mm)
# Velocity mid-way against the truth's at the time of each row's sample.
motion = ms.true_motion(run.truth_path)
times = [m[0] for m in motion]
mid = [r for r in rows if ms.T0 + 0.7 <= r["t_sim"] <= ms.T0 + 1.3]
pairs = [(r["vel_x"], 1000.0 * motion[max(0, bisect.bisect_right(times, r["t_sim"]) - 1)][1]) for r in mid]
worst_v = max((abs(v - t) / t for v, t in pairs), default=1.0)
print("# gaps: vel_x mid-way (mm/s, firmware/truth) %s" % " ".join("%d/%.0f" % p for p in pairs))
check("gaps: velocity mid-way within 10 % of the truth", pairs and worst_v <= 0.10, "%.3f" % worst_v)

# FIFO mode, overflows, result() read between an overflow and the next frame.
fifo = pr.Run("pipeline_block_fifo.elf", path, ms.END)
frows = fifo.good()
check("fifo gaps: firmware ran", fifo.rc == 0 and len(frows) > 10, "rc=%d, %d rows" % (fifo.rc, len(frows)))
blocks = sum(1 for a, b in zip(frows, frows[1:]) if b["dropped"] != a["dropped"])
if frows:
    last = frows[-1]
    print("# fifo gaps: %d samples taken, %d lost in %d overflows" % (last["samples"], last["dropped"], blocks))
check("fifo gaps: the FIFO overflows at the blocks (over 60 lost each)",
      blocks >= 10 and frows[-1]["dropped"] > 60 * blocks, "%d overflows" % blocks)
bad = [(r["t_ms"], r["samples"], r["dropped"]) for r in frows if r["t_ms"] != (r["samples"] + r["dropped"]) * PERIOD_MS]
check("fifo gaps: every row's t_ms is (samples + dropped) x %d ms" % PERIOD_MS, frows and not bad,
      "first bad (t_ms, samples, dropped) %r" % bad[:3])
f0 = frows[0]
off = [((r["t_ms"] - f0["t_ms"]) - 1000.0 * (r["t_sim"] - f0["t_sim"]), r["t_sim"]) for r in frows]
worst_f = max(off, key=lambda o: abs(o[0]))
print("# fifo gaps: t_ms off the simulated time by %.1f ms at worst (t_sim %.3f s)" % worst_f)
check("fifo gaps: t_ms within %d ms a block of the simulated time" % PERIOD_MS,
      abs(worst_f[0]) <= PERIOD_MS * (blocks + 1), "%.1f ms at t_sim %.3f s, %d blocks" % (worst_f + (blocks,)))

# The blocked loop through a fault: Lost, held results, restore, losses.
fault = pr.write_scenario("still-absent.csv", ["noise datasheet", "seed 5", "fault 3.2 3.8 absent"],
                          [(0, 0, 0, 0, 0, 0, 0), (6, 0, 0, 0, 0, 0, 0)])
frun = pr.Run("pipeline_block.elf", fault, 6)
rr = frun.rows
check("fault gaps: firmware ran, lost the part and restored it",
      frun.rc == 0 and rr and rr[-1]["lost"] >= 1 and rr[-1]["recoveries"] >= 1,
      "rc=%d, last row %r" % (frun.rc, rr[-1] if rr else None))
behind = [((r["samples"] + r["dropped"] + r["stale"]) * PERIOD_MS - r["t_ms"], r["t_ms"]) for r in rr]
bad = [b for b in behind if not 0 <= b[0] <= PERIOD_MS]
check("fault gaps: every row's t_ms is (samples + dropped + stale) x %d ms, up to 1 sample behind" % PERIOD_MS,
      rr and not bad, "first bad (ms behind, t_ms) %r" % bad[:3])
down = [(a["dropped"], b["dropped"], b["t_ms"]) for a, b in zip(rr, rr[1:]) if b["dropped"] < a["dropped"]]
check("fault gaps: droppedSamples() never goes down (also while Lost)", rr and not down,
      "first (before, after, t_ms) %r" % down[:3])
testlib.finish()
