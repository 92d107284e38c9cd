#!/usr/bin/python3
"""mpusim's TWI bus time from TWBR and TWPS (sim/twi_timing.c), and
--no-bus-time, simavr 1.6's own timing.

Firmware: test/sim/fw/twitime.c, a bare TWI master that runs one
transaction at each of five bit rates and marks in GPIOR0 the instant
before each TWCR write that starts a bus action (10 + i) and the entry of
the interrupt that ends it (20 + i). The distance between the two is the
action's bus time plus a constant of the firmware (the cycles from the mark
to the write, the interrupt response, the handler's entry).

Checked:
  - with --no-bus-time, simavr 1.6's own timing, the baseline the README's
    limits list describes: the register, SLA+R and data bytes end 144
    cycles after they start, and every action takes the same at every bit
    rate. The register byte also gives the firmware's constant;
  - by default, at SCL periods P of 40, 160, 592, 336 and 400 cycles
    (TWBR 12, 72, 72, 10, 3 with TWPS 0, 0, 1, 2, 3: the prescaler's 4^TWPS
    is exercised): START and repeated START take P, each byte 9 P, and a
    START written right after a STOP waits until one period after the STOP
    before its own period, and a STOP and START in one write take two;
  - every transaction ends with the statuses the datasheet names (the
    firmware stops at a wrong one);
  - a 14-byte burst of the library's driver at 400 kHz (the load firmware)
    takes, from SLA+W to STOP in the VCD, the 17 bytes and the repeated
    START the README works out on paper, plus the interrupt handling; with
    --no-bus-time less (both printed).
"""
import os
import sys
from simtest import FW, BUILD, sim, tmp, read_csv, check, finish
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
import vcd  # noqa: E402

TWITIME = FW("twitime")
SETTINGS = [(12, 0), (72, 0), (72, 1), (10, 2), (3, 3)]
# Actions of twitime.c: 0 START, 1 SLA+W, 2 register, 3 repeated START,
# 4 SLA+R, 5 data byte (NACK), 6 STOP (no interrupt), 7 START after the
# STOP, 8 SLA+W, 9 STOP and START in one write.
ACTIONS = [0, 1, 2, 3, 4, 5, 7, 8, 9]
NAMES = {0: "START", 1: "SLA+W", 2: "register byte", 3: "repeated START", 4: "SLA+R",
         5: "data byte", 7: "START after STOP", 8: "SLA+W after STOP", 9: "STOP and START in one write"}
TOL = 3   # cycles: the instruction an interrupt waits for


def period(twbr, twps):
    """ATmega328P datasheet 22.5.2: SCL = F_CPU / (16 + 2 TWBR 4^TWPS)."""
    return 16 + 2 * twbr * 4 ** twps


def runs(*opts):
    """{setting: {marker: cycle}} of one twitime run, and its marker list."""
    mk = tmp("bus_time_%s.csv" % ("simavr" if opts else "bus"))
    rc, out, err = sim(TWITIME, "--markers", mk, *opts)
    rows = [(int(r["cycle"]), int(r["value"])) for r in read_csv(mk)] if rc == 0 else []
    per, k = {}, None
    for c, v in rows:
        if 100 <= v < 100 + len(SETTINGS):
            k = v - 100
            per[k] = {}
        elif k is not None and v < 100:
            per[k][v] = c
    return rc, err, per, [v for _, v in rows]


rc0, err0, base, vals0 = runs("--no-bus-time")
rc1, err1, bus, vals1 = runs()
for name, rc, err, vals in (("with --no-bus-time", rc0, err0, vals0), ("by default", rc1, err1, vals1)):
    check("twitime %s: every transaction ends with the expected statuses" % name,
          rc == 0 and vals[-1:] == [200] and not [v for v in vals if v >= 250]
          and sorted(v for v in vals if 100 <= v < 200) == list(range(100, 100 + len(SETTINGS))),
          "rc=%d %s markers %s" % (rc, err.strip(), vals[-12:]))


def dist(per, k, a):
    m = per.get(k, {})
    return m[20 + a] - m[10 + a] if (10 + a) in m and (20 + a) in m else None


# The firmware's constant (mark to TWCR write, interrupt response, the
# handler's entry to its mark) from an action simavr times at 144 cycles:
# longer than the rest of the handler that wrote it, so its interrupt is
# taken as soon as TWINT rises. simavr 1.6 ignores the bit rate: every
# action takes the same at each setting, the bytes 144 cycles plus that
# constant (a START, repeated START and SLA+W end at once: their distance
# is the rest of the handler).
BYTES = (2, 4, 5)
C = dist(base, 0, 2) - 144 if dist(base, 0, 2) is not None else None
check("with --no-bus-time: the firmware's constant is a few dozen cycles", C is not None and 20 <= C <= 40,
      "constant %s" % C)
for a in ACTIONS:
    ds = [dist(base, k, a) for k in range(len(SETTINGS))]
    ok = None not in ds and max(ds) - min(ds) <= TOL
    if a in BYTES:
        check("with --no-bus-time: %s takes simavr's 144 cycles at every bit rate" % NAMES[a],
              ok and C is not None and abs(ds[0] - C - 144) <= TOL, "distances %s" % ds)
    else:
        check("with --no-bus-time: %s takes the same at every bit rate" % NAMES[a], ok, "distances %s" % ds)

for k, (twbr, twps) in enumerate(SETTINGS):
    p = period(twbr, twps)
    m = bus.get(k, {})
    for a in ACTIONS:
        d = dist(bus, k, a)
        if a in (0, 3):
            want = p
        elif a == 7:
            # Bus free one period after the STOP written at mark 16.
            gap = m.get(17, 0) - m.get(16, 0)
            want = max(0, p - gap) + p
        elif a == 9:
            want = 2 * p   # the STOP's period, then the START's
        else:
            want = 9 * p
        got = None if d is None or C is None else d - C
        check("bus time, TWBR %d TWPS %d (P = %d cycles): %s takes %d cycles" % (twbr, twps, p, NAMES[a], want),
              got is not None and abs(got - want) <= TOL, "took %s" % got)


# ---- the driver's burst read at 400 kHz, from the VCD ---------------------------
def vcd_transfers(path):
    """(first SLA, STOP) cycle pairs of every transfer in mpusim's VCD, with
    the number of data bytes between."""
    out, cur = [], None
    for c, name, v in vcd.events(path):
        if name == "twi_data" and cur is not None:
            cur[2] += 1
        elif name == "twi_start" and v == 1 and cur is None:
            cur = [c, None, 0]
        elif name == "twi_stop" and v == 1 and cur is not None:
            out.append((cur[0], c, cur[2]))
            cur = None
    return out


LOAD = os.path.join(BUILD, "firmware", "load.elf")
vcd_path = tmp("bus_time_load.vcd")
rc, out, err = sim(LOAD, "--seconds", "1.2", "--vcd", vcd_path)
bursts = [(b, e) for b, e, n in vcd_transfers(vcd_path) if n == 15] if rc == 0 else []
# From SLA+W: SLA+W, register, repeated START, SLA+R, 14 bytes, then the
# STOP written in the last byte's interrupt: 17 bytes of 9 periods and one
# period, 6,160 cycles at 40 a period, plus the handlers between them (SCL
# is held low while TWINT is set), and the other interrupts (timers, UART)
# that delay a handler now and then: at most 100 cycles for each of the 19.
durs = sorted(e - b for b, e in bursts)
bus_min = 17 * 9 * 40 + 40
check("bus time: the driver's 14-byte bursts at 400 kHz take the bus time worked out on paper",
      len(durs) > 100 and bus_min <= durs[0] and durs[-1] <= bus_min + 19 * 100,
      "%d bursts, %s..%s cycles (bus alone %d)" % (len(durs), durs[:1], durs[-1:], bus_min))
print("burst at 400 kHz by default: %s cycles from SLA+W to STOP (%.0f us); bus alone %d"
      % (durs[len(durs) // 2] if durs else "?", (durs[len(durs) // 2] / 16.0) if durs else 0, bus_min))

# The same bursts with simavr's own timing, for the README's comparison:
# 144 cycles a byte whatever TWBR says, so much shorter.
vcd0 = tmp("bus_time_load_simavr.vcd")
rc0, out0, err0 = sim(LOAD, "--seconds", "1.2", "--no-bus-time", "--vcd", vcd0)
durs0 = sorted(e - b for b, e, n in vcd_transfers(vcd0) if n == 15) if rc0 == 0 else []
check("with --no-bus-time: the same bursts take simavr's shorter time",
      len(durs0) > 100 and durs and durs0[-1] < durs[0], "%d bursts, %s..%s cycles" % (len(durs0), durs0[:1], durs0[-1:]))
print("burst with --no-bus-time: %s cycles from SLA+W to STOP" % (durs0[len(durs0) // 2] if durs0 else "?"))

finish()
