#!/usr/bin/python3
"""restore(wasAsleep): the part re-initialised with the settings the driver
last wrote (test/firmware/drv_restore.cpp).

Expected from the contracts in mpu6050.h and the register map (RM 4.28:
PWR_MGMT_1 resets to 0x40, SLEEP set; CONFIG, SMPLRT_DIV, GYRO_CONFIG,
ACCEL_CONFIG reset to 0; FS_SEL and AFS_SEL in bits 4:3). The scenario
resets the part at 0.5 s and takes it off the bus from 1.0 s to 1.2 s:
- a device never begun: NotReady; its poll time-out is the documented
  default of 2000 checks, and setPollTimeout() changes it;
- begin() with DLPF 2, divider 4, +-500 deg/s, +-4 g and the default PLL
  clock writes PWR_MGMT_1 = 0x01 (PLL from the X gyro, awake), CONFIG = 2,
  SMPLRT_DIV = 4, GYRO_CONFIG = ACCEL_CONFIG = 0x08;
- after the reset the registers read their defaults, restore() finds the
  part asleep and writes the same values again;
- off the bus, restore() fails with NoAck and the remembered clock and DLPF
  stay (a later try restores the same configuration);
- back on the bus, restore() finds the part awake and the values in place.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, tmp, kv_lines  # noqa: E402

sc = tmp("drv_restore.csv")
with open(sc, "w") as f:
    f.write("#! fault 0.5 0.51 reset\n#! fault 1.0 1.2 absent\nt,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n")
rc, out, err = mpusim("drv_restore.elf", "--scenario", sc, "--seconds", "3")
d = {}
for x in kv_lines(out):
    d.update(x)
check("restore_ran", rc == 0 and d.get("done") == "1", "rc=%d out=%r err=%r" % (rc, out[-300:], err[-300:]))

BEGUN = {"pwr": 0x01, "config": 2, "div": 4, "gyro": 1 << 3, "accel": 1 << 3}
DEFAULTS = {"pwr": 0x40, "config": 0, "div": 0, "gyro": 0, "accel": 0}
expect = {
    "fresh_restore": "NotReady",
    "fresh_poll_timeout": "2000",
    "set_poll_timeout": "7",
    "begin": "Ok",
    "clock_after_begin": "1",
    "restore_after_reset": "Ok",
    "asleep_after_reset": "1",
    "restore_absent": "NoAck",
    "clock_after_absent": "1",
    "dlpf_after_absent": "2",
    "restore_back": "Ok",
    "asleep_back": "0",
}
for tag, values in (("begun", BEGUN), ("reset", DEFAULTS), ("restored", BEGUN), ("back", BEGUN)):
    for k, v in values.items():
        expect["%s_%s" % (tag, k)] = str(v)
for k, v in expect.items():
    check(k, d.get(k) == v, "got %r, expected %r" % (d.get(k), v))
finish()
