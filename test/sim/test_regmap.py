#!/usr/bin/python3
"""The virtual MPU-6050's register map, seen through an Arduino Wire sketch
written only from the register map (test/sim/sketches/regmap), built for
the UNO and (the still-and-flat checks) for the Leonardo. Expected
values come from the register map (reset values, bit meanings), the product
specification (sensitivities) and the physics of the scenario."""
import math
from simtest import (SKETCH, ACCEL_LSB, GYRO_LSB, sim, scenario, counts, kv,
                     line_with, tmp, read_csv, check, finish)

ELF = SKETCH("regmap")
LEONARDO_ELF = SKETCH("regmap", board="leonardo")


def ints(d, *keys):
    return [int(d.get(k, "-99999")) for k in keys]


def run_regmap(tag, *opts, elf=ELF):
    rc, out, err = sim(elf, "--seconds", 5, *opts)
    check("%s: runs to the sketch's stop (exit 0)" % tag, rc == 0 and "done" in out,
          "rc=%d stderr=%r tail=%r" % (rc, err[-300:], out[-200:]))
    return out


def check_ranges(tag, out, f_g, w_dps):
    """Every range: counts = physical value x sensitivity, saturated."""
    for k in range(4):
        d = kv(out, "range%d " % k)
        got = ints(d, "ax", "ay", "az", "gx", "gy", "gz")
        want = [counts(f * ACCEL_LSB[k]) for f in f_g] + [counts(w * GYRO_LSB[k]) for w in w_dps]
        ok = all(abs(g - w) <= 1 for g, w in zip(got, want))
        check("%s: AFS_SEL=FS_SEL=%d scales the input" % (tag, k), ok,
              "got ax,ay,az,gx,gy,gz=%s want %s" % (got, want))


# ---- still and flat: identity, reset values, sleep, rates, FIFO ----------
def check_flat(pre, out):
    """The still-and-flat run's checks, each name prefixed with pre."""
    p = kv(out, "probe68")
    check(pre + "probe: the part ACKs 0x68", p.get("probe68") == "0", "line %r" % line_with(out, "probe68"))
    # simavr 1.6 reports 0x30 instead of 0x20 after an unanswered SLA+W (issue
    # 137), so Wire says 3 rather than 2; either is a NACK. A read at 0x69 gets
    # no byte.
    check(pre + "probe: nothing answers at 0x69", p.get("probe69") in ("2", "3") and p.get("read69") == "0"
          and p.get("read68") == "1", "line %r" % line_with(out, "probe68"))
    d = kv(out, "id ")
    check(pre + "WHO_AM_I reads 0x68 (RM 4.32)", d.get("who") == "104", "who=%s" % d.get("who"))
    check(pre + "PWR_MGMT_1 reads 0x40 after reset (RM 4.28)", d.get("pwr") == "64", "pwr=%s" % d.get("pwr"))
    check(pre + "CONFIG and INT_PIN_CFG reset to 0", d.get("cfg") == "0" and d.get("intcfg") == "0", str(d))
    check(pre + "WHO_AM_I and data registers ignore writes",
          d.get("who_after_write") == "104" and d.get("ax_h_after_write") == "0", str(d))
    check(pre + "register pointer auto-increments on a burst write",
          d.get("burst_w") == "3,2,8", "SMPLRT_DIV,CONFIG,GYRO_CONFIG=%s want 3,2,8" % d.get("burst_w"))

    a = kv(out, "asleep0")
    check(pre + "asleep: data registers stay 0",
          a.get("n") == "14" and all(a.get(k) == "0" for k in ("ax", "ay", "az", "temp", "gx", "gy", "gz")),
          str(a))
    check(pre + "asleep: no data-ready pulse", kv(out, "asleep_edges").get("asleep_edges") == "0",
          line_with(out, "asleep_edges"))
    r = kv(out, "reset ")
    check(pre + "DEVICE_RESET restores defaults and self-clears",
          r.get("pwr") == "64" and r.get("smplrt") == "0" and r.get("gyrocfg") == "0" and r.get("inten") == "0",
          str(r))
    check(pre + "awake after clearing SLEEP (PWR_MGMT_1 = 0x01)", kv(out, "awake").get("pwr") == "1",
          line_with(out, "awake"))
    check_ranges(pre + "flat", out, [0, 0, 1], [0, 0, 0])
    temp_want = counts((25 - 36.53) * 340)        # RM 4.18, default 25 degC
    check(pre + "temperature at 25 degC: (25 - 36.53) * 340", kv(out, "range0").get("temp") == str(temp_want),
          "temp=%s want %d" % (kv(out, "range0").get("temp"), temp_want))

    # Data-ready rate = gyro output rate / (1 + SMPLRT_DIV), gyro output rate
    # 8 kHz for DLPF_CFG 0, 1 kHz otherwise (RM 4.2, 4.3); edges in 100 ms.
    for dlpf, div in ((1, 0), (1, 9), (0, 7), (0, 0), (3, 4)):
        want = (8000 if dlpf in (0, 7) else 1000) / (1 + div) * 0.1
        got = int(kv(out, "rate dlpf=%d div=%d " % (dlpf, div)).get("edges", "-1"))
        check(pre + "data-ready rate DLPF %d / SMPLRT_DIV %d: %g edges in 100 ms" % (dlpf, div, want),
              abs(got - want) <= 1, "got %d edges" % got)

    l = kv(out, "latch")
    check(pre + "latched active-low INT held low until INT_STATUS is read",
          l.get("pin_before") == "0" and int(l.get("status", "0")) & 1 == 1 and l.get("pin_after") == "1",
          str(l))
    check(pre + "INT_STATUS clears on read", int(l.get("status_again", "1")) & 1 == 0, str(l))

    # FIFO: 12 bytes a sample (accel + gyro) at 100 Hz for the measured window.
    f = kv(out, "fifo100")
    want = 12 * 100 * int(f.get("us", "0")) / 1e6
    got = int(f.get("count", "-1"))
    check(pre + "FIFO fills at 12 bytes x 100 Hz", abs(got - want) <= 12, "count=%d want %.0f +-12" % (got, want))
    rec = [int(x) for x in line_with(out, "fiforec").split()[1:7]]
    check(pre + "FIFO record order accel X,Y,Z then gyro X,Y,Z", rec == [0, 0, 16384, 0, 0, 0], "record %s" % rec)
    after = int(kv(out, "fiforec").get("count_after", "-1"))
    check(pre + "FIFO_R_W pops one byte a read", after in (got - 12, got), "count %d -> %d" % (got, after))
    b = kv(out, "fifoburst")
    bb, ba = int(b.get("before", "-1")), int(b.get("after", "-1"))
    check(pre + "a 12-byte burst of FIFO_R_W pops 12 bytes (no pointer advance)",
          ba in (bb - 12, bb) and b.get("ax") == "0" and b.get("gz") == "0", str(b))
    ff = kv(out, "fifofull")
    check(pre + "FIFO caps at 1024 bytes", ff.get("count") == "1024", str(ff))
    check(pre + "FIFO overflow sets FIFO_OFLOW_INT", int(ff.get("status", "0")) & 0x10 == 0x10, str(ff))
    f8 = kv(out, "fifo8")
    want = 8 * 100 * int(f8.get("us", "0")) / 1e6
    got = int(f8.get("count", "-1"))
    check(pre + "FIFO with TEMP+XG+YG+ZG fills at 8 bytes x 100 Hz", abs(got - want) <= 8,
          "count=%d want %.0f +-8" % (got, want))
    check(pre + "FIFO_RESET empties the FIFO", kv(out, "fiforeset").get("count") == "0", line_with(out, "fiforeset"))
    check(pre + "reading an empty FIFO returns 0", kv(out, "fifoempty").get("byte") == "0", line_with(out, "fifoempty"))
    o = kv(out, "offset0")
    # Offsets: +2048 at the +-16 g scale = +1 g; -328 at 32.8 LSB/(deg/s) = -10 deg/s.
    check(pre + "accel user offset counts at the +-16 g scale", o.get("ax") == str(16384), str(o))
    check(pre + "gyro user offset counts at the +-1000 deg/s scale", o.get("gz") == str(counts(-10 * 131)), str(o))
    check(pre + "INT_RD_CLEAR: reading another register clears INT_STATUS", kv(out, "rdclear").get("status") == "0",
          line_with(out, "rdclear"))
    s = kv(out, "sigreset0")
    check(pre + "SIGNAL_PATH_RESET clears the data registers",
          all(s.get(k) == "0" for k in ("ax", "ay", "az", "temp", "gx", "gy", "gz")), str(s))


out = run_regmap("flat")
check_flat("", out)
# The same sketch built for the Leonardo (ATmega32U4: Serial1, INT on pin 7)
# on mpusim --mcu atmega32u4: the part answers it the same way.
check_flat("leonardo: ", run_regmap("leonardo flat", "--mcu", "atmega32u4", elf=LEONARDO_ELF))

# ---- orientations: roll 30 -> +0.5 g on Y; pitch 30 -> -0.5 g on X --------
c30, s30 = math.cos(math.radians(30)), math.sin(math.radians(30))
sc = scenario("regmap_roll30.csv", "#! whoami 0x70\n#! temp_c 40\nt,roll,pitch,yaw,ax,ay,az\n0,30,0,0,0,0,0\n")
out = run_regmap("roll30", "--scenario", sc)
check("'#! whoami 0x70' makes WHO_AM_I read 0x70", kv(out, "id ").get("who") == "112", line_with(out, "id "))
check_ranges("roll30", out, [0, s30, c30], [0, 0, 0])
check("temperature at 40 degC", kv(out, "range0").get("temp") == str(counts((40 - 36.53) * 340)),
      line_with(out, "range0"))

sc = scenario("regmap_pitch30.csv", "t,pitch,roll,yaw,az,ay,ax\n0,30,0,0,0,0,0\n")
out = run_regmap("pitch30", "--scenario", sc)
check_ranges("pitch30", out, [-s30, 0, c30], [0, 0, 0])

# ---- rates: yaw at 90 deg/s, flat -> r = 90 deg/s on Z ----------------------
sc = scenario("regmap_yaw90.csv", "t,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n20,0,0,1800,0,0,0\n")
out = run_regmap("yaw90", "--scenario", sc)
check_ranges("yaw90", out, [0, 0, 1], [0, 0, 90])

# ---- saturation: 300 deg/s and -4 g linear acceleration along world Z ------
# (yaw turns about Z, so Z stays the body's Z: f_z = 1 - 4 = -3 g)
sc = scenario("regmap_sat.csv", "t,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,-4\n20,0,0,6000,0,0,-4\n")
out = run_regmap("saturate", "--scenario", sc)
check_ranges("saturate", out, [0, 0, -3], [0, 0, 300])
d = kv(out, "range0")
check("full-scale inputs saturate at -32768 / +32767 (no wrap)",
      d.get("az") == "-32768" and d.get("gz") == "32767", str(d))

# ---- the AD0 pin: --addr 0x69 --------------------------------------------
out = run_regmap("addr69", "--addr", "0x69")
p = kv(out, "probe68")
check("--addr 0x69: the part ACKs 0x69 and not 0x68",
      p.get("probe69") == "0" and p.get("probe68") in ("2", "3") and p.get("read68") == "0"
      and p.get("read69") == "1", str(p))
check("--addr 0x69: WHO_AM_I still 0x68 (does not follow AD0)", kv(out, "id ").get("who") == "104",
      line_with(out, "id "))
# ---- above 1 kHz the accelerometer sample repeats (RM 4.2) -----------------
sc = scenario("regmap_noise.csv", "#! noise datasheet\n#! seed 3\nt,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n")
sa = tmp("regmap_samples.csv")
run_regmap("noisy", "--scenario", sc, "--samples", sa)
S = read_csv(sa)
fast = [(a, b) for a, b in zip(S, S[1:]) if abs(float(b["t"]) - float(a["t"]) - 1 / 8000) < 1e-9]
ms = lambda r: int(round(float(r["t"]) * 16e6)) // 16000  # noqa: E731
same_ms = [(a, b) for a, b in fast if ms(a) == ms(b)]
check("at 8 kHz the accel sample repeats within each 1 ms", len(same_ms) > 500 and
      all(a[k] == b[k] for a, b in same_ms for k in ("ax", "ay", "az")),
      "%d pairs, %d differ" % (len(same_ms), sum(1 for a, b in same_ms if a["ax"] != b["ax"])))
check("at 8 kHz the gyro changes every sample", sum(1 for a, b in fast if a["gx"] != b["gx"]) > 0.9 * len(fast),
      "%d of %d" % (sum(1 for a, b in fast if a["gx"] != b["gx"]), len(fast)))
finish()
