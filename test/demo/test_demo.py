#!/usr/bin/python3
"""`make demo`, the README's second command: tools/demo.py on
sim/scenarios/demo.csv (the recipe of mk/demo.mk, whose prerequisites
make test builds). It must exit 0 and print the table, the errors against
the truth and the plot it drew: build/demo.png, a PNG written by this run.
The figures it prints must say what the README says of them: the estimate
close to the truth in both models (roll and pitch RMS under 0.5 deg), the
exact levelling close to the true linear acceleration (RMS under 10 mg,
the final position within 100 mm of the true 1 m), the paper's model
further off (its RMS error above the exact one's: the two-axis tilt at
17-20 s), no sample dropped, no read error."""
import os
import re
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, run, ROOT  # noqa: E402

png = os.path.join(ROOT, "build", "demo.png")
start = time.time()
rc, out, err = run([os.path.join(ROOT, "tools", "demo.py")], timeout=600)
check("demo_runs", rc == 0 and "Plot: build/demo.png" in out, "rc=%d stderr=%s" % (rc, err[-300:]))
fresh = os.path.isfile(png) and os.path.getmtime(png) >= start - 1
magic = b""
if fresh:
    with open(png, "rb") as f:
        magic = f.read(8)
check("demo_png_written", fresh and magic == b"\x89PNG\r\n\x1a\n", "build/demo.png fresh=%s magic=%r" % (fresh, magic))

err_re = re.compile(r"^\s+(exact|paper)\s+roll/pitch RMS ([\d.]+) deg worst ([\d.]+) \| yaw RMS ([\d.]+) deg \| "
                    r"linear acc\. RMS ([\d.]+) mg worst (\d+) mg$")
pos_re = re.compile(r"^\s+(exact|paper)\s+final position \((-?\d+), (-?\d+)\) mm, true \((-?\d+), (-?\d+)\) mm; "
                    r"samples (\d+), dropped (\d+), read errors (\d+)$")
errs, pos = {}, {}
for line in out.splitlines():
    m = err_re.match(line)
    if m:
        errs[m.group(1)] = [float(x) for x in m.groups()[1:]]
    m = pos_re.match(line)
    if m:
        pos[m.group(1)] = [int(x) for x in m.groups()[1:]]
check("demo_summary_printed", set(errs) == {"exact", "paper"} and set(pos) == {"exact", "paper"},
      "summary lines %r %r in %r" % (errs, pos, out[-800:]))
if set(errs) == {"exact", "paper"} and set(pos) == {"exact", "paper"}:
    check("demo_angles_close", errs["exact"][0] < 0.5 and errs["paper"][0] < 0.5, "roll/pitch RMS %r" % errs)
    check("demo_exact_linear_close", errs["exact"][3] < 10.0, "exact linear RMS %.1f mg" % errs["exact"][3])
    check("demo_paper_further_off", errs["paper"][3] > errs["exact"][3],
          "paper %.1f mg, exact %.1f mg" % (errs["paper"][3], errs["exact"][3]))
    x, y, tx, ty, n, dropped, read_errors = pos["exact"]
    check("demo_exact_position", abs(x - tx) <= 100 and abs(y - ty) <= 100, "final (%d, %d), true (%d, %d)" % (x, y, tx, ty))
    check("demo_nothing_lost", all(p[4] > 1000 and p[5] == 0 and p[6] == 0 for p in pos.values()), "%r" % pos)
finish()
