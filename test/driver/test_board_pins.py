#!/usr/bin/python3
"""The INT pins of each board the driver builds for, run in the simulator
(test/firmware/drv_board_pins.cpp, one source built for two MCUs):
- ATmega328P (UNO, Nano): begin() takes intPin 0, 2 and 3 and refuses the
  rest (BadArgument); the default and MPU6050_INT_PIN are 2;
- ATmega32U4 (Leonardo, Micro; mpusim --mcu atmega32u4, the part's INT on
  PE6): begin() takes intPin 0 and 7 only (2 and 3 are SDA and SCL there);
  the default and MPU6050_INT_PIN are 7;
- on each, the default configuration with MPU6050_DATA_READY_ISR reads
  every pulse: 200 samples in 200 ms at 1 kHz (+-1), each pulse one read.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, kv_lines, BUILD  # noqa: E402

BOARDS = [
    ("ATmega328P", "drv_board_pins.elf", [], [0, 2, 3], 2),
    ("ATmega32U4", os.path.join(BUILD, "firmware-32u4", "drv_board_pins.elf"), ["--mcu", "atmega32u4"], [0, 7], 7),
]
for mcu, elf, opts, pins, default in BOARDS:
    rc, out, err = mpusim(elf, "--seconds", "2", *opts)
    d = {}
    for x in kv_lines(out):
        d.update(x)
    if not check(mcu + ": ran", rc == 0 and d.get("done") == "1", "rc=%d out=%r err=%r" % (rc, out[-300:], err[-200:])):
        continue
    check(mcu + ": begin() takes intPin %s" % pins, d.get("pins") == ",".join(map(str, pins)), str(d.get("pins")))
    refused = {p: d.get("p%d" % p) for p in range(10) if p not in pins}
    check(mcu + ": every other intPin 1..9 is BadArgument", all(v == "BadArgument" for v in refused.values()),
          str(refused))
    check(mcu + ": default intPin and MPU6050_INT_PIN are %d" % default,
          d.get("default") == str(default) and d.get("macro") == str(default), str(d))
    n = {k: int(d.get(k, -1)) for k in ("drdy", "completed", "got")}
    check(mcu + ": the default pin's handler reads every pulse, 200 in 200 ms",
          abs(n["got"] - 200) <= 1 and n["drdy"] == n["completed"] == n["got"], str(n))
finish()
