#!/usr/bin/python3
"""Wire and the library's own TWI driver in one sketch is a build error with a
readable message, never a sketch that builds and fights over the bus.

Built by mk/arduino.mk (arduino-builder, UNO), logs with the exit status in
build/arduino-sketches/NAME.log:
  wire_conflict  <Wire.h> + MPU6050Gravity: the link must fail on the TWI
                 vector both define, "multiple definition of `__vector_24'"
                 (ATmega328P datasheet, Table 12-6: vector 25, TWI, is
                 __vector_24 in avr-libc's numbering), naming twi.c (Wire)
                 and twi_master.cpp (the library).
  wire_poison    mpu6050gravity/wire_transport.h, then MPU6050Gravity: the
                 compiler must refuse the name at the sketch line that uses it.
"""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, BUILD, ROOT  # noqa: E402


def log(name):
    p = os.path.join(BUILD, "arduino-sketches", name + ".log")
    if not check(name + "_log", os.path.isfile(p), "no %s (make test builds it)" % p):
        return None
    text = open(p, encoding="utf-8", errors="replace").read()
    m = re.search(r"arduino-build\.sh exit status (\d+)\s*$", text)
    check(name + "_refused", m is not None and m.group(1) != "0",
          "the sketch built (exit status %s): it must not" % (m and m.group(1)))
    check(name + "_no_elf", not os.path.exists(os.path.join(BUILD, "arduino-sketches", name, name + ".ino.elf")),
          "an ELF was produced")
    return text


t = log("wire_conflict")
if t is not None:
    check("wire_conflict_vector_named", "multiple definition of `__vector_24'" in t,
          "no \"multiple definition of `__vector_24'\" in the log: %r" % t[-600:])
    check("wire_conflict_both_sides", "twi_master" in t and "twi.c" in t,
          "the message must name both definitions (twi_master.cpp and Wire's twi.c)")

t = log("wire_poison")
if t is not None:
    m = re.search(r"wire_poison\.ino:(\d+):\d+: error: attempt to use poisoned \"MPU6050Gravity\"", t)
    src = open(os.path.join(ROOT, "test", "arduino", "sketches", "wire_poison", "wire_poison.ino")).read().splitlines()
    want = [i + 1 for i, l in enumerate(src) if l.startswith("MPU6050Gravity imu;")]
    check("wire_poison_message", m is not None, "no 'attempt to use poisoned \"MPU6050Gravity\"' error: %r" % t[-600:])
    check("wire_poison_line", m is not None and [int(m.group(1))] == want,
          "error at line %s, want the sketch's use of the name, line %s" % (m and m.group(1), want))
    check("wire_poison_not_a_link_error", "multiple definition" not in t,
          "the poisoned name must stop the build before the link")
finish()
