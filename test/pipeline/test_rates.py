#!/usr/bin/python3
"""MPU6050Gravity::begin() refuses a sample rate the bus cannot carry
(BusTooSlow), before anything is written (test/firmware/pipeline_rates.cpp).

The rule (pipeline.h): each sample's 14-byte read, 0.45 ms at 400 kHz and
1.6 ms at 100 kHz with its handlers (test/sim/test_bus_time.py measures
the 400 kHz one; the 100 kHz one is four times its bus part), within 90 %
of the sample period, which is 1 ms, or 0.125 ms with the DLPF off, times
1 + SMPLRT_DIV (RM 4.2). So, on either side of each edge:
- refused: 1 kHz on 100 kHz (0.9 ms < 1.6 ms); 8 kHz / 14 = 571 Hz on
  100 kHz (1.575 ms < 1.6 ms); 8 kHz / 3 on 400 kHz (0.34 ms < 0.45 ms);
  and no TWI traffic before the firmware's mark after the three (mpusim
  --vcd): nothing was written;
- taken: 8 kHz / 15 = 533 Hz and 500 Hz on 100 kHz (1.69 and 1.8 ms), 8 kHz
  / 4 = 2 kHz on 400 kHz (0.45 ms): each then runs 1 s with every sample
  taken (the bus carries them) and none dropped.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, tmp, kv_lines  # noqa: E402
import vcd  # noqa: E402

sc = tmp("rates.csv")
with open(sc, "w") as f:
    f.write("#! noise datasheet\n#! seed 4\nt,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n")
marks, vcd_path = tmp("rates_markers.csv"), tmp("rates.vcd")
rc, out, err = mpusim("pipeline_rates.elf", "--scenario", sc, "--seconds", "8", "--markers", marks,
                      "--vcd", vcd_path)
check("rates_ran", rc == 0 and "done=1" in out, "rc=%d out=%r err=%r" % (rc, out[-300:], err[-300:]))
lines = {}
for line in out.splitlines():
    name = line.split(" ", 1)[0]
    d = kv_lines(line)[0] if "=" in line else {}
    lines[name] = d
for name, rate in (("slow_1k", "1 kHz on 100 kHz"), ("slow_571", "571 Hz on 100 kHz"),
                   ("fast_2667", "2.67 kHz on 400 kHz")):
    check("refused: %s" % rate, lines.get(name, {}).get("begin") == "BusTooSlow", str(lines.get(name)))
for name, rate, n in (("slow_533", "533 Hz on 100 kHz", 533), ("slow_500", "500 Hz on 100 kHz", 500),
                      ("fast_2000", "2 kHz on 400 kHz", 2000)):
    d = lines.get(name, {})
    ok = d.get("begin") == "Ok"
    drdy, processed, dropped = (int(d.get(k, -1)) for k in ("drdy", "processed", "dropped"))
    check("taken: %s, every sample of 1 s" % rate,
          ok and abs(drdy - n) <= 2 and drdy - 1 <= processed <= drdy and dropped == 0, str(d))

# Nothing on the bus before mark 1 (the refusals came first).
mark1 = None
with open(marks) as f:
    next(f)
    for line in f:
        c, v = line.strip().split(",")
        if int(v) == 1:
            mark1 = int(c)
            break
first_start = next((c for c, name, v in vcd.events(vcd_path) if name == "twi_start" and v == 1), None)
check("refused configurations put nothing on the bus",
      mark1 is not None and first_start is not None and first_start > mark1,
      "first TWI START at cycle %s, mark 1 at %s" % (first_start, mark1))
finish()
