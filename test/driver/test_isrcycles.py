#!/usr/bin/python3
"""Cycles spent in the TWI interrupt handler per 14-byte register read.

drv_isrcycles.elf uses the TWI master built with GPIOR0 markers at the entry
(0xE1) and exit (0xE0) of the handler body. A read of 14 bytes takes 19
interrupts by the protocol (START, SLA+W, register, repeated START, SLA+R,
14 data bytes: datasheet Tables 22-2/22-3). The prologue/epilogue around the
markers is counted from the handler's disassembly (push/pop 2 cycles,
in/out/eor/ldi 1, reti 4; plus 4 cycles of interrupt response and 3 of the
vector's jmp on silicon, 0 in simavr). Budget guarded: 3,000 cycles per read
in all (an interrupt-driven read must stay a small share of the ~6,240
cycles a 14-byte read occupies a 400 kHz bus).
"""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, mpusim, tmp, read_csv, BUILD, kv_lines  # noqa: E402

ELF = os.path.join(BUILD, "firmware", "drv_isrcycles.elf")
BUDGET = 3000
mk = tmp("drv_isrcycles_markers.csv")
rc, out, err = mpusim(ELF, "--markers", mk, "--seconds", "5")
check("isr_ran", rc == 0 and "begin=Ok" in out and any(d.get("ok") == "100" for d in kv_lines(out)),
      "rc=%d out=%r err=%r" % (rc, out[-300:], err[-300:]))

rows = [(int(r["cycle"]), int(r["value"])) for r in read_csv(mk)] if os.path.exists(mk) else []
reads = {1: [], 3: []}
cur, entries, body, t_in = None, 0, 0, None
for cyc, v in rows:
    if v in (1, 3):
        cur, entries, body = v, 0, 0
    elif v in (2, 4) and cur is not None:
        reads[cur].append((entries, body))
        cur = None
    elif v == 0xE1:
        t_in = cyc
    elif v == 0xE0 and t_in is not None:
        if cur is not None:
            entries += 1
            body += cyc - t_in
        t_in = None

# Prologue and epilogue from the disassembly of the TWI vector (24).
dis = subprocess.run(["avr-objdump", "-d", ELF], stdout=subprocess.PIPE).stdout.decode()
m = re.search(r"<__vector_24>:\n(.*?)reti", dis, re.S)
cost = {"push": 2, "pop": 2, "in": 1, "out": 1, "eor": 1, "ldi": 1, "clr": 1, "reti": 4}
overhead = None
if check("isr_vector_found", m is not None, "no __vector_24 in the ELF"):
    lines = [l for l in m.group(1).splitlines() if l.count("\t") >= 2 and l.split("\t")[2].strip()]
    idx = [k for k, l in enumerate(lines) if "out\t0x1e" in l]
    pro = lines[:idx[0] - 1]                 # before "ldi r24, 0xE1"
    epi = lines[idx[-1] + 1:]                 # after "out 0x1e" of the exit marker
    unknown = [l for l in pro + epi if l.split("\t")[2].split()[0] not in cost]
    check("isr_prologue_decoded", not unknown, "instructions without a cost: %r" % unknown)
    overhead = sum(cost.get(l.split("\t")[2].split()[0], 0) for l in pro + epi) + 4 + 4 + 3
    # 4: reti of the epilogue (the regex cut it); 4 + 3: response and jmp.

for mode, label in ((1, "blocking"), (3, "nonblocking")):
    rs = reads[mode]
    if not check("isr_%s_reads" % label, len(rs) == 50, "%d reads bracketed" % len(rs)):
        continue
    check("isr_%s_19_interrupts" % label, all(e == 19 for e, _ in rs),
          "interrupts per read: %r" % sorted(set(e for e, _ in rs)))
    bodies = [b for _, b in rs]
    mean = sum(bodies) / len(bodies)
    total = mean + (19 * overhead if overhead is not None else 0)
    print("TWI ISR, 14-byte read (%s): body %d..%d cycles (mean %.1f) in 19 interrupts; "
          "with entry/exit (%s cycles each) %.0f cycles = %.1f us at 16 MHz"
          % (label, min(bodies), max(bodies), mean, overhead, total, total / 16.0))
    check("isr_%s_budget" % label, total <= BUDGET, "%.0f cycles per read > %d" % (total, BUDGET))
finish()
