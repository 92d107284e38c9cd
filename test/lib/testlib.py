"""Small helpers shared by the suite's Python tests (Debian's /usr/bin/python3).

Every check prints one line, "PASS <name>" or "FAIL <name>: <why>", which
test/run.sh counts. finish() exits non-zero when any check failed.
"""
import csv
import io
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.path.join(ROOT, "build")
MPUSIM = os.path.join(BUILD, "mpusim")

_failed = 0


def check(name, cond, why=""):
    """Record one check; `why` says what was seen when it fails."""
    global _failed
    if cond:
        print("PASS " + name)
    else:
        _failed += 1
        print("FAIL %s: %s" % (name, why))
    sys.stdout.flush()
    return cond


def finish():
    sys.exit(1 if _failed else 0)


def run(args, timeout=300, stdin=None):
    """Run a command; return (returncode, stdout, stderr) as text."""
    p = subprocess.run(args, input=stdin, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       timeout=timeout, cwd=ROOT)
    return p.returncode, p.stdout.decode("latin-1"), p.stderr.decode("latin-1")


def mpusim(firmware, *opts, timeout=300):
    """Run build/mpusim on a firmware ELF (path relative to build/firmware or absolute)."""
    if not os.path.isabs(firmware) and not os.path.exists(os.path.join(ROOT, firmware)):
        firmware = os.path.join(BUILD, "firmware", firmware)
    return run([MPUSIM] + [str(o) for o in opts] + [firmware], timeout=timeout)


def tmp(name):
    """A scratch path under build/test-tmp/."""
    d = os.path.join(BUILD, "test-tmp")
    os.makedirs(d, exist_ok=True)
    return os.path.join(d, name)


def read_csv(text_or_path):
    """Rows of a CSV (a path, or text) as dicts; '#' lines are skipped."""
    if os.path.exists(text_or_path):
        with open(text_or_path) as f:
            text_or_path = f.read()
    lines = [l for l in text_or_path.splitlines() if l and not l.startswith("#")]
    return list(csv.DictReader(io.StringIO("\n".join(lines))))


def kv_lines(text):
    """Lines 'key=value key2=value2' of a firmware's output, as one dict per line."""
    out = []
    for line in text.splitlines():
        d = {}
        for tok in line.split():
            if "=" in tok:
                k, v = tok.split("=", 1)
                d[k] = v
        if d:
            out.append(d)
    return out


def example_kv_rows(name, elf, scenario, seconds, started, first_key, *opts):
    """Run an example's ELF on a scenario (and mpusim options); check that it
    ran and printed `started`. Its complete lines that start with
    `first_key=`, as dicts (kv_lines)."""
    rc, out, err = mpusim(elf, "--scenario", scenario, "--seconds", seconds, *opts)
    out = out[:out.rfind("\n") + 1].replace("\r\n", "\n")
    check("%s: ran and started" % name, rc == 0 and started in out,
          "rc=%d out=%r err=%r" % (rc, out[:300], err[-200:]))
    return kv_lines("\n".join(l for l in out.splitlines() if l.startswith(first_key + "=")))
