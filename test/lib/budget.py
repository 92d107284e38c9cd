"""Cycle budgets from the simulator's benchmark runs (test/bench/bench.py),
shared by the budget tests: run the benchmark firmware, check every stage
was measured, and check each stage's worst case against its guard while
printing the gap to its target."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "bench"))
from testlib import check, finish, BUILD  # noqa: E402
import bench  # noqa: E402


def stages(elfs, tmpname, names, prefix):
    """Rows by stage name (name, min, mean, max, count) of the firmware in
    elfs; every stage in names must have at least 1,000 samples. A run that
    fails ends the test with check PREFIX_bench_runs failed."""
    try:
        rows = bench.bench(elfs, tmpdir=os.path.join(BUILD, "test-tmp", tmpname))
    except bench.BenchError as e:
        check("%s_bench_runs" % prefix, False, str(e))
        finish()
    by = {r[0]: r for r in rows}
    for name in names:
        check("stage_%s_measured" % name, name in by and by[name][4] >= 1000,
              "samples: %s" % (by[name][4] if name in by else "none"))
    return by


def guards(by, guard, target):
    """Each stage's worst case at most its guard; the gap to its target (if
    it has one) printed."""
    for name, limit in guard.items():
        if name not in by:
            continue
        mx = by[name][3]
        if name in target:
            gap = mx - target[name]
            print("# %s: worst case %d cycles, target %d (%s)"
                  % (name, mx, target[name], "met" if gap <= 0 else "not met: %d cycles over" % gap))
        else:
            print("# %s: worst case %d cycles" % (name, mx))
        check("%s_max_le_%d_cycles" % (name, limit), mx <= limit,
              "worst case %d cycles (mean %.0f), guard %d" % (mx, by[name][2], limit))
