#!/usr/bin/python3
"""Sum an `mpusim --profile` file by function.

usage: tools/profile.py FIRMWARE.elf PROFILE.csv [--top N] [--per COUNT]

Reads the function symbols (text, with sizes) of the ELF with avr-nm and
prints, for the N functions with the most awake cycles, the cycles and
their share of the total; with --per, also the cycles divided by COUNT
(e.g. the samples the window took: cycles a sample). Addresses no function covers (vectors, the C
start-up, code without a sized symbol) are listed as '?'. Exit status 2 on
bad input, with the file and line that is wrong."""
import bisect
import subprocess
import sys


def fail(msg):
    sys.stderr.write("profile.py: %s\n" % msg)
    sys.exit(2)


def functions(elf):
    """[(start, end, name)] of the sized text symbols of an ELF, sorted."""
    try:
        out = subprocess.run(["avr-nm", "-S", "-C", "--defined-only", elf], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE)
    except OSError as e:
        fail("cannot run avr-nm: %s" % e)
    if out.returncode != 0:
        fail("avr-nm %s: %s" % (elf, out.stderr.decode().strip()))
    syms = []
    for line in out.stdout.decode().splitlines():
        f = line.split(None, 3)
        if len(f) == 4 and f[2] in "Tt":
            start, size = int(f[0], 16), int(f[1], 16)
            if size:
                syms.append((start, start + size, f[3]))
    syms.sort()
    return syms


def read_profile(path):
    """[(pc, cycles)] of an mpusim --profile file; ValueError names the line."""
    rows = []
    try:
        f = open(path)
    except OSError as e:
        raise ValueError("%s: %s" % (path, e.strerror))
    with f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if n == 1:
                if line != "pc,cycles":
                    raise ValueError("%s:1: expected the header 'pc,cycles', got '%s'" % (path, line))
                continue
            try:
                pc_s, cyc_s = line.split(",")
                rows.append((int(pc_s, 16), int(cyc_s)))
            except ValueError:
                raise ValueError("%s:%d: expected 0xADDR,CYCLES, got '%s'" % (path, n, line))
    return rows


def by_function(syms, rows):
    """{function name or '?': cycles} and the total."""
    starts = [s[0] for s in syms]
    by = {}
    total = 0
    for pc, cyc in rows:
        total += cyc
        k = bisect.bisect_right(starts, pc) - 1
        name = syms[k][2] if k >= 0 and pc < syms[k][1] else "?"
        by[name] = by.get(name, 0) + cyc
    return by, total


def main(argv):
    top = 25
    per = None
    args = []
    i = 0
    while i < len(argv):
        if argv[i] in ("--top", "--per") and i + 1 < len(argv):
            try:
                v = int(argv[i + 1])
            except ValueError:
                fail("%s: '%s' is not a number" % (argv[i], argv[i + 1]))
            if argv[i] == "--per":
                if v <= 0:
                    fail("--per: the count must be at least 1, got %d" % v)
                per = v
            else:
                top = v
            i += 2
            continue
        args.append(argv[i])
        i += 1
    if len(args) != 2:
        fail("usage: profile.py FIRMWARE.elf PROFILE.csv [--top N] [--per COUNT]")
    elf, path = args
    syms = functions(elf)
    try:
        rows = read_profile(path)
    except ValueError as e:
        fail(str(e))
    by, total = by_function(syms, rows)
    if per is None:
        print("%12s %6s  %s" % ("cycles", "share", "function"))
    else:
        print("%12s %6s %10s  %s" % ("cycles", "share", "per %d" % per, "function"))
    for name, cyc in sorted(by.items(), key=lambda kv: -kv[1])[:top] + [("total awake", total)]:
        share = 100.0 * cyc / total if total else 0.0
        if per is None:
            print("%12d %5.1f%%  %s" % (cyc, share, name))
        else:
            print("%12d %5.1f%% %10.1f  %s" % (cyc, share, cyc / per, name))


if __name__ == "__main__":
    main(sys.argv[1:])
