#!/usr/bin/python3
"""make dist: build/dist/MPU6050Gravity-<version>.zip as the IDE installs it.

One top folder MPU6050Gravity/ with library.properties, keywords.txt,
LICENSE, README.md, CHANGELOG.md, src/ (every header and source of the tree)
and examples/; nothing of build/, sim/, test/, and no object, ELF or hex.
Then the ZIP is unzipped and one example from the unzipped copy is built with
arduino-builder against that copy alone (mk/arduino-build.sh with
MPU6050GRAVITY_LIB_DIR) and run in the simulator.
"""
import os
import shutil
import subprocess
import sys
import zipfile

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, run, mpusim, tmp, ROOT, BUILD  # noqa: E402

version = ""
for line in open(os.path.join(ROOT, "library.properties"), encoding="utf-8"):
    if line.startswith("version="):
        version = line.strip().split("=", 1)[1]
zpath = os.path.join(BUILD, "dist", "MPU6050Gravity-%s.zip" % version)
top = ["library.properties", "keywords.txt", "LICENSE", "README.md", "CHANGELOG.md"]
missing_top = [f for f in top if not os.path.isfile(os.path.join(ROOT, f))]
check("dist_inputs", not missing_top, "missing in the tree, so no ZIP: %s" % missing_top)
if not check("dist_zip_exists", os.path.isfile(zpath), "no %s (make dist)" % zpath):
    finish()

with zipfile.ZipFile(zpath) as z:
    names = [n for n in z.namelist() if not n.endswith("/")]
    check("dist_zip_intact", z.testzip() is None, "a member fails its CRC")
tops = sorted(set(n.split("/")[0] for n in names))
check("dist_one_top_folder", tops == ["MPU6050Gravity"], "top-level entries %s" % tops)
rel = set(n.split("/", 1)[1] for n in names if "/" in n)
check("dist_top_files", all(f in rel for f in top), "missing in the ZIP: %s" % [f for f in top if f not in rel])
bad = sorted(n for n in rel if n.split("/")[0] in ("build", "sim", "test", "mk", "tools", ".git")
             or os.path.splitext(n)[1] in (".o", ".a", ".elf", ".hex", ".d", ".pyc"))
check("dist_nothing_else", not bad, "files that must not ship: %s" % bad[:8])
stray = sorted(n for n in rel if "/" not in n and n not in top)
check("dist_no_stray_top_files", not stray, "unexpected top-level files: %s" % stray)
# src/ and examples/ as in the tree (git's view: tracked and not ignored).
rc, out, err = run(["git", "ls-files", "--cached", "--others", "--exclude-standard", "src", "examples"])
tree = set(l for l in out.splitlines() if l and os.path.isfile(os.path.join(ROOT, l)))
got = set(n for n in rel if n.startswith(("src/", "examples/")))
check("dist_src_examples_complete", rc == 0 and tree == got,
      "ZIP vs tree: only in tree %s, only in ZIP %s" % (sorted(tree - got)[:5], sorted(got - tree)[:5]))
check("dist_has_every_example", all("examples/%s/%s.ino" % (e, e) in rel for e in os.listdir(os.path.join(ROOT, "examples"))),
      "an example is missing from the ZIP")

# Unzip and build RawSensor from the unzipped copy, against it alone.
base = tmp("dist-unzipped")
shutil.rmtree(base, ignore_errors=True)
os.makedirs(base)
with zipfile.ZipFile(zpath) as z:
    z.extractall(base)
sketch = os.path.join(base, "MPU6050Gravity", "examples", "RawSensor")
out_dir = tmp("dist-build-RawSensor")
shutil.rmtree(out_dir, ignore_errors=True)
env = dict(os.environ, MPU6050GRAVITY_LIB_DIR=base)
p = subprocess.run([os.path.join(ROOT, "mk", "arduino-build.sh"), sketch, out_dir, "arduino:avr:uno"],
                   cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=600)
log = p.stdout.decode("utf-8", "replace")
elf = os.path.join(out_dir, "RawSensor.ino.elf")
check("dist_example_builds", p.returncode == 0 and os.path.isfile(elf), "arduino-build.sh rc=%d: %s" % (p.returncode, log[-600:]))
used = os.path.join(base, "MPU6050Gravity")
check("dist_build_used_zip_copy", used in log or os.path.isfile(elf) and used in open(os.path.join(out_dir, "build.options.json")).read(),
      "the build did not take the library from the unzipped copy %s" % used)
if os.path.isfile(elf):
    rc, out, err = mpusim(elf, "--seconds", "0.5")
    check("dist_example_runs", rc == 0 and "WHO_AM_I=0x68 part=MPU-6050" in out and "accel_mg=0,0,1000" in out,
          "rc=%d output %r: want the genuine ID and 1 g on Z, flat" % (rc, out[:200]))
finish()
