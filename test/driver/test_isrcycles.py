#!/usr/bin/python3
"""Cycles spent in the TWI interrupt handlers per 14-byte register read
(test/lib/isrcycles.py: measured with mpusim's profile over 50 reads,
plus the 7 cycles of interrupt response and vector jump per interrupt that
simavr does not charge). Each read must take exactly 19 interrupts.

Budget guarded: 1,450 cycles per read (measured 1,409 with the short
handler for every step but the last byte; 2,512 with one general
handler). An interrupt-driven read must stay a small share of the ~6,240
cycles a 14-byte read occupies a 400 kHz bus."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "lib"))
from testlib import check, finish, tmp  # noqa: E402
import isrcycles  # noqa: E402

BUDGET = 1450


def main():
    try:
        m = isrcycles.measure(tmp("isrcycles"))
    except isrcycles.IsrError as e:
        check("isr_measured", False, str(e))
        finish()
    check("isr_measured", m["reads"] == 50, "%d reads bracketed" % m["reads"])
    check("isr_19_interrupts_per_read", m["interrupts"] == 19 * m["reads"],
          "%d interrupts for %d reads" % (m["interrupts"], m["reads"]))
    print("# TWI handlers, 14-byte read: %.1f cycles = %.1f us at 16 MHz (%d interrupts, 7 cycles entry each)"
          % (m["per_read"], m["per_read"] / 16.0, m["interrupts"] // max(m["reads"], 1)))
    check("isr_budget", m["per_read"] <= BUDGET, "%.1f cycles per read > %d" % (m["per_read"], BUDGET))
    finish()


if __name__ == "__main__":
    main()
