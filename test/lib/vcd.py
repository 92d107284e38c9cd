"""mpusim's --vcd trace (1 ns timescale, 62.5 ns a cycle at 16 MHz) as a
list of events, for tests that time the bus."""


def events(path):
    """[(cycle, signal, value)] in file order: signal is the name of the
    $var (mpu_int, twi_start, twi_stop, twi_addr, twi_data, twi_ack), value
    an int (vectors read as binary)."""
    ids, t, out = {}, 0, []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line.startswith("$var"):
                p = line.split()
                ids[p[3]] = p[4]
            elif line.startswith("#"):
                t = int(line[1:])
            elif line.startswith("b"):
                v, i = line[1:].split()
                if i in ids:
                    out.append((t * 16 // 1000, ids[i], int(v, 2)))
            elif len(line) > 1 and line[0] in "01" and line[1:] in ids:
                out.append((t * 16 // 1000, ids[line[1:]], int(line[0])))
    return out
