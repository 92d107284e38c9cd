#!/usr/bin/python3
"""make docs: Doxygen over the public headers, no warning allowed.

Runs `make docs` (build/docs/html from the Doxyfile; mk/docs.mk fails on any
line in build/docs/doxygen.log), then checks that the reference has a page
for each public class with its documented units (the comments of the
headers, carried by the Doxyfile's filter), and that the configuration does
turn a warning into a failure: the same Doxyfile over a header with a
documentation error must exit non-zero and log the file and line.
"""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, run, tmp, ROOT, BUILD  # noqa: E402

rc, out, err = run(["make", "--no-print-directory", "docs"], timeout=600)
check("docs_make", rc == 0, "make docs rc=%d: %s" % (rc, (out + err)[-600:]))
logf = os.path.join(BUILD, "docs", "doxygen.log")
check("docs_no_warning", os.path.isfile(logf) and os.path.getsize(logf) == 0,
      "doxygen log %s: %r" % (logf, open(logf).read()[:500] if os.path.isfile(logf) else "missing"))
html = os.path.join(BUILD, "docs", "html")
pages = {
    "classMPU6050Gravity.html": ["resetMotion", "Velocity and position back to zero"],
    "classMPU6050Device.html": ["accelX_mg", "samplePeriod_us", "centi-deg/s"],
    "classMPU6050Wire.html": ["readSample", "Wire"],
    "structMotionResult.html": ["roll_cdeg", "centi-degrees"],
}
for page, words in pages.items():
    p = os.path.join(html, page)
    if check("docs_page_" + page, os.path.isfile(p), "no %s" % p):
        text = re.sub(r"<[^>]+>", "", open(p, encoding="utf-8", errors="replace").read())
        miss = [w for w in words if w not in text]
        check("docs_text_" + page, not miss, "%s lacks %s" % (page, miss))

# A documentation error must fail the same configuration.
bad = tmp("docs-bad.h")
with open(bad, "w") as f:
    f.write("/// A function.\n/// @param nosuch a parameter that does not exist\nint f(int x);\n")
outdir = tmp("docs-bad")
cfg = open(os.path.join(ROOT, "Doxyfile")).read() + \
    "\nINPUT = %s\nOUTPUT_DIRECTORY = %s\nWARN_LOGFILE = %s/log\n" % (bad, outdir, outdir)
os.makedirs(outdir, exist_ok=True)
p = subprocess.run(["doxygen", "-"], input=cfg.encode(), cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
log = open(os.path.join(outdir, "log")).read() if os.path.isfile(os.path.join(outdir, "log")) else ""
check("docs_warning_fails", p.returncode != 0 and "docs-bad.h:2" in log and "nosuch" in log,
      "doxygen rc=%d log %r: a bad @param must fail with file and line" % (p.returncode, log[:300]))
finish()
