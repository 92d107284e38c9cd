#!/usr/bin/python3
"""mpusim's interrupt response time (sim/int_response.c), and
--no-int-response, simavr 1.6's own interrupt entry.

Firmware: test/sim/fw/intresp.c. Timer2 (CTC, no prescaler, a match every
200 cycles) interrupts the core while it runs single-cycle NOPs (1 -> 2),
while it sleeps in idle mode (3 -> 4), awake again right after that wake-up
(5 -> 6), and with the interrupt pending when a SEI and a SLEEP run (7 ->
8: the AVR enters the sleep mode and wakes at once; simavr does not sleep
there). GPIOR0 marks the instant before the timer starts (or the SEI) and
the first instruction of the handler. The distance between the two is the
timer's delay, the JMP at the vector and the response; between runs of the
same firmware only the response differs.

Checked:
  - the awake interrupts take 4 cycles more than with --no-int-response
    (the one after a wake-up too: a model that kept the wake for the next
    interrupt would charge it 8), the one
    that wakes the core from idle and the one pending at a SLEEP 8 more
    (ATmega328P datasheet 6.7: 4 cycles to respond, 4 more from a sleep
    mode; idle mode adds no start-up time);
  - the second awake interrupt is still 200 cycles after the first: the
    response delays the handler, not the timer;
  - with --no-int-response, from the timer's start to the handler is the
    200 counts plus the JMP (3 cycles) and the cycles from the mark to the
    timer's start (the baseline, printed).
"""
from simtest import FW, sim, tmp, read_csv, check, finish

ELF = FW("intresp")


def marks(*opts):
    path = tmp("intresp-%s.csv" % ("base" if opts else "model"))
    rc, out, err = sim(ELF, "--seconds", "0.001", "--markers", path, *opts)
    check("ran%s" % (" " + opts[0] if opts else ""), rc == 0, "rc=%d %s" % (rc, err[-300:]))
    rows = [(int(r["cycle"]), int(r["value"])) for r in read_csv(path)]
    check("marks in order%s" % (" " + opts[0] if opts else ""),
          [v for _, v in rows] == [1, 2, 2, 3, 4, 5, 6, 9, 7, 8, 200], "markers %r" % rows)
    at = {}
    for c, v in rows:
        at.setdefault(v, []).append(c)
    return at


model, base = marks(), marks("--no-int-response")
if all(len(m.get(1, [])) == 1 and len(m.get(2, [])) == 2 and all(m.get(k) for k in (3, 4, 5, 6, 7, 8))
       for m in (model, base)):
    awake = [m[2][0] - m[1][0] for m in (model, base)]
    asleep = [m[4][0] - m[3][0] for m in (model, base)]
    after = [m[6][0] - m[5][0] for m in (model, base)]
    pending = [m[8][0] - m[7][0] for m in (model, base)]
    print("# timer start to handler, awake: %d cycles (simavr's own %d); woken from idle: %d (%d); "
          "awake after the wake: %d (%d); SEI to handler, pending at SLEEP: %d (%d)"
          % tuple(awake + asleep + after + pending))
    check("awake: the response adds 4 cycles", awake[0] - awake[1] == 4, "%d - %d" % tuple(awake))
    check("woken from idle: the response adds 8 cycles", asleep[0] - asleep[1] == 8, "%d - %d" % tuple(asleep))
    check("awake after a wake-up: 4 again", after[0] - after[1] == 4, "%d - %d" % tuple(after))
    check("pending at SLEEP: 8 (the AVR sleeps and wakes at once)", pending[0] - pending[1] == 8,
          "%d - %d" % tuple(pending))
    for name, m in (("model", model), ("simavr", base)):
        check("%s: the next match 200 cycles later" % name, m[2][1] - m[2][0] == 200,
              "%d cycles" % (m[2][1] - m[2][0]))
    check("simavr baseline: 200 counts plus the JMP and the timer start, no response",
          200 <= awake[1] <= 200 + 3 + 6, "%d cycles" % awake[1])
finish()
