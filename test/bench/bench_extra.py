#!/usr/bin/python3
"""Rows of build/bench.csv that are not marker brackets around a call:

- read_sample: CPU cycles in the TWI interrupt handler for one 14-byte
  read, bus wait excluded (the handler bodies, bracketed by GPIOR0 markers
  in build/firmware/drv_isrcycles.elf, plus the entry and exit cost of each
  of the 19 interrupts, counted from the handler's disassembly as in
  test/driver/test_isrcycles.py, plus 4 cycles of interrupt response and 3
  of the vector jump per interrupt, which simavr does not charge);
- flash_bytes, ram_bytes: the smallest sketch that uses the pipeline
  (test/bench/sketches/MinimalPipeline), as arduino-builder reports them for
  arduino:avr:uno with the Arduino core and Serial.

Usage: bench_extra.py [--out build/bench.csv]. Rows with the same stage
names are replaced; the others are kept.
"""
import csv
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.path.join(ROOT, "build")
ELF = os.path.join(BUILD, "firmware", "drv_isrcycles.elf")
COST = {"push": 2, "pop": 2, "in": 1, "out": 1, "eor": 1, "ldi": 1, "clr": 1, "reti": 4}


def fail(msg):
    sys.exit("bench_extra.py: " + msg)


def read_sample():
    markers = os.path.join(BUILD, "bench-isr-markers.csv")
    p = subprocess.run([os.path.join(BUILD, "mpusim"), "--markers", markers, "--seconds", "5", ELF],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if p.returncode != 0:
        fail("%s: mpusim exit %d: %s" % (ELF, p.returncode, p.stderr.decode().strip()))
    dis = subprocess.run(["avr-objdump", "-d", ELF], stdout=subprocess.PIPE).stdout.decode()
    m = re.search(r"<__vector_24>:\n(.*?)reti", dis, re.S)
    if not m:
        fail("no __vector_24 in %s" % ELF)
    lines = [l for l in m.group(1).splitlines() if l.count("\t") >= 2 and l.split("\t")[2].strip()]
    idx = [k for k, l in enumerate(lines) if "out\t0x1e" in l]
    pro, epi = lines[:idx[0] - 1], lines[idx[-1] + 1:]
    unknown = [l for l in pro + epi if l.split("\t")[2].split()[0] not in COST]
    if unknown:
        fail("instructions without a known cost in the handler's entry/exit: %r" % unknown)
    overhead = sum(COST[l.split("\t")[2].split()[0]] for l in pro + epi) + 4 + 4 + 3
    reads, cur, entries, body, t_in = [], False, 0, 0, None
    with open(markers) as f:
        next(f)
        for line in f:
            c, v = (int(x) for x in line.strip().split(","))
            if v == 3:
                cur, entries, body = True, 0, 0
            elif v == 4 and cur:
                reads.append((entries, body))
                cur = False
            elif v == 0xE1:
                t_in = c
            elif v == 0xE0 and t_in is not None:
                if cur:
                    entries += 1
                    body += c - t_in
                t_in = None
    if not reads or any(e != 19 for e, _ in reads):
        fail("expected 14-byte reads of 19 interrupts each, got %r" % sorted(set(e for e, _ in reads)))
    totals = [b + 19 * overhead for _, b in reads]
    return ("read_sample", min(totals), sum(totals) / float(len(totals)), max(totals))


def sketch_size():
    out = os.path.join(BUILD, "bench-sketch")
    p = subprocess.run([os.path.join(ROOT, "mk", "arduino-build.sh"),
                        os.path.join(ROOT, "test", "bench", "sketches", "MinimalPipeline"), out],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    text = p.stdout.decode("latin-1")
    fl = re.search(r"Sketch uses (\d+) bytes", text)
    ram = re.search(r"Global variables use (\d+) bytes", text)
    if p.returncode != 0 or not fl or not ram:
        fail("MinimalPipeline did not build:\n" + text[-2000:])
    f, r = int(fl.group(1)), int(ram.group(1))
    return [("flash_bytes", f, f, f), ("ram_bytes", r, r, r)]


def main():
    out = os.path.join(BUILD, "bench.csv")
    if len(sys.argv) == 3 and sys.argv[1] == "--out":
        out = sys.argv[2]
    elif len(sys.argv) != 1:
        fail("usage: bench_extra.py [--out FILE]")
    rows = [read_sample()] + sketch_size()
    kept = []
    if os.path.exists(out):
        with open(out) as f:
            kept = [r for r in csv.reader(f)][1:]
    names = set(r[0] for r in rows)
    with open(out, "w") as f:
        f.write("stage,min_cycles,mean_cycles,max_cycles\n")
        for r in kept:
            if r and r[0] not in names:
                f.write(",".join(r) + "\n")
        for name, lo, mean, hi in rows:
            f.write("%s,%d,%.1f,%d\n" % (name, lo, mean, hi))
    for name, lo, mean, hi in rows:
        print("%-34s %8d %10.1f %10d" % (name, lo, mean, hi))


main()
