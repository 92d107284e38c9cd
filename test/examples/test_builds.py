#!/usr/bin/python3
"""Every example builds, as the IDE would, for the UNO, the Nano, the Mega and
the Leonardo (ATmega32U4), but IntOnPin3 on the Leonardo, whose pin 3 is
SCL: that build must fail with the library's message naming pin 7.

The builds themselves are make targets (mk/arduino.mk, arduino-builder with
-warnings all, logs in build/examples/<board>/<Name>/build.log ending with
the exit status). Here: every
example has its ELF for every board, its log reports the flash and RAM use
within the board's limits, and no warning comes from anything but the Arduino
platform's own files (its core and bundled libraries under
/usr/share/arduino/hardware/arduino/avr/, which warn under Debian's avr-gcc):
a warning in the library (staged under build/, or src/) or in an example
fails. The filter itself is checked on made-up log lines, and on a canary
sketch with one deliberate warning, so it cannot pass by ignoring everything
or by warnings being off.
"""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, ROOT, BUILD  # noqa: E402

PLATFORM = "/usr/share/arduino/hardware/arduino/avr/"
BOARDS = {"uno": (32256, 2048), "nano": (30720, 2048), "mega": (253952, 8192), "leonardo": (28672, 2560)}
# Examples that must not build on a board (mk/arduino.mk EXAMPLES_NOT_ON_*),
# and the words the error must carry.
NOT_ON = {("leonardo", "IntOnPin3"): "pin 3 is SCL on the ATmega32U4 (Leonardo, Micro); wire INT to pin 7"}
WARN = re.compile(r"^(?P<file>[^:\s][^:]*):\d+(:\d+)?: warning: ")


def own_warnings(text):
    """Warning lines not from the Arduino platform's files (a warning line with
    no file at all, e.g. from the linker, counts as ours)."""
    out = []
    for line in text.splitlines():
        if "warning:" not in line:
            continue
        m = WARN.match(line)
        if m and os.path.realpath(m.group("file")).startswith(PLATFORM):
            continue
        out.append(line)
    return out


# The filter: platform lines ignored, library and sketch lines caught.
sample = "\n".join([
    PLATFORM + "cores/arduino/new.cpp:59:60: warning: unused parameter 'tag' [-Wunused-parameter]",
    PLATFORM + "libraries/Wire/src/utility/twi.c:552:7: warning: empty declaration",
    "/work/x/build/examples/uno/A.libs/MPU6050Gravity/src/mpu6050gravity/pipeline.cpp:10:5: warning: unused variable 'k'",
    "/tmp/arduino-sketch/A.ino:3:1: warning: comparison of integers of different signs",
    "warning: some linker note",
])
got = own_warnings(sample)
check("warning_filter_catches_own", len(got) == 3 and "pipeline.cpp" in got[0] and "A.ino" in got[1],
      "filter kept %r, want the library, the sketch and the file-less line" % got)

examples = sorted(d for d in os.listdir(os.path.join(ROOT, "examples"))
                  if os.path.isdir(os.path.join(ROOT, "examples", d)))
want = {"ReadAngles", "GravityCompensated", "SerialPlotter", "Displacement",
        "CalibrationEEPROM", "RawSensor", "SharedBusWire"}
check("examples_present", want <= set(examples), "examples/ has %s, want at least %s" % (examples, sorted(want)))
for e in examples:
    ino = os.path.join(ROOT, "examples", e, e + ".ino")
    check("example_%s_layout" % e, os.path.isfile(ino), "no %s (Arduino needs examples/Name/Name.ino)" % ino)

for board, (flash_max, ram_max) in sorted(BOARDS.items()):
    for e in examples:
        d = os.path.join(BUILD, "examples", board, e)
        elf = os.path.join(d, e + ".ino.elf")
        log = os.path.join(d, "build.log")
        name = "build_%s_%s" % (board, e)
        if not check(name + "_log", os.path.isfile(log), "no %s (make test builds it)" % log):
            continue
        text = open(log, encoding="utf-8", errors="replace").read()
        errors = [l for l in text.splitlines() if " error: " in l or l.startswith("collect2")]
        if (board, e) in NOT_ON:
            check(name + "_refused", "arduino-build.sh exit status 0" not in text and not os.path.isfile(elf)
                  and any(NOT_ON[(board, e)] in l for l in errors),
                  "want a failed build with %r, got: %s" % (NOT_ON[(board, e)], errors[:3] or text[-400:]))
            continue
        if not check(name, "arduino-build.sh exit status 0" in text and os.path.isfile(elf),
                     "build failed (%s): %s" % (log, errors[:3] or text[-400:])):
            continue
        m = re.search(r"Sketch uses (\d+) bytes .*Maximum is (\d+) bytes", text)
        r = re.search(r"Global variables use (\d+) bytes .*Maximum is (\d+) bytes", text)
        check(name + "_size", m and r and int(m.group(2)) == flash_max and int(r.group(2)) == ram_max
              and int(m.group(1)) <= flash_max and int(r.group(1)) <= ram_max,
              "size lines %r %r, want flash <= %d and RAM <= %d of this board" %
              (m and m.group(0), r and r.group(0), flash_max, ram_max))
        own = own_warnings(text)
        check(name + "_no_own_warning", not own, "%d warning(s) outside the platform: %s" % (len(own), own[:3]))

# The canary: a sketch with one deliberate warning, built by the same script
# (mk/arduino.mk, build/arduino-sketches/warning_canary.log): it must build and its
# warning must reach the log and be reported as the sketch's own.
canary = os.path.join(BUILD, "arduino-sketches", "warning_canary.log")
if check("canary_built", os.path.isfile(canary), "no %s (make test builds it)" % canary):
    text = open(canary, encoding="utf-8", errors="replace").read()
    own = own_warnings(text)
    check("canary_builds", "exit status 0" in text, "log tail %r" % text[-300:])
    check("canary_warning_seen", any("unused_on_purpose" in l for l in own),
          "the deliberate unused-variable warning is not among %r: -warnings all lost?" % own)
finish()
