#!/usr/bin/python3
"""WHO_AM_I probe, clone opt-in, bus address and the absent-sensor path.

drv_probe.elf calls begin() three times (0x68 strict, 0x68 accepting clones,
0x69 strict), each bracketed by GPIOR0 markers 1 and 2. Expected values come
from the register map (WHO_AM_I 0x68, PWR_MGMT_1 after wake = CLKSEL 1 with
SLEEP clear = 0x01) and from the documented time-out bound of begin() with
no device: twiTimeoutBound_us(1) = 500 + (1 + 4) * 45 us at 400 kHz.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, tmp, kv_lines, read_csv  # noqa: E402

FW = "drv_probe.elf"
F_CPU = 16000000
NOACK_BOUND_US = 500 + (1 + 4) * 45          # twi_master.h, 400 kHz
NOACK_BOUND_CYCLES = NOACK_BOUND_US * F_CPU // 1000000


def steps(out):
    return {int(d["step"]): d for d in kv_lines(out) if "step" in d}


def begin_cycles(markers_path):
    rows = read_csv(markers_path)
    spans, start = [], None
    for r in rows:
        v, c = int(r["value"]), int(r["cycle"])
        if v == 1:
            start = c
        elif v == 2 and start is not None:
            spans.append(c - start)
            start = None
    return spans


def scenario(name, text):
    path = tmp(name)
    with open(path, "w") as f:
        f.write(text)
    return path


# --- genuine part at 0x68 -------------------------------------------------
rc, out, err = mpusim(FW, "--seconds", "5")
s = steps(out)
check("probe_default_exit", rc == 0, "mpusim rc=%d stderr=%r" % (rc, err[-300:]))
check("probe_genuine_ok", s.get(1, {}).get("status") == "Ok" and s[1].get("whoami") == str(0x68),
      "step 1 (0x68, strict): %r" % s.get(1))
check("probe_genuine_with_clones_ok", s.get(2, {}).get("status") == "Ok" and s[2].get("whoami") == str(0x68),
      "step 2 (0x68, clones accepted): %r" % s.get(2))
check("wake_pwr_mgmt_1_sleep_clear", s.get(1, {}).get("pwr") == str(0x01),
      "PWR_MGMT_1 after begin() should be 0x01 (CLKSEL 1, SLEEP 0): %r" % s.get(1))
check("probe_nothing_at_0x69", s.get(3, {}).get("status") == "NoAck",
      "step 3 (0x69 with the part at 0x68): %r" % s.get(3))

# --- clone 0x70 -----------------------------------------------------------
sc = scenario("drv_clone70.csv", "#! whoami 0x70\nt,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n")
rc, out, err = mpusim(FW, "--scenario", sc, "--seconds", "5")
s = steps(out)
check("probe_clone_refused_by_default",
      s.get(1, {}).get("status") == "BadWhoAmI" and s[1].get("whoami") == str(0x70),
      "step 1 should be BadWhoAmI carrying 112 (0x70): %r" % s.get(1))
check("probe_clone_accepted_on_opt_in",
      s.get(2, {}).get("status") == "Ok" and s[2].get("whoami") == str(0x70),
      "step 2 should be Ok reporting 112 (0x70): %r" % s.get(2))

# --- absent part: the firmware uses 0x68, the part sits at 0x69 ------------
mk = tmp("drv_probe_markers.csv")
rc, out, err = mpusim(FW, "--addr", "0x69", "--markers", mk, "--seconds", "5")
s = steps(out)
check("absent_exit_clean", rc == 0, "mpusim rc=%d stderr=%r" % (rc, err[-300:]))
check("absent_begin_noack", s.get(1, {}).get("status") == "NoAck" and s[1].get("whoami") == "0",
      "begin(0x68) with nothing there: %r" % s.get(1))
check("absent_firmware_keeps_running",
      any(d.get("alive") == "1" for d in kv_lines(out)) and s.get(3, {}).get("status") == "Ok",
      "after the NoAck the firmware should go on (step 3 at 0x69 Ok, alive=1): %r" % out[-300:])
spans = begin_cycles(mk)
check("absent_markers_present", len(spans) == 3, "marker spans %r" % spans)
if spans:
    check("absent_noack_within_bound", spans[0] <= NOACK_BOUND_CYCLES,
          "begin() NoAck took %d cycles, bound %d (%d us)" % (spans[0], NOACK_BOUND_CYCLES, NOACK_BOUND_US))
    print("absent begin() NoAck: %d cycles (%.1f us), bound %d cycles" %
          (spans[0], spans[0] * 1e6 / F_CPU, NOACK_BOUND_CYCLES))
    # begin() with the part present includes the 100 ms reset wait and the
    # 30 ms gyro start-up: at least 130 ms of cycles.
    if len(spans) == 3:
        check("begin_waits_reset_and_startup", spans[2] >= 130 * F_CPU // 1000,
              "begin() at 0x69 took %d cycles, expected >= %d" % (spans[2], 130 * F_CPU // 1000))
finish()
