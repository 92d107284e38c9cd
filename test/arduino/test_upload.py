#!/usr/bin/python3
"""make upload and make size.

upload: without PORT, with an unknown EXAMPLE or a port that does not exist
it fails (non-zero) naming what to pass; with a port it runs avrdude
-c arduino -p atmega328p -b 115200 on the hex of the chosen firmware. The
board is a pseudo-terminal with an STK500v1 bootloader emulation
(stk500.py): what avrdude writes to its flash must be the ELF's loadable
image byte for byte (read here from the ELF's program headers, not through
avr-objcopy), for an example and for the default pipeline firmware; a board
with another signature (ATmega168, 1E 94 06) must be refused.
size: one line per firmware, flash = .text + .data and RAM = .data + .bss,
checked against the ELF's section headers read here.
"""
import os
import re
import struct
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from testlib import check, finish, run, ROOT, BUILD  # noqa: E402
from stk500 import FakeBoard  # noqa: E402

# The firmware is built by `make test` before the tests run; -o keeps make
# from rebuilding it here (a test checks the upload, not the build).
PIPELINE_ELF = os.path.join("build", "firmware", "pipeline.elf")
EXAMPLES = sorted(os.listdir(os.path.join(ROOT, "examples")))
ELFS = [PIPELINE_ELF] + [os.path.join("build", "examples", "uno", e, e + ".ino.elf") for e in EXAMPLES]
MAKE = ["make", "--no-print-directory"] + ["-o" + e for e in ELFS]


def elf_image(path):
    """Flash image of an AVR ELF: PT_LOAD segments at their physical
    (load) address below the 0x800000 data-space offset."""
    data = open(path, "rb").read()
    assert data[:4] == b"\x7fELF" and data[4] == 1 and data[5] == 1, "not a 32-bit little-endian ELF"
    phoff, = struct.unpack_from("<I", data, 28)
    phentsize, phnum = struct.unpack_from("<HH", data, 42)
    img = {}
    for i in range(phnum):
        ptype, off, vaddr, paddr, filesz, memsz, flags, align = struct.unpack_from("<8I", data, phoff + i * phentsize)
        if ptype == 1 and filesz and paddr < 0x800000:
            for k in range(filesz):
                img[paddr + k] = data[off + k]
    return img


def elf_sections(path):
    """{name: size} of the ELF's sections."""
    data = open(path, "rb").read()
    shoff, = struct.unpack_from("<I", data, 32)
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 46)
    secs = [struct.unpack_from("<10I", data, shoff + i * shentsize) for i in range(shnum)]
    stroff = secs[shstrndx][4]
    out = {}
    for s in secs:
        name = data[stroff + s[0]:data.index(b"\0", stroff + s[0])].decode()
        out[name] = s[5]
    return out


# ---- refusals ---------------------------------------------------------------
rc, out, err = run(MAKE + ["upload"])
check("upload_needs_port", rc != 0 and "no PORT" in err and "make upload PORT=/dev/ttyACM0" in err,
      "rc=%d stderr %r" % (rc, err[-300:]))
rc, out, err = run(MAKE + ["upload", "PORT=/dev/ttyACM0", "EXAMPLE=NoSuchSketch"])
check("upload_unknown_example", rc != 0 and "no example 'NoSuchSketch'" in err and "ReadAngles" in err,
      "rc=%d stderr %r" % (rc, err[-300:]))
rc, out, err = run(MAKE + ["upload", "PORT=/dev/no-such-port"])
check("upload_missing_port", rc != 0 and "/dev/no-such-port does not exist" in err, "rc=%d stderr %r" % (rc, err[-300:]))

# ---- uploads to the emulated board -------------------------------------------
for example, elf in (("RawSensor", os.path.join(BUILD, "examples", "uno", "RawSensor", "RawSensor.ino.elf")),
                     (None, os.path.join(BUILD, "firmware", "pipeline.elf"))):
    name = example or "pipeline"
    board = FakeBoard()
    try:
        args = MAKE + ["upload", "PORT=" + board.port] + (["EXAMPLE=" + example] if example else [])
        rc, out, err = run(args, timeout=300)
    finally:
        board.close()
    log = out + err
    check("upload_%s_avrdude_args" % name,
          re.search(r"avrdude -c arduino -p atmega328p -b 115200 -P %s .*-U flash:w:\S*%s\.hex:i" % (re.escape(board.port), name), log),
          "no avrdude -c arduino -p atmega328p -b 115200 -P <port> ... %s.hex in %r" % (name, log[-400:]))
    check("upload_%s_ok" % name, rc == 0 and "verified" in log and not board.errors,
          "rc=%d protocol errors %r tail %r" % (rc, board.errors[:3], log[-400:]))
    if os.path.isfile(elf):
        img = elf_image(elf)
        wrong = [a for a in sorted(img) if board.flash.get(a) != img[a]]
        check("upload_%s_flash_matches_elf" % name, img and not wrong,
              "%d of %d image bytes differ on the board, first at 0x%x" % (len(wrong), len(img), wrong[0] if wrong else 0))
        extra = [a for a in board.flash if a not in img and board.flash[a] != 0xFF]
        check("upload_%s_nothing_else_written" % name, not extra, "%d bytes written outside the image (not 0xFF padding)" % len(extra))

board = FakeBoard(signature=(0x1E, 0x94, 0x06))
try:
    rc, out, err = run(MAKE + ["upload", "PORT=" + board.port, "EXAMPLE=RawSensor"], timeout=300)
finally:
    board.close()
check("upload_wrong_part_refused", rc != 0 and re.search(r"signature", out + err, re.I) and not board.flash,
      "rc=%d, %d bytes written to an ATmega168: %r" % (rc, len(board.flash), (out + err)[-300:]))

# ---- make size ------------------------------------------------------------------
rc, out, err = run(MAKE + ["size"], timeout=600)
check("size_runs", rc == 0, "rc=%d %r" % (rc, err[-300:]))
rows = {}
for line in out.splitlines():
    f = line.split()
    if len(f) == 3 and f[1].isdigit() and f[2].isdigit():
        rows[f[0]] = (int(f[1]), int(f[2]))
examples = EXAMPLES
check("size_lists_all", set(rows) == set(["pipeline"] + examples), "rows for %s, want pipeline and %s" % (sorted(rows), examples))
for name in rows:
    elf = os.path.join(BUILD, "firmware", "pipeline.elf") if name == "pipeline" else \
        os.path.join(BUILD, "examples", "uno", name, name + ".ino.elf")
    if not check("size_%s_elf" % name, os.path.isfile(elf), "no %s" % elf):
        continue
    s = elf_sections(elf)
    want = (s.get(".text", 0) + s.get(".data", 0), s.get(".data", 0) + s.get(".bss", 0))
    check("size_%s" % name, rows[name] == want and want[0] <= 32256 and want[1] <= 2048,
          "make size says flash,RAM = %r, the ELF's sections give %r (UNO: 32256 flash for sketches, 2048 RAM)" % (rows[name], want))
    print("# size %-20s flash %6d  RAM %5d" % (name, want[0], want[1]))
finish()
