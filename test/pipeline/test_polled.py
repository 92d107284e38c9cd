#!/usr/bin/python3
"""Without the INT wire the sketch keeps the CPU: the pipeline's polls of
INT_STATUS and the bursts they start run on the interrupt-driven TWI, so no
update() call waits for the bus (test/firmware/pipeline_polled.cpp: 1 kHz,
a loop of update() and 1,000 cycles of its own work for 2 s).

Run twice on the same still, noisy part: with the pulse (the reference) and
with no pulse at all (scenario fault no_int over the whole run). Without
the pulse:
- every sample the part made is taken, polled, none twice (no repeat),
  none dropped, no held result;
- no update() call that returns false lasts longer than 100 us (measured:
  73 us, and 61 us with the pulse: interrupts that meet the call; the test
  prints both. A blocking poll waits for its 15-byte read: about 410 us
  on a 400 kHz bus);
- the sketch's work gets at least 30 % of the CPU (measured 34.9 %;
  blocking polls, when they were measured on simavr's own faster bus
  timing, left it 13.3 %), and at least 70 % of what it gets with the
  pulse (49.6 %): polls cost interrupt cycles, not waits;
- the bus carries at most 2.5 INT_STATUS polls and exactly one burst per
  sample (mpusim --vcd, one simulated second: 1.82 polls measured), the
  figure the README's bus time for boards without the wire rests on.
And the pulse leaving and coming back, 50 times a run (test/firmware/
pipeline.elf, the fault tests' firmware, at its 500 Hz: no pulse for 50 ms
every 150 ms, each window a little longer than the one before, by 0.37 ms
times the run's number, 1, 2, 3 or 5, so the pulse returns at every phase
of the polls): every loss of the pulse is found (noint 50), and neither a pulse
back in the middle of a poll nor a pulse during a poll's INT_STATUS read is
taken for a fault: no bus error, no dropped sample (before those were
handled, such runs counted 3 to 6 bus errors, and run 5 a dropped sample,
none of them real).
The figures of the first two runs are printed.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, kv_lines, tmp  # noqa: E402

CYCLES = 2.0 * 16e6      # the measured window
UNIT = 1000              # cycles of work per loop pass
RATE_HZ = 1000


def run(tag, directives, vcd=None):
    sc = tmp("polled_%s.csv" % tag)
    with open(sc, "w") as f:
        for d in directives:
            f.write("#! %s\n" % d)
        f.write("t,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n")
    opts = ["--vcd", vcd] if vcd else []
    rc, out, err = mpusim("pipeline_polled.elf", "--scenario", sc, "--seconds", "4", *opts)
    d = {}
    for x in kv_lines(out):
        d.update(x)
    ok = rc == 0 and d.get("done") == "1" and d.get("begin") == "Ok"
    check(tag + ": ran", ok, "rc=%d out=%r err=%r" % (rc, out[-300:], err[-300:]))
    return {k: int(v) for k, v in d.items() if k != "begin" and v.lstrip("-").isdigit()} if ok else None


# The part's clock 0.1 % fast, as in test/load/test_load.py: the CPU shares
# are means over every phase of the samples against the AVR's timer.
base = ["noise datasheet", "seed 3", "clock_ppm 1000"]
wired = run("pulse", base)
VCD = tmp("polled_no_wire.vcd")
polled = run("no_wire", base + ["fault 0 100 no_int"], VCD)


def register_reads(path, t0_s, t1_s):
    """Register addresses written after SLA+W to 0x68 between t0 and t1 (s):
    {register: count}. The VCD has the address on D and each byte on E."""
    counts, t, after_sla = {}, 0, False
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                t = int(line[1:])
            elif line.endswith(" D\n"):
                after_sla = int(line[1:-3], 2) == 0xD0
            elif line.endswith(" E\n") and after_sla:
                after_sla = False
                if t0_s * 1e9 <= t < t1_s * 1e9:
                    reg = int(line[1:-3], 2)
                    counts[reg] = counts.get(reg, 0) + 1
    return counts
if wired and polled:
    share_w = wired["units"] * UNIT / CYCLES
    share_p = polled["units"] * UNIT / CYCLES
    print("# with the pulse: sketch %.1f %% of the CPU, longest update() without a result %d us" %
          (100 * share_w, wired["max_false_us"]))
    print("# without it: sketch %.1f %% of the CPU, longest update() without a result %d us" %
          (100 * share_p, polled["max_false_us"]))
    check("pulse: every sample taken by the pulse", wired["state"] == 1 and wired["polled"] == 0 and
          abs(wired["samples"] - 2 * RATE_HZ) <= 2, str(wired))
    check("no wire: polled mode, every sample taken once",
          polled["state"] == 2 and abs(polled["samples"] - 2 * RATE_HZ) <= 2 and
          polled["polled"] == polled["samples"] and polled["repeats"] == 0 and
          polled["dropped"] == 0 and polled["stale"] == 0, str(polled))
    check("no wire: no update() call waits for the bus", polled["max_false_us"] <= 100,
          "longest call without a result: %d us" % polled["max_false_us"])
    check("no wire: the sketch keeps at least 30 % of the CPU", share_p >= 0.30,
          "%.1f %%" % (100 * share_p))
    check("no wire: at least 70 % of what it keeps with the pulse", share_p >= 0.70 * share_w,
          "%.1f %% against %.1f %%" % (100 * share_p, 100 * share_w))
    regs = register_reads(VCD, 2.0, 3.0)
    polls, bursts = regs.get(0x3A, 0), regs.get(0x3B, 0)
    print("# no wire, 2..3 s: %d INT_STATUS polls, %d bursts" % (polls, bursts))
    check("no wire: one burst a sample", abs(bursts - RATE_HZ) <= 1, "%d bursts in 1 s" % bursts)
    check("no wire: at most 2.5 polls a sample", bursts and polls <= 2.5 * bursts,
          "%d polls for %d bursts" % (polls, bursts))

# The pulse leaves and comes back, 60 times a run.
def last_row(text):
    lines = text.splitlines()
    header = [l for l in lines if l.startswith("t_ms,")]
    if not header:
        return None
    keys = header[0].split(",")
    rows = [l.split(",") for l in lines if l[:1].isdigit() and len(l.split(",")) == len(keys)]
    return dict(zip(keys, (int(v) for v in rows[-1]))) if rows else None


for k in (1, 2, 3, 5):
    sc = tmp("polled_flap%d.csv" % k)
    with open(sc, "w") as f:
        f.write("#! noise datasheet\n#! seed %d\n" % k)
        for i in range(50):
            t0 = 2.0 + 0.15 * i
            f.write("#! fault %.5f %.5f no_int\n" % (t0, t0 + 0.05 + 0.00037 * i * k))
        f.write("t,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n")
    rc, out, err = mpusim("pipeline.elf", "--scenario", sc, "--seconds", "10")
    last = last_row(out)
    tag = "pulse back and forth, run %d" % k
    check(tag + ": ran", rc == 0 and last is not None, "rc=%d err=%r" % (rc, err[-200:]))
    if last:
        check(tag + ": every loss of the pulse found", last["noint"] == 50, "noint %d" % last["noint"])
        check(tag + ": no bus error, no dropped sample", last["errors"] == 0 and last["dropped"] == 0,
              "errors %d dropped %d" % (last["errors"], last["dropped"]))
finish()
