#!/usr/bin/python3
"""Cycle benchmark: run a benchmark firmware in build/mpusim --markers and
summarise the marker brackets per stage.

Marker protocol: the firmware prints a line "stage ID NAME" for every stage
on its UART and brackets each measured call with a GPIOR0 write of ID before
and of 0 after. Consecutive (ID, 0) marker pairs give one sample each (cycles
between the two writes). The stage named "empty" brackets nothing: its
minimum is the cost of the bracket itself and is subtracted from every
sample of the other stages.

Usage: bench.py [--out build/bench.csv] [--size OBJ ...] [--size-other OBJ ...]
                FIRMWARE.elf [...]
Writes CSV "stage,min_cycles,mean_cycles,max_cycles"; with --size, also the
rows compensation_flash_bytes (text + data) and compensation_ram_bytes
(data + bss) of the given objects, from avr-size: the objects the
compensation links (fixed_point.o, compensation.o; libgcc and avr-libc
helpers not included); with --size-other, the row math_other_flash_bytes of
the rest of the math that the compensation does not link (the
single-value sin/cos and fxRsqrt, atan2, saturation, projections), so that
the split hides nothing.
"""
import csv
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MPUSIM = os.path.join(ROOT, "build", "mpusim")


class BenchError(Exception):
    pass


def run_firmware(elf, markers_path, seconds=120):
    p = subprocess.run([MPUSIM, "--seconds", str(seconds), "--markers", markers_path, elf],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=600)
    if p.returncode != 0:
        raise BenchError("%s: mpusim exit %d: %s" % (elf, p.returncode, p.stderr.decode("latin-1").strip()))
    return p.stdout.decode("latin-1")


def parse_stages(uart_text, elf):
    stages = {}
    for n, line in enumerate(uart_text.splitlines(), 1):
        if not line.startswith("stage "):
            continue
        parts = line.split()
        if len(parts) != 3 or not parts[1].isdigit():
            raise BenchError("%s: UART line %d: malformed stage line %r" % (elf, n, line))
        sid = int(parts[1])
        if sid == 0 or sid > 255 or sid in stages:
            raise BenchError("%s: UART line %d: bad or repeated stage id %d" % (elf, n, sid))
        stages[sid] = parts[2]
    if not stages:
        raise BenchError("%s: no 'stage ID NAME' line on the UART" % elf)
    return stages


def parse_markers(path, stages, elf):
    """Samples per stage id: cycles between a write of ID and the next write of 0."""
    samples = {sid: [] for sid in stages}
    with open(path) as f:
        rows = list(csv.reader(f))
    if not rows or rows[0] != ["cycle", "value"]:
        raise BenchError("%s: missing header 'cycle,value'" % path)
    open_id, open_cycle = None, None
    for n, row in enumerate(rows[1:], 2):
        if len(row) != 2:
            raise BenchError("%s:%d: expected cycle,value" % (path, n))
        cycle, value = int(row[0]), int(row[1])
        if value != 0:
            if value not in stages:
                raise BenchError("%s:%d: marker %d has no 'stage' line in %s" % (path, n, value, elf))
            if open_id is not None:
                raise BenchError("%s:%d: marker %d opened while %d is still open" % (path, n, value, open_id))
            open_id, open_cycle = value, cycle
        else:
            if open_id is None:
                raise BenchError("%s:%d: marker 0 without an open stage" % (path, n))
            samples[open_id].append(cycle - open_cycle)
            open_id = None
    if open_id is not None:
        raise BenchError("%s: stage %d left open at the end" % (path, open_id))
    return samples


def summarise(stages, samples, elf):
    empty = [sid for sid, name in stages.items() if name == "empty"]
    if len(empty) != 1 or not samples[empty[0]]:
        raise BenchError("%s: needs exactly one measured stage named 'empty'" % elf)
    overhead = min(samples[empty[0]])
    out = []
    for sid in sorted(stages):
        if sid == empty[0]:
            continue
        s = samples[sid]
        if not s:
            raise BenchError("%s: stage %d %s has no sample" % (elf, sid, stages[sid]))
        c = [v - overhead for v in s]
        out.append((stages[sid], min(c), sum(c) / len(c), max(c), len(c)))
    return out, overhead


def avr_size(objs):
    p = subprocess.run(["avr-size"] + objs, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if p.returncode != 0:
        raise BenchError("avr-size: %s" % p.stderr.decode().strip())
    text = data = bss = 0
    for line in p.stdout.decode().splitlines()[1:]:
        f = line.split()
        text += int(f[0]); data += int(f[1]); bss += int(f[2])
    return text + data, data + bss


def bench(elfs, size_objs=None, tmpdir=None, other_objs=None):
    """Rows (name, min, mean, max, count) of every stage of every firmware."""
    tmpdir = tmpdir or os.path.join(ROOT, "build", "bench-tmp")
    os.makedirs(tmpdir, exist_ok=True)
    rows = []
    for elf in elfs:
        mpath = os.path.join(tmpdir, os.path.basename(elf) + ".markers.csv")
        uart = run_firmware(elf, mpath)
        stages = parse_stages(uart, elf)
        samples = parse_markers(mpath, stages, elf)
        r, _ = summarise(stages, samples, elf)
        rows += r
    if size_objs:
        flash, ram = avr_size(size_objs)
        rows.append(("compensation_flash_bytes", flash, flash, flash, 1))
        rows.append(("compensation_ram_bytes", ram, ram, ram, 1))
    if other_objs:
        flash, _ = avr_size(other_objs)
        rows.append(("math_other_flash_bytes", flash, flash, flash, 1))
    return rows


def main(argv):
    out = os.path.join(ROOT, "build", "bench.csv")
    size_objs, other_objs, elfs = [], [], []
    i = 0
    while i < len(argv):
        a = argv[i]
        if a == "--out" and i + 1 < len(argv):
            out = argv[i + 1]; i += 2
        elif a in ("--size", "--size-other"):
            dest = size_objs if a == "--size" else other_objs
            i += 1
            while i < len(argv) and argv[i].endswith(".o"):
                dest.append(argv[i]); i += 1
        elif a.startswith("-"):
            sys.stderr.write("bench.py: unknown option %s\n" % a); return 2
        else:
            elfs.append(a); i += 1
    if not elfs:
        sys.stderr.write(__doc__); return 2
    try:
        rows = bench(elfs, size_objs, other_objs=other_objs)
    except BenchError as e:
        sys.stderr.write("bench.py: %s\n" % e)
        return 1
    with open(out, "w") as f:
        f.write("stage,min_cycles,mean_cycles,max_cycles\n")
        for name, mn, mean, mx, _ in rows:
            f.write("%s,%d,%.1f,%d\n" % (name, mn, mean, mx))
    print("%-28s %10s %10s %10s %6s" % ("stage", "min", "mean", "max", "n"))
    for name, mn, mean, mx, n in rows:
        print("%-28s %10d %10.1f %10d %6d" % (name, mn, mean, mx, n))
    print("wrote %s" % os.path.relpath(out, ROOT))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
