#!/usr/bin/python3
"""FIFO at the register level: fill rate, frame layout, overflow, reset.

Expected: bytes per sample from the FIFO_EN bits (accel 6, temp 2, gyro 2 per
axis; register map 4.7) times the sample rate (register map 4.2) times the
window measured with Timer1 (16 us ticks); the 1024-byte capacity; frame
contents in register order for roll 30 deg (ay = sin 30 g, az = cos 30 g at
16384 LSB/g, T = 25 degC -> (25 - 36.53) * 340 counts); FIFO_OFLOW_INT once
more than 1024 bytes were pushed; FIFO_RESET empties it.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, tmp, kv_lines  # noqa: E402

TICK = 256 / 16e6
sc = tmp("drv_fifo.csv")
with open(sc, "w") as f:
    f.write("#! noise none\n#! temp_c 25\n#! fault 1.5 60 absent\nt,roll,pitch,yaw,ax,ay,az\n0,30,0,0,0,0,0\n")
rc, out, err = mpusim("drv_fifo.elf", "--scenario", sc, "--seconds", "5")
check("fifo_ran", rc == 0 and "done=1" in out, "rc=%d out=%r err=%r" % (rc, out[-300:], err[-300:]))
lines = kv_lines(out)
cases = {int(d["case"]): d for d in lines if "case" in d}
frames = [d for d in lines if "f_az" in d and "case" not in d]

for n, rate, frame in ((1, 1000.0, 12), (2, 200.0, 14)):
    d = cases.get(n)
    if not check("fifo_case%d_present" % n, d is not None, "output %r" % out[-400:]):
        continue
    check("fifo_case%d_frame_size" % n, int(d["frame"]) == frame, "fifoFrameSize()=%s, want %d" % (d["frame"], frame))
    t = int(d["ticks"]) * TICK
    want = rate * t * frame
    got = int(d["count"])
    check("fifo_case%d_fill_rate" % n, got % frame == 0 and abs(got - want) <= frame,
          "FIFO_COUNT=%d after %.4f s, expected %.0f (%d B x %.0f Hz), whole frames" % (got, t, want, frame, rate))

s30, c30 = math.sin(math.radians(30)), math.cos(math.radians(30))
if check("fifo_frames_present", len(frames) == 2, "frames %r" % frames):
    f1, f2 = frames
    want = {"f_ax": 0, "f_ay": s30 * 16384, "f_az": c30 * 16384, "f_gx": 0, "f_gy": 0, "f_gz": 0}
    for k, v in want.items():
        check("fifo_frame12_%s" % k, abs(int(f1[k]) - v) <= 1, "%s=%s, expected %.1f" % (k, f1[k], v))
    check("fifo_frame14_az", abs(int(f2["f_az"]) - c30 * 16384) <= 1, "f_az=%s" % f2["f_az"])
    temp = (25 - 36.53) * 340
    check("fifo_frame14_temp", abs(int(f2["f_temp"]) - temp) <= 1, "f_temp=%s, expected %.1f" % (f2["f_temp"], temp))
    check("fifo_frame14_gz", int(f2["f_gz"]) == 0, "f_gz=%s" % f2["f_gz"])

d = cases.get(3)
if check("fifo_case3_present", d is not None, "output %r" % out[-400:]):
    check("fifo_no_overflow_before_full", d["early_oflow"] == "0" and 0 < int(d["early_count"]) <= 40 * 12,
          "after 40 ms: count=%s overflow=%s (want <= 480 bytes, no overflow)" % (d["early_count"], d["early_oflow"]))
    check("fifo_overflow_reported", d["late_oflow"] == "1", "late_oflow=%s" % d["late_oflow"])
    check("fifo_count_capped", 1024 - 12 < int(d["late_count"]) <= 1024,
          "FIFO_COUNT=%s after overflow, want 1013..1024" % d["late_count"])
    check("fifo_reset_empties", int(d["reset_count"]) < 2 * 12,
          "FIFO_COUNT=%s just after FIFO_RESET" % d["reset_count"])
# 4. The reads without waiting for the bus: the fault paths refuse and name
# why, a started read is pending until it ends, reports Ok once, and reads
# what the blocking reads read.
d = cases.get(4)
if check("fifo_case4_present", d is not None, "output %r" % out[-400:]):
    check("fifo_async_not_ready", d["notready"] == "NotReady", "startFifoCountRead before begin: %s" % d["notready"])
    check("fifo_async_bad_arguments", d["nullbuf"] == "BadArgument" and d["zerolen"] == "BadArgument",
          "null buffer %s, length 0 %s" % (d["nullbuf"], d["zerolen"]))
    check("fifo_async_nothing_started", d["nothing"] == "NoData", "fifoReadResult with no read: %s" % d["nothing"])
    check("fifo_async_started_then_busy", d["start"] == "Ok" and d["again"] == "Busy" and d["pending"] == "1",
          "start %s, second start %s, pending %s" % (d["start"], d["again"], d["pending"]))
    check("fifo_async_count_ok_once", d["result"] == "Ok" and d["once"] == "NoData",
          "result %s, then %s" % (d["result"], d["once"]))
    a, b = int(d["acount"]), int(d["bcount"])
    check("fifo_async_count_matches_blocking", a % 12 == 0 and 0 < a <= b <= a + 2 * 12,
          "async FIFO_COUNT %d, blocking read just after %d (whole frames, at most two more)" % (a, b))
    check("fifo_async_frame", d["fresult"] == "Ok" and abs(int(d["f_ay"]) - s30 * 16384) <= 1
          and abs(int(d["f_az"]) - c30 * 16384) <= 1,
          "result %s, f_ay %s f_az %s" % (d["fresult"], d["f_ay"], d["f_az"]))
    check("fifo_async_refused_in_autoread", d["autoread"] == "Busy", "in AutoRead mode: %s" % d["autoread"])
# 5. The part gone: the started read ends with its error, reported once.
d = cases.get(5)
if check("fifo_case5_present", d is not None, "output %r" % out[-400:]):
    check("fifo_async_fault_seen", d["waited"] == "1", "the blocking reads never failed")
    check("fifo_async_bus_error", d["start"] == "Ok" and d["result"] == "NoAck" and d["after"] == "NoData",
          "start %s, result %s, then %s" % (d["start"], d["result"], d["after"]))
finish()
