"""CPU cycles of the TWI interrupt handlers for one 14-byte read.

build/firmware/drv_isrcycles.elf brackets 50 non-blocking 14-byte reads
with GPIOR0 markers 3 and 4. `mpusim --profile --profile-window 3:4` gives
the cycles of every instruction executed in those brackets; the handlers'
share is the cycles at addresses of __vector_24 (the short handler of the
expected steps) and twi_isr_general / twi_step_general (everything else).
Taking an interrupt costs 4 cycles on silicon (datasheet 6.7, "Interrupt
Response Time"; mpusim charges them, sim/int_response.c, to the instruction
the interrupt came after) plus 3 for the vector's jmp (at the vector
table): neither is at the handlers' addresses, so 7 cycles per interrupt
are added here. (A wake from sleep adds 4 more: not the handlers' own.) The interrupts are counted exactly: each one executes the first
instruction of __vector_24 (a 2-cycle push) once. A read takes 19 of them
by the protocol (START, SLA+W, register, repeated START, SLA+R, 14 data
bytes: Tables 22-2, 22-3)."""
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import profile as avrprofile  # noqa: E402  (tools/profile.py)

ELF = os.path.join(ROOT, "build", "firmware", "drv_isrcycles.elf")
MPUSIM = os.path.join(ROOT, "build", "mpusim")
HANDLERS = ("__vector_24", "twi_isr_general", "twi_step_general")
ENTRY_CYCLES = 4 + 3


class IsrError(Exception):
    pass


def measure(tmpdir):
    """{'reads', 'interrupts', 'handler_cycles', 'per_read'}."""
    os.makedirs(tmpdir, exist_ok=True)
    prof = os.path.join(tmpdir, "isr-profile.csv")
    markers = os.path.join(tmpdir, "isr-markers.csv")
    p = subprocess.run([MPUSIM, "--profile", prof, "--profile-window", "3:4", "--markers", markers,
                        "--seconds", "5", ELF], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if p.returncode != 0 or b"ok=100" not in p.stdout:
        raise IsrError("%s: mpusim exit %d, out %r, err %r"
                       % (ELF, p.returncode, p.stdout[-200:], p.stderr.decode().strip()[-300:]))
    with open(markers) as f:
        next(f)
        reads = sum(1 for line in f if line.strip().endswith(",3"))
    syms = avrprofile.functions(ELF)
    rows = avrprofile.read_profile(prof)
    by, _ = avrprofile.by_function(syms, rows)
    missing = [h for h in HANDLERS if h not in by]
    if missing:
        raise IsrError("no cycles in %s within the read brackets" % ", ".join(missing))
    start = [s for s in syms if s[2] == "__vector_24"][0][0]
    first = dict(rows).get(start, 0)
    cycles = sum(by[h] for h in HANDLERS)
    if reads == 0 or first % 2:
        raise IsrError("reads %d, cycles at the handler's first instruction %d" % (reads, first))
    interrupts = first // 2
    return {"reads": reads, "interrupts": interrupts, "handler_cycles": cycles,
            "per_read": (cycles + interrupts * ENTRY_CYCLES) / float(reads)}
