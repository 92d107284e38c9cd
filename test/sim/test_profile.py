#!/usr/bin/python3
"""mpusim --profile and tools/profile.py: awake cycles per flash address,
summed by function.

Firmware test/sim/fw/sleeper.c busy-waits exactly 100,000 cycles in main()
(__builtin_avr_delay_cycles), then sleeps between 500 Timer1 compare
interrupts. So: the profile's cycles add up to the awake cycles of --load
(the same run), main() holds the busy wait and not much more, the Timer1
handler (__vector_11) ran 500 times and nothing is charged to sleep."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, run, mpusim, tmp, BUILD, ROOT  # noqa: E402

FW = os.path.join(BUILD, "sim-fw", "sleeper.elf")
TOOL = os.path.join(ROOT, "tools", "profile.py")
BUSY = 100000
WAKEUPS = 500


def main():
    prof = tmp("profile-sleeper.csv")
    rc, out, err = mpusim(FW, "--seconds", "1", "--load", "--profile", prof)
    load = {}
    for line in err.splitlines():
        if line.startswith("load:"):
            load = {k: int(v) for k, v in (t.split("=") for t in line.split()[1:])}
    check("profile_run_ok", rc == 0 and "awake" in load, "rc=%d stderr=%s" % (rc, err[-200:]))
    rows = []
    with open(prof) as f:
        header = f.readline().strip()
        for line in f:
            pc, cyc = line.strip().split(",")
            rows.append((int(pc, 16), int(cyc)))
    check("profile_header", header == "pc,cycles", "header %r" % header)
    total = sum(c for _, c in rows)
    check("profile_sum_is_awake", total == load.get("awake", -1),
          "profile sum %d, --load awake %s" % (total, load.get("awake")))
    check("profile_even_addresses", rows and all(pc % 2 == 0 and pc < 32768 for pc, _ in rows),
          "%d rows, first %r" % (len(rows), rows[:2]))

    rc, out, err = run([TOOL, FW, prof, "--top", "50"])
    by = {}
    for line in out.splitlines()[1:]:
        f = line.split(None, 2)
        if len(f) == 3:
            by[f[2]] = int(f[0])
    check("tool_runs", rc == 0 and by.get("total awake") == total, "rc=%d out=%s err=%s" % (rc, out[:300], err))
    m = by.get("main", 0)
    # The busy wait plus set-up, marker writes and 500 loop turns of a few
    # instructions each (well under 40 cycles a turn).
    check("main_holds_busy_wait", BUSY <= m <= BUSY + WAKEUPS * 40, "main %d cycles, busy wait %d" % (m, BUSY))
    v = by.get("__vector_11", 0)
    # Each interrupt: entry, register saves, a 16-bit increment, restores,
    # reti: more than 20 and fewer than 100 cycles.
    check("timer_handler_counted", WAKEUPS * 20 <= v <= WAKEUPS * 100,
          "__vector_11 %d cycles for %d interrupts" % (v, WAKEUPS))

    # --per COUNT: a third column, the cycles divided by COUNT (here the
    # Timer1 handler's cycles per interrupt).
    rc, out, err = run([TOOL, FW, prof, "--top", "50", "--per", str(WAKEUPS)])
    per = {}
    for line in out.splitlines()[1:]:
        f = line.split(None, 3)
        if len(f) == 4:
            per[f[3]] = (int(f[0]), float(f[2]))
    c, p = per.get("__vector_11", (0, -1.0))
    check("tool_per_column", rc == 0 and c == v and abs(p - v / WAKEUPS) < 0.06
          and per.get("total awake", (0, 0))[0] == total,
          "rc=%d __vector_11 %r, want %d / %d" % (rc, per.get("__vector_11"), v, WAKEUPS))
    for bad_per in ("0", "-3", "x"):
        rc, out, err = run([TOOL, FW, prof, "--per", bad_per])
        check("tool_per_refused_%s" % bad_per, rc == 2 and "--per" in err and bad_per in err,
              "rc=%d err=%s" % (rc, err))

    # A window: markers 1 and 2 bracket the busy wait alone (the cycles of
    # the instruction that writes 1 and of loading the 2 included).
    win = tmp("profile-window.csv")
    rc, out, err = mpusim(FW, "--seconds", "1", "--profile", win, "--profile-window", "1:2")
    with open(win) as f:
        next(f)
        wtotal = sum(int(line.split(",")[1]) for line in f)
    check("window_holds_busy_wait", rc == 0 and BUSY <= wtotal <= BUSY + 8, "rc=%d window %d cycles" % (rc, wtotal))
    for bad_w in ("1", "1:1", "1:300", "a:b", "1:2x"):
        rc, out, err = mpusim(FW, "--seconds", "0.01", "--profile", win, "--profile-window", bad_w)
        check("window_refused_%s" % bad_w.replace(":", "_"), rc == 2 and "--profile-window" in err and bad_w in err,
              "rc=%d err=%s" % (rc, err[:200]))
    rc, out, err = mpusim(FW, "--seconds", "0.01", "--profile-window", "1:2")
    check("window_needs_profile", rc == 2 and "--profile" in err, "rc=%d err=%s" % (rc, err[:200]))

    # Bad input names the file and line.
    bad = tmp("profile-bad.csv")
    with open(bad, "w") as f:
        f.write("pc,cycles\n0x0010,5\n0x00zz,7\n")
    rc, out, err = run([TOOL, FW, bad])
    check("tool_bad_line", rc == 2 and "profile-bad.csv:3:" in err and "0x00zz" in err, "rc=%d err=%s" % (rc, err))
    with open(bad, "w") as f:
        f.write("address,count\n")
    rc, out, err = run([TOOL, FW, bad])
    check("tool_bad_header", rc == 2 and "profile-bad.csv:1:" in err, "rc=%d err=%s" % (rc, err))
    rc, out, err = mpusim(FW, "--seconds", "0.01", "--profile", os.path.join(BUILD, "no-such-dir", "p.csv"))
    check("sim_unwritable_profile", rc == 2 and "--profile" in err and "no-such-dir" in err, "rc=%d err=%s" % (rc, err))
    finish()


if __name__ == "__main__":
    main()
