#!/usr/bin/python3
"""Argument checks, use before set-up, bus clock set-up, settings kept on a failed write.

Expected from the headers' contracts and the datasheet: TWBR = (F_CPU / SCL
- 16) / 2 = 72 at 100 kHz and 12 at 400 kHz with TWPS = 0 (22.5.2); internal
pull-ups = PORTC4/5 set (UNO SDA/SCL); time-out bound of a 1-byte transfer
500 + 5 * 180 us at 100 kHz and 500 + 5 * 45 us at 400 kHz; every refused
argument returns BadArgument; begin() leaves INT0 in rising-edge mode
(EICRA ISC01:0 = 3, datasheet 13.2.1), masked; nothing works before begin (NotStarted /
NotReady); with the part gone (scenario fault absent 0.8..1.2 s) every
setter returns NoAck and the stored settings (begin() defaults: +-2 g,
+-250 deg/s, DLPF 3, divider 9, period 10000 us) stay as they were.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, tmp, kv_lines, read_csv  # noqa: E402

sc = tmp("drv_args.csv")
with open(sc, "w") as f:
    f.write("#! fault 0.8 1.2 absent\nt,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n")
mk = tmp("drv_args_markers.csv")
rc, out, err = mpusim("drv_args.elf", "--scenario", sc, "--markers", mk, "--seconds", "5")
check("args_ran", rc == 0 and "done=1" in out, "rc=%d out=%r err=%r" % (rc, out[-300:], err[-300:]))
lines = kv_lines(out)
codes = {k: v for k, v in lines[0].items()} if lines else {}
d = {}
for x in lines[1:]:
    d.update(x)

expect = {
    "twi_before_begin": codes.get("NotStarted"),
    "twi_blocking_before_begin": codes.get("NotStarted"),
    "setter_before_begin": "NotReady",
    "read_before_begin": "NotReady",
    "poll_before_begin": "NotReady",
    "twbr_100k": str((16000000 // 100000 - 16) // 2),
    "twps_100k": "0",
    "pullups_on": "3",
    "bound1_100k": str(500 + 5 * 180),
    "twbr_400k": str((16000000 // 400000 - 16) // 2),
    "pullups_off": "0",
    "bound1_400k": str(500 + 5 * 45),
    "twi_read_len0": codes.get("BadArgument"),
    "twi_read_null": codes.get("BadArgument"),
    "twi_write_null": codes.get("BadArgument"),
    "twi_addr_128": codes.get("BadArgument"),
    "twi_write_len0_ok": codes.get("Ok"),
    "begin_addr_0x50": "BadArgument",
    "begin_dlpf7": "BadArgument",
    "begin_100k": "Ok",
    "twbr_after_begin_100k": "72",
    "read_100k": "Ok",
    "az_100k": "16384",
    "begin": "Ok",
    "eicra_after_begin": "3",
    "eimsk_after_begin": "0",
    "dlpf7": "BadArgument",
    "dlpf_kept": "3",
    "clock6": "BadArgument",
    "fifo_slave_bits": "BadArgument",
    "fifo_read_null": "BadArgument",
    "poll_without_interrupt": "NoData",
    "absent_accel": "NoAck",
    "absent_gyro": "NoAck",
    "absent_dlpf": "NoAck",
    "absent_div": "NoAck",
    "kept_accel": "0",
    "kept_gyro": "0",
    "kept_dlpf": "3",
    "kept_div": "9",
    "kept_period": "10000",
    "kept_lsb": "16384",
    # twiLastHardwareStatus(): 0xF8 before any error (twi_master.h).
    "twi_hw_before": str(0xF8),
}
for k, v in expect.items():
    check("args_%s" % k, d.get(k) == v, "%s=%s, expected %s" % (k, d.get(k), v))
# The absent part NACKs its address: TWSR 0x20 after SLA+W (Table 22-2);
# simavr 1.6 reports 0x30 there instead (its issue 137, twi_master.cpp).
check("args_twi_hw_absent", d.get("twi_hw_absent") in (str(0x20), str(0x30)),
      "twi_hw_absent=%s, expected 32 (0x20) or 48 (0x30 from simavr)" % d.get("twi_hw_absent"))
marks = [int(r["cycle"]) / 16e6 for r in read_csv(mk) if r["value"] == "1"] if os.path.exists(mk) else []
check("args_setters_inside_fault_window", len(marks) == 1 and 0.8 < marks[0] < 1.15,
      "setters called at %r s, fault window 0.8..1.2 s" % marks)
finish()
