#!/usr/bin/python3
"""The sample path at 1 kHz (SMPLRT_DIV 0) under load, in the simulator.

Firmware: test/firmware/load.cpp and its variants (mk/load.mk). Each run
ends by itself: the firmware puts the sensor to sleep (no more samples),
drains the rest and prints `# end drdy=.. processed=.. dropped=..`.

What is checked, against the simulator (independent of the firmware):
  - the sensor's samples after begin(): `--load` samples= minus the
    `--samples` ticks before marker 4 (begin() returned);
  - no sample lost: processed equals that count (and dropped is 0) in the
    interrupt-driven mode (DLPF 1 and 4, 60 simulated s), at 500 Hz on a
    100 kHz bus (10 s: the bursts take 80 % of the bus) and in FIFO mode
    with the loop blocked for 50 ms every 500 ms;
  - rows: t_ms equals samples x 1 ms (one period per sample, in order),
    one row per 20 results, no MG_DROPPED;
  - losses are counted, never silent: interrupt-driven reads with 50 ms
    blocks (the 4-sample queue overflows) and FIFO mode with 200 ms blocks
    (2,400 bytes > 1024: overflow): processed + dropped equals the sensor's
    count (within 2 samples for the FIFO: a pulse during the reset), the
    dropped count matches the blocked time, MG_DROPPED flags a row after
    each block, and t_ms is (samples + dropped) x 1 ms (the lost periods
    are bridged: time does not fall behind);
  - CPU awake share (`--load`: awake / cycles), printed, and bounded.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import testlib  # noqa: E402
from testlib import check  # noqa: E402

F_CPU = 16e6
PERIOD_MS = 1            # SMPLRT_DIV 0, DLPF 1..6: 1 kHz (RM 4.2)
ROW_SAMPLES = 20         # the firmware's decimation: 50 rows a second
MG_DROPPED = 0x0100      # pipeline.h, written again on purpose
MG_STALE = 0x0400

# CPU awake share bound, percent of all cycles (begin() with its
# calibration included, about 1 % of a 60 s run). The target is
# 30 %; what stands between is the per-sample arithmetic (estimator,
# compensation, integrator: about 4,000 cycles of the 16,000 a 1 kHz
# sample period has) plus the driver's interrupt-driven burst and the
# pipeline's bookkeeping and fault rules. Measured today: see the printed
# values (about 50 % at DLPF 1, 48 % at DLPF 4); the bound sits a few points
# above, so that a regression fails. Tighten it as the work gets faster.
AWAKE_BOUND_PCT = 52.0
# FIFO mode: two transfers per read (FIFO_COUNT, then the frames), on the
# TWI interrupt like the burst reads, and more update() calls. Measured
# about 66 % (68 to 70 % with the 50 and 200 ms blocks; 73 to 78 % while
# the reads waited for the bus): see the printed values.
FIFO_AWAKE_BOUND_PCT = 75.0


# How long before marker 4 (begin() returned) the data-ready interrupt may
# already count: in FIFO mode fifoBegin()'s five register accesses follow
# INT_ENABLE, about 140 us each on the simulator's 400 kHz bus: 694 us
# measured (mpusim --vcd: INT_ENABLE written at 646.930 ms, marker 4 at
# 647.623 ms, build/load/fifo.elf). 800 us covers that and stays below one
# 1 kHz period, so at most one tick is ambiguous.
AMBIGUOUS_CYCLES = 12800


def load_root(name):
    if name == "load":
        return os.path.join(testlib.BUILD, "firmware", "load.elf")
    return os.path.join(testlib.BUILD, "load", name + ".elf")


def scenario():
    # Flat and still with the datasheet's noise (its bandwidth follows the
    # DLPF setting), so every sample differs as on a real part. The part's
    # clock 0.1 % fast (PS 6.6: the gyro PLL is within 1 %), as no two real
    # clocks agree: its samples then slide against the AVR's 1 ms timer
    # once a second, and the awake share is the mean over every phase. With
    # both clocks exact the phase that begin() left held for the whole run,
    # and moving the code by 12 bytes moved the share from 47.9 to 49.8 %.
    path = testlib.tmp("load-still-noise.csv")
    with open(path, "w") as f:
        f.write("#! noise datasheet\n#! seed 5\n#! clock_ppm 1000\nt,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n")
    return path


class LoadRun:
    def __init__(self, name, seconds):
        self.name = name
        self.markers = testlib.tmp("load-%s.markers.csv" % name)
        self.samples = testlib.tmp("load-%s.samples.csv" % name)
        self.rc, self.out, self.err = testlib.mpusim(
            load_root(name), "--scenario", scenario(), "--seconds", seconds, "--load", "--markers", self.markers,
            "--samples", self.samples, timeout=600)
        self.load = {}
        for line in self.err.splitlines():
            if line.startswith("load:"):
                self.load = {k: int(v) for k, v in
                             (t.split("=") for t in line.split()[1:])}
        self.end = {}
        self.rows = []
        header = None
        ended = False
        for line in self.out.splitlines():
            if line.startswith("# end"):
                self.end = {k: int(v) for k, v in (t.split("=") for t in line.split()[2:])}
                ended = True
                continue
            if not line or line.startswith("#"):
                continue
            if header is None:
                header = line.split(",")
                continue
            vals = line.split(",")
            if len(vals) == len(header) and not ended:
                self.rows.append({k: int(v) for k, v in zip(header, vals)})
        # Marker 4: begin() returned; marker 5: the sensor was put to sleep.
        self.mark = {}
        with open(self.markers) as f:
            next(f)
            for line in f:
                c, v = line.strip().split(",")
                self.mark.setdefault(int(v), int(c))
        ticks = []
        with open(self.samples) as f:
            next(f)
            for line in f:
                ticks.append(round(float(line.split(",", 1)[0]) * F_CPU))
        t4 = self.mark.get(4, 0)
        self.before = sum(1 for t in ticks if t < t4)
        # A tick just before marker 4 could belong to either side (basic()).
        self.ambiguous = [t for t in ticks if t4 - AMBIGUOUS_CYCLES <= t < t4]
        self.amb = len(self.ambiguous)
        self.after = self.load.get("samples", 0) - self.before

    def basic(self):
        n = self.name
        check("%s: runs and stops itself" % n, self.rc == 0 and bool(self.end) and 6 in self.mark,
              "rc=%d end=%r stderr=%s" % (self.rc, self.end, self.err[-300:]))
        check("%s: --load line and samples file agree" % n,
              self.load.get("samples", -1) > 0 and self.before > 0,
              "load=%r before=%d" % (self.load, self.before))
        # begin() switches the data-ready interrupt on (and in FIFO mode
        # then the FIFO) shortly before it returns (marker 4): a tick in
        # between may be the firmware's although it falls before the
        # marker. The sensor's count after begin() is therefore exact up to
        # the ticks of the last AMBIGUOUS_CYCLES before the marker
        # (self.amb), which may fall on either side.
        drdy = self.end.get("drdy", -1)
        lo, hi = self.after % 65536, (self.after + self.amb) % 65536
        check("%s: data-ready count equals the sensor's samples after begin()" % n,
              lo <= drdy <= hi,
              "drdy=%r sensor after begin=%d (+%d ticks within 250 us before marker 4 at %d: %r)"
              % (drdy, self.after, self.amb, self.mark.get(4, 0), self.ambiguous))

    def awake_pct(self):
        return 100.0 * self.load.get("awake", 0) / max(1, self.load.get("cycles", 1))


def no_loss(r, bound, period_ms=PERIOD_MS):
    n = r.name
    r.basic()
    e = r.end
    check("%s: processed equals the sensor's samples after begin()" % n,
          r.after <= e.get("processed", -1) <= r.after + r.amb,
          "processed=%r sensor=%d (+%d just before marker 4; load %r, %d before begin)"
          % (e.get("processed"), r.after, r.amb, r.load, r.before))
    check("%s: zero dropped, zero errors" % n, e.get("dropped") == 0 and e.get("errors") == 0,
          "end=%r" % e)
    bad_t = [(x["t_ms"], x["samples"]) for x in r.rows if x["t_ms"] != x["samples"] * period_ms]
    check("%s: every row's t_ms is samples x %d ms" % (n, period_ms), r.rows and not bad_t,
          "%d rows, first bad (t_ms, samples) %r" % (len(r.rows), bad_t[:3]))
    steps = [b["samples"] - a["samples"] for a, b in zip(r.rows, r.rows[1:])]
    check("%s: one row per %d samples" % (n, ROW_SAMPLES),
          steps and all(s == ROW_SAMPLES for s in steps),
          "steps seen %r" % sorted(set(steps)))
    flagged = [x["t_ms"] for x in r.rows if x["flags"] & (MG_DROPPED | MG_STALE)]
    check("%s: no row flagged MG_DROPPED or MG_STALE" % n, not flagged,
          "rows at t_ms %r" % flagged[:5])
    pct = r.awake_pct()
    print("# %s: awake %.1f %% of %d cycles (awake=%d), %d samples"
          % (n, pct, r.load.get("cycles", 0), r.load.get("awake", 0), r.after))
    check("%s: awake <= %.0f %% (issue target 30 %%)" % (n, bound), pct <= bound,
          "awake %.2f %%" % pct)


def losses_counted(r, slack):
    """What every lossy run must show: processed + dropped equals the
    sensor's count (within slack), and the rows flag each loss. Returns
    the rows flagged MG_DROPPED."""
    n = r.name
    r.basic()
    e = r.end
    total = e.get("processed", 0) + e.get("dropped", 0)
    check("%s: processed + dropped equals the sensor's samples (within %d)" % (n, slack),
          -slack <= total - r.after <= slack + r.amb,
          "processed=%r dropped=%r sum=%d sensor=%d"
          % (e.get("processed"), e.get("dropped"), total, r.after))
    # Where a drop was flagged the row's dropped counter moved, and nowhere else.
    silent = [b["t_ms"] for a, b in zip(r.rows, r.rows[1:])
              if b["dropped"] != a["dropped"] and not b["flags"] & MG_DROPPED]
    check("%s: every increase of the dropped count is flagged" % n, not silent,
          "unflagged at t_ms %r" % silent[:5])
    return [x["t_ms"] for x in r.rows if x["flags"] & MG_DROPPED]


def counted_loss(r, blocks, block_ms, slack):
    n = r.name
    flagged = losses_counted(r, slack)
    e = r.end
    # Each block of block_ms at 1 kHz makes block_ms samples; the loop
    # could keep at most `keep` of them (the 4-sample queue; the FIFO's 84
    # frames, but an overflow resets it all).
    # _delay_ms counts CPU cycles, so the interrupts taken during a block
    # (the bursts of the interrupt-driven mode) stretch it: up to 30 %.
    lo = blocks * (block_ms - 90)
    hi = int(blocks * block_ms * 1.3)
    check("%s: dropped matches %d blocks of %d ms" % (n, blocks, block_ms),
          lo <= e.get("dropped", -1) <= hi, "dropped=%r, expected %d..%d" % (e.get("dropped"), lo, hi))
    check("%s: MG_DROPPED on a row after each block" % n, len(flagged) >= blocks,
          "%d flagged rows for %d blocks" % (len(flagged), blocks))
    # The lost periods still pass (MPU6050Gravity::bridgeGap): t_ms counts
    # the samples the sensor made, not only those that got through. A row's
    # dropped count is read after its sample was taken, and may already hold
    # losses that the next sample bridges: up to the queue's 4 samples.
    behind = [((x["samples"] + x["dropped"]) * PERIOD_MS - x["t_ms"], x["t_ms"]) for x in r.rows]
    bad_t = [b for b in behind if not 0 <= b[0] <= 4 * PERIOD_MS]
    check("%s: every row's t_ms is (samples + dropped) x %d ms, up to 4 samples behind" % (n, PERIOD_MS),
          r.rows and not bad_t, "%d rows, first bad (ms behind, t_ms) %r" % (len(r.rows), bad_t[:3]))
    check("%s: the final row's t_ms is (samples + dropped) x %d ms" % (n, PERIOD_MS),
          r.rows and behind[-1][0] == 0, "final row %r ms behind" % (behind[-1:],))
    print("# %s: processed=%d dropped=%d sensor=%d awake %.1f %%"
          % (n, e.get("processed", 0), e.get("dropped", 0), r.after, r.awake_pct()))


def main():
    # 60 simulated seconds at 1 kHz, DLPF 1 (188 Hz) and DLPF 4 (20 Hz).
    for name in ("load", "dlpf4"):
        no_loss(LoadRun(name, 62), AWAKE_BOUND_PCT)
    # FIFO mode, the loop free, then blocked 50 ms every 500 ms (10 s).
    no_loss(LoadRun("fifo", 7), FIFO_AWAKE_BOUND_PCT)
    no_loss(LoadRun("fifo_block50", 12), FIFO_AWAKE_BOUND_PCT)
    # 500 Hz on a 100 kHz bus: a burst is about 1.6 ms of the 2 ms period,
    # so the health check's reads have no room between two bursts (they
    # cost a sample every 25 when they ran there).
    no_loss(LoadRun("bus100", 12), AWAKE_BOUND_PCT, period_ms=2)
    # Losses counted: 200 ms blocks in FIFO mode (overflow), 50 ms blocks
    # with the interrupt-driven reads (queue of 4). Blocks start 1 s apart
    # (0.5 s) after begin(); the run is 10 s (5 s).
    counted_loss(LoadRun("fifo_block200", 12), 9, 200, 2)
    counted_loss(LoadRun("auto_block50", 7), 9, 50, 0)
    testlib.finish()


if __name__ == "__main__":
    main()
