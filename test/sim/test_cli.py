#!/usr/bin/python3
"""mpusim's command line: exit statuses, --markers, --load, --seconds,
--truth while the part sleeps, --vcd, usage errors, --mcu and the refusal
of a firmware built for another MCU. Firmware: the bare test/sim/fw
programs (no I2C, also built for the ATmega32U4 and the ATmega2560), the
regmap sketch and the Mega build of the ReadAngles example."""
import os
from simtest import (FW, SKETCH, MPUSIM, BUILD, sim, run, tmp, read_csv, check, finish)

SLEEPER, CRASH = FW("sleeper"), FW("crash")
# The sleeper built for the ATmega32U4 and for the ATmega2560 (mk/sim.mk).
FW32U4, FW_MEGA = FW("sleeper", "atmega32u4"), FW("sleeper", "atmega2560")

# ---- --markers and --load on the sleeper firmware ---------------------------
mk = tmp("cli_markers.csv")
rc, out, err = sim(SLEEPER, "--markers", mk, "--load")
check("firmware that stops itself (cli; sleep) exits 0", rc == 0, "rc=%d %r" % (rc, err))
with open(mk) as f:
    head = f.readline().strip()
rows = read_csv(mk)
check("--markers header is cycle,value", head == "cycle,value", repr(head))
vals = [int(r["value"]) for r in rows]
cyc = [int(r["cycle"]) for r in rows]
check("--markers logs every GPIOR0 write in order", vals == [1, 2, 3], "values %s" % vals)
# __builtin_avr_delay_cycles(100000) between markers 1 and 2, plus the
# one-cycle OUT of marker 1 and at most a few cycles of register moves.
d12 = cyc[1] - cyc[0] if len(cyc) > 1 else -1
check("marker cycles count the 100000-cycle busy wait", 100000 <= d12 <= 100010, "delta %d" % d12)
# 500 Timer1 compares at 16000 cycles (CTC, OCR1A 15999, prescaler 1).
d23 = cyc[2] - cyc[1] if len(cyc) > 2 else -1
check("500 timer wake-ups take 500 x 16000 cycles", abs(d23 - 8000000) <= 16000, "delta %d" % d23)
load = [l for l in err.splitlines() if l.startswith("load: ")]
check("--load prints one load line on stderr", len(load) == 1, repr(err))
kv = dict(t.split("=") for t in load[0].split()[1:]) if load else {}
try:
    total, asleep, awake, samples = (int(kv[k]) for k in ("cycles", "asleep", "awake", "samples"))
except (KeyError, ValueError):
    total = asleep = awake = samples = -1
check("load: asleep + awake = cycles", total > 0 and asleep + awake == total, str(kv))
check("load: total cycles end at the final marker", 0 <= total - cyc[-1] <= 20, "%d vs marker %d" % (total, cyc[-1]))
# Asleep between compares except for the ISR and loop (under 100 cycles a
# wake-up); awake covers the 100000-cycle busy wait.
check("load: asleep cycles = the sleeping time", 8000000 - 500 * 100 <= asleep <= 8000000,
      "asleep %d" % asleep)
check("load: awake cycles include the busy wait", 100000 <= awake <= 100000 + 500 * 100 + 1000, "awake %d" % awake)
check("load: the sleeping part produced no samples", samples == 0, "samples %d" % samples)

# ---- --seconds, and --truth while the part sleeps ------------------------------
tr, sa, mk2 = tmp("cli_truth.csv"), tmp("cli_samples.csv"), tmp("cli_markers2.csv")
rc, out, err = sim(SLEEPER, "--seconds", "0.25", "--truth", tr, "--samples", sa, "--markers", mk2, "--load")
kv = dict(t.split("=") for t in err.split("load: ")[-1].split()) if "load: " in err else {}
check("--seconds 0.25 stops at 4,000,000 cycles with exit 0",
      rc == 0 and 4000000 <= int(kv.get("cycles", 0)) <= 4000004, "rc=%d %s" % (rc, kv))
check("--seconds stops before the firmware's end marker",
      [int(r["value"]) for r in read_csv(mk2)] == [1, 2], str(read_csv(mk2)))
T = read_csv(tr)
# The reset sample clock: DLPF_CFG 0, SMPLRT_DIV 0 -> 8 kHz; truth rows tick
# even while the part sleeps; samples only while awake.
check("truth rows at the 8 kHz reset sample rate while asleep", abs(len(T) - 0.25 * 8000) <= 1,
      "%d rows" % len(T))
check("truth rows are 1/8000 s apart", len(T) > 2 and abs(float(T[1]["t"]) - float(T[0]["t"]) - 1 / 8000) < 1e-7,
      "t0=%s t1=%s" % (T[0]["t"] if T else "-", T[1]["t"] if len(T) > 1 else "-"))
flat = all(float(r["fz"]) == 1.0 and float(r["fx"]) == 0.0 and float(r["wz"]) == 0.0 for r in T)
check("without --scenario the part lies still and flat (f = +1 g on Z)", flat and len(T) > 0, "")
check("no sample rows while asleep", read_csv(sa) == [], "%d rows" % len(read_csv(sa)))

# ---- crash and argument errors -------------------------------------------------
rc, out, err = sim(CRASH)
check("crashing firmware exits 1 with a message", rc == 1 and "crash" in err, "rc=%d %r" % (rc, err))
cases = [
    (["--addr", "0x6a", SLEEPER], "--addr"),
    (["--addr", "68", SLEEPER], "--addr"),
    (["--int-pin", "4", SLEEPER], "--int-pin"),
    (["--mcu", "atmega2560", SLEEPER], "--mcu"),
    ([SLEEPER, "--mcu"], "--mcu"),
    (["--mcu", "atmega32u4", "--int-pin", "2", SLEEPER], "pins 2 and 3 are SDA and SCL"),
    (["--mcu", "atmega32u4", "--second-part", SLEEPER, SLEEPER], "--second-part"),
    (["--int-pin", "2x", SLEEPER], "--int-pin"),
    (["--int-pin", "02", SLEEPER], "--int-pin"),
    ([SLEEPER, "--int-pin"], "--int-pin"),
    (["--seconds", "abc", SLEEPER], "--seconds"),
    (["--seconds", "-1", SLEEPER], "--seconds"),
    (["--seconds", "1.2.3", SLEEPER], "--seconds"),
    (["--seed", "x7", SLEEPER], "--seed"),
    (["--bogus", SLEEPER], "--bogus"),
    ([SLEEPER, "--truth"], "--truth"),
    ([SLEEPER, "--second-part"], "--second-part"),
    ([], "no firmware"),
    ([SLEEPER, CRASH], "more than one"),
    (["/nonexistent/fw.elf"], "/nonexistent/fw.elf"),
    ([os.path.join(os.path.dirname(__file__), "simtest.py")], "simtest.py"),
]
for args, word in cases:
    rc, out, err = run([MPUSIM] + args)
    check("usage error %s -> exit 2 naming '%s'" % (" ".join(args[:2]) or "(none)", word),
          rc == 2 and word in err and out == "", "rc=%d stderr=%r" % (rc, err[:200]))
# A firmware built for another MCU than --mcu is refused by its vector
# count, naming the MCU it was built for and the option to use.
rc, out, err = run([MPUSIM, "--mcu", "atmega32u4", SLEEPER])
check("an ATmega328P firmware under --mcu atmega32u4: exit 2 naming both and --mcu atmega328p",
      rc == 2 and "ATmega328P" in err and "ATmega32U4" in err and "--mcu atmega328p" in err and out == "",
      "rc=%d stderr=%r" % (rc, err[:300]))
rc, out, err = run([MPUSIM, FW32U4])
check("an ATmega32U4 firmware without --mcu: exit 2 naming --mcu atmega32u4",
      rc == 2 and "ATmega32U4" in err and "--mcu atmega32u4" in err and out == "", "rc=%d stderr=%r" % (rc, err[:300]))
rc, out, err = run([MPUSIM, FW_MEGA])
check("a Mega firmware: exit 2, not simulated", rc == 2 and "ATmega2560" in err and "does not simulate" in err
      and out == "", "rc=%d stderr=%r" % (rc, err[:300]))
# The Arduino IDE's Mega build: linker relaxation made its vectors RJMP +
# NOP; with its symbols (__trampolines_start) and stripped of them (the
# slots counted).
MEGA_IDE = os.path.join(BUILD, "examples", "mega", "ReadAngles", "ReadAngles.ino.elf")
stripped = tmp("cli_mega_stripped.elf")
srun = run(["avr-strip", "-o", stripped, MEGA_IDE])
for tag, elf in (("an IDE-built Mega sketch", MEGA_IDE), ("the same stripped", stripped)):
    rc, out, err = run([MPUSIM, "--seconds", "0.1", elf])
    check("%s: exit 2, not simulated" % tag, rc == 2 and "57 interrupt vectors" in err and out == "",
          "rc=%d stderr=%r (strip rc %d)" % (rc, err[:300], srun[0]))
# Every example as the IDE built it, for each board: the UNO's and the
# Nano's run, the Leonardo's only under --mcu atmega32u4, the Mega's never
# (some have gcc's switch tables between their vectors and their code).
want_vectors = {"uno": 26, "nano": 26, "leonardo": 43, "mega": 57}
wrong = []
seen = 0
for board, nvec in sorted(want_vectors.items()):
    bdir = os.path.join(BUILD, "examples", board)
    for name in sorted(os.listdir(bdir)) if os.path.isdir(bdir) else []:
        elf = os.path.join(bdir, name, name + ".ino.elf")
        if not os.path.isfile(elf):
            continue
        seen += 1
        rc, out, err = run([MPUSIM, "--seconds", "0.01", elf])
        ok = rc == 0 if nvec == 26 else (rc == 2 and "has %d interrupt vectors" % nvec in err)
        if nvec == 43 and ok:
            rc2, out2, err2 = run([MPUSIM, "--mcu", "atmega32u4", "--seconds", "0.01", elf])
            ok = rc2 == 0
        if not ok:
            wrong.append("%s/%s: rc=%d %s" % (board, name, rc, err.strip()[:120]))
check("every IDE-built example is taken or refused by its board's vector count (%d ELFs)" % seen,
      seen >= 40 and not wrong, "%d ELFs, wrong: %s" % (seen, wrong[:3]))
mk32 = tmp("cli_markers_32u4.csv")
rc, out, err = run([MPUSIM, "--mcu", "atmega32u4", "--load", "--markers", mk32, FW32U4])
vals32 = [int(r["value"]) for r in read_csv(mk32)] if os.path.exists(mk32) else []
check("the ATmega32U4 sleeper runs under --mcu atmega32u4 (exit 0, markers 1, 2, 3)",
      rc == 0 and "load: " in err and vals32 == [1, 2, 3], "rc=%d markers %s stderr=%r" % (rc, vals32, err[:300]))
# --second-part: its scenario is read as strictly as the first's (exit 3,
# FILE:LINE, nothing run).
bad2 = tmp("cli_second_bad.csv")
with open(bad2, "w") as f:
    f.write("t,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,zero\n")
rc, out, err = run([MPUSIM, "--second-part", bad2, SLEEPER])
check("--second-part with a malformed scenario: exit 3 naming FILE:2", rc == 3 and ("%s:2:" % bad2) in err
      and out == "", "rc=%d stderr=%r" % (rc, err[:200]))
rc, out, err = run([MPUSIM, "--second-part", "/nonexistent/second.csv", SLEEPER])
check("--second-part with a missing file: exit 3 naming it", rc == 3 and "/nonexistent/second.csv" in err,
      "rc=%d stderr=%r" % (rc, err[:200]))
rc, out, err = run([MPUSIM, "--help"])
check("--help documents every option and exit status on stderr",
      rc == 0 and all(w in err for w in ("--scenario", "--seconds", "--truth", "--seed", "--addr",
                                         "--markers", "--samples", "--load", "--vcd", "--second-part", "--int-pin", "--mcu",
                                         "0 ", "1 ", "2 ", "3 ")),
      "rc=%d %r" % (rc, err[:200]))

# ---- --vcd ---------------------------------------------------------------------------
vcd = tmp("cli_regmap.vcd")
rc, out, err = sim(SKETCH("regmap"), "--seconds", 5, "--vcd", vcd)
text = open(vcd).read() if os.path.exists(vcd) else ""
ok_head = "$enddefinitions" in text and "$timescale 1ns $end" in text and "mpu_int" in text
# The first TWI message of the sketch is the probe of 0x68: SLA+W = 0xD0.
check("--vcd writes a VCD with TWI and INT signals", rc == 0 and ok_head, "rc=%d head=%r" % (rc, text[:200]))
check("--vcd logs the SLA+W byte 0xD0", "b11010000 D\n" in text, "no b11010000 in the VCD")
times = [int(l[1:]) for l in text.splitlines() if l.startswith("#")]
check("--vcd timestamps increase", times == sorted(times) and len(times) > 100, "%d stamps" % len(times))
# INT pulses with LATCH_INT_EN = 0 last 50 us (RM 4.15): 50000 ns high.
ev, t = [], 0
for l in text.splitlines():
    if l.startswith("#"):
        t = int(l[1:])
    elif l in ("1A", "0A"):
        ev.append((t, l[0]))
widths = [b[0] - a[0] for a, b in zip(ev, ev[1:]) if a[1] == "1" and b[1] == "0"]
w50 = [w for w in widths if w == 50000]
check("--vcd: data-ready pulses are 50 us wide", len(w50) > 500, "%d of %d pulses are 50 us: %s"
      % (len(w50), len(widths), sorted(set(widths))[:6]))
finish()
