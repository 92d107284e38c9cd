#!/usr/bin/python3
"""The fixed-point math gives bit-identical results on the ATmega328P and on
the host: test/firmware/gc_vectors.cpp runs in build/mpusim (UART output) and
as build/host-math/gc_vectors_host (stdout); the outputs must be equal byte
for byte. The vector rows are also checked against build/gc-eval, which
reads the same rows as decimal degrees from test/data/vectors.csv."""
import csv
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, run, mpusim, ROOT, BUILD  # noqa: E402

ELF = os.path.join(BUILD, "firmware", "gc_vectors.elf")
ELF_LTO = os.path.join(BUILD, "firmware-lto", "gc_vectors.elf")   # built with -flto
HOST = os.path.join(BUILD, "host-math", "gc_vectors_host")
VECTORS = os.path.join(ROOT, "test", "data", "vectors.csv")


def main():
    rc, avr, err = mpusim(ELF, "--seconds", "60", timeout=600)
    check("avr_run_ok", rc == 0, "mpusim exit %d: %s" % (rc, err.strip()[:300]))
    rc2, host, err2 = run([HOST])
    check("host_run_ok", rc2 == 0, "exit %d: %s" % (rc2, err2.strip()[:300]))
    avr_lines, host_lines = avr.splitlines(), host.splitlines()
    check("avr_output_complete", avr_lines[-1:] == ["done"],
          "last AVR line %r (run cut short?)" % (avr_lines[-1:] or [""]))
    n_rand = sum(1 for l in avr_lines if l[:1] in "PE")
    n_fx = sum(1 for l in avr_lines if l[:1] == "f")
    n_vec = sum(1 for l in avr_lines if l[:1] in "pe")
    n_mat = sum(1 for l in avr_lines if l[:1] == "g")
    n_ext = sum(1 for l in avr_lines if l[:1] == "x")
    bad = [l.split() for l in avr_lines if l[:1] == "b"]
    # GC_BAD_SCALE (16) from every entry point, f passed through unchanged.
    check("bad_scale_rows", len(bad) == 2 and all(b[1] == "16" and b[2:5] == ["-32768", "32767", "-1"]
                                                   and b[5] == "16" and b[7] == "16" for b in bad),
          "rows %r" % bad)
    check("enough_inputs", n_rand >= 10000 and n_fx >= 10000 and n_vec >= 2 * 197 and n_mat >= 10000
          and n_ext == 12,
          "%d random compensations, %d fixed-point rows, %d vector rows, %d matrix-path rows, "
          "%d extreme-matrix rows" % (n_rand, n_fx, n_vec, n_mat, n_ext))
    # gcCompensateExact ('X') against gcCompensate in Exact mode ('E'), on the AVR.
    ex = dict((l.split()[1], l.split()[1:]) for l in avr_lines if l[:2] == "E ")
    xs = [l.split()[1:] for l in avr_lines if l[:2] == "X "]
    diff = [x for x in xs if ex.get(x[0]) != x]
    check("exact_entry_equals_gcCompensate", len(xs) >= 5000 and not diff,
          "%d rows, %d differ: %s" % (len(xs), len(diff), diff[:2]))
    # gcCompensateTilt ('T') on the AVR: as many rows as 'X', some with the
    # bad scale flagged (the byte-for-byte check below compares them with the host).
    ts = [l.split() for l in avr_lines if l[:2] == "T "]
    check("tilt_entry_rows", len(ts) == len(xs) and any(t[-1] == "16" for t in ts)
          and any(t[-1] == "0" for t in ts), "%d rows, %d flagged" % (len(ts), sum(1 for t in ts if t[-1] == "16")))
    first = next((i for i, (a, b) in enumerate(zip(avr_lines, host_lines)) if a != b), None)
    why = "identical"
    if first is not None:
        why = "line %d: AVR %r host %r" % (first + 1, avr_lines[first], host_lines[first])
    elif len(avr_lines) != len(host_lines):
        why = "%d AVR lines, %d host lines" % (len(avr_lines), len(host_lines))
    check("avr_equals_host_byte_for_byte", avr == host and len(avr) > 0, why)
    rc4, lto, err4 = mpusim(ELF_LTO, "--seconds", "60", timeout=600)
    check("avr_lto_build_equals_host", rc4 == 0 and lto == host and len(lto) > 0,
          "mpusim exit %d (%s); %d of %d lines equal" % (rc4, err4.strip()[:200],
          sum(1 for a, b in zip(lto.splitlines(), host_lines) if a == b), len(host_lines)))

    # Vector rows through gc-eval (decimal degrees, the documented rounding rule).
    with open(VECTORS, newline="") as f:
        rows = list(csv.DictReader(f))
    text = "".join("%s,%s,%s,%s,%s,%s\n" % (r["ax_lsb"], r["ay_lsb"], r["az_lsb"], r["alpha_deg"],
                                            r["beta_deg"], r["mu_deg"]) for r in rows)
    rc3, out, err3 = run([os.path.join(BUILD, "gc-eval")], stdin=text.encode())
    check("gc_eval_runs", rc3 == 0, "exit %d: %s" % (rc3, err3.strip()))
    ev = out.splitlines()
    p = [l.split() for l in avr_lines if l.startswith("p ")]
    bad = []
    for r, e, a in zip(rows, ev, p):
        want = e.split(",")
        got = [a[2], a[3], a[4], str(int(a[6]) & 7)]
        if a[1] != r["id"] or got != want:
            bad.append("id %s: AVR %r gc-eval %r" % (r["id"], got, want))
    check("avr_vectors_equal_gc_eval", len(ev) == len(rows) == len(p) and not bad,
          "%d/%d/%d rows, %d differ: %s" % (len(ev), len(rows), len(p), len(bad), bad[:2]))
    finish()


main()
