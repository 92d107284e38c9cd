#!/usr/bin/python3
"""mpusim --serial-in: bytes for the firmware's UART0 receiver.

test/sim/fw/echo.c switches its receiver on 5 ms after reset (80,000
cycles), stamps each received byte in its receive interrupt and prints them
all when 0x04 arrives. A line's bytes must arrive in order, none before its
time, one character time (1,360 cycles at the firmware's 117,647 baud)
apart at least; bytes sent before the receiver is on wait for it (within
the 1 ms the simulator looks again, plus a character). Malformed files are
refused with FILE:LINE and exit status 3."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, tmp, BUILD  # noqa: E402

FW = os.path.join(BUILD, "sim-fw", "echo.elf")
F = 16000000
CHAR = 1360
RX_ON = 80000


def write(name, text):
    p = tmp(name)
    with open(p, "w") as f:
        f.write(text)
    return p


def main():
    p = write("serial-ok.csv", "t,text\n# sent before the receiver is on\n0,ab\n0.02,c\\n\\x41\\\\\n\n0.03,\\x04\n")
    rc, out, err = mpusim(FW, "--seconds", "1", "--serial-in", p)
    got = []
    for line in out.splitlines():
        f = line.split()
        if len(f) == 3 and f[0] == "r":
            got.append((int(f[1], 16), int(f[2], 16)))
    want = [(ord("a"), 0), (ord("b"), 0), (ord("c"), 0.02), (10, 0.02), (0x41, 0.02), (0x5C, 0.02), (4, 0.03)]
    check("serial_runs", rc == 0, "rc=%d err=%s" % (rc, err[-200:]))
    check("serial_bytes", [b for b, _ in got] == [b for b, _ in want],
          "got %r" % [hex(b) for b, _ in got])
    if len(got) == len(want):
        early = [(hex(b), c) for (b, c), (_, t) in zip(got, want) if c < max(t * F, RX_ON)]
        check("serial_not_early", not early, "bytes before their time or the receiver: %r" % early)
        firsts = [(got[k], want[k]) for k in (0, 2, 6)]   # the first byte of each line
        late = [(hex(b), c) for (b, c), (_, t) in firsts if c > max(t * F, RX_ON) + F // 1000 + 2 * CHAR]
        check("serial_on_time", not late, "first byte of a line later than 1 ms + 2 characters: %r" % late)
        gaps = [b[1] - a[1] for a, b in zip(got, got[1:])]
        check("serial_one_char_apart", min(gaps) >= CHAR, "gaps %r" % gaps)

    bad = [
        ("hdr", "time,text\n0,a\n", ":1:", "header"),
        ("time", "t,text\nsoon,a\n", ":2:", "soon"),
        ("back", "t,text\n0.5,a\n# x\n0.1,b\n", ":4:", "before"),
        ("esc", "t,text\n0,a\\q\n", ":2:", "escape"),
        ("hex", "t,text\n0,\\x4\n", ":2:", "hex"),
        ("empty", "t,text\n0.1,\n", ":2:", "no text"),
        ("nocomma", "t,text\n0.1\n", ":2:", "SECONDS,TEXT"),
    ]
    for name, text, where, what in bad:
        p = write("serial-bad-%s.csv" % name, text)
        rc, out, err = mpusim(FW, "--seconds", "0.01", "--serial-in", p)
        check("serial_refuses_%s" % name, rc == 3 and where in err and what in err, "rc=%d err=%s" % (rc, err.strip()))
    rc, out, err = mpusim(FW, "--seconds", "0.01", "--serial-in", os.path.join(BUILD, "no-such-file.csv"))
    check("serial_refuses_missing_file", rc == 3 and "no-such-file.csv" in err, "rc=%d err=%s" % (rc, err.strip()))
    finish()


if __name__ == "__main__":
    main()
