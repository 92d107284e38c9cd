"""The 1 m move along world X of the displacement tests: accelerate and
decelerate in 2 s (trapezoid pulses of acceleration), then still."""
import testlib
import pipeline_run as pr

G = 9.80665
T0 = 3.0   # start of the move (after the start-up calibration)
END = T0 + 5.0   # the scenario's length, s


def profile(A):
    """+A for 0.1..0.9 s, -A for 1.1..1.9 s after T0, 0.1 s ramps (g)."""
    return [(T0, 0), (T0 + 0.1, A), (T0 + 0.9, A), (T0 + 1.1, -A), (T0 + 1.9, -A), (T0 + 2.0, 0)]


def distance(A, dt=1e-4):
    """Distance covered under profile(A), integrated at dt (m)."""
    keys = profile(A)
    v = x = 0.0
    t = T0
    while t < T0 + 2.0:
        for (ta, a0), (tb, a1) in zip(keys, keys[1:]):
            if ta <= t < tb:
                a = a0 + (a1 - a0) * (t - ta) / (tb - ta)
                break
        v += a * G * dt
        x += v * dt
        t += dt
    return x


PEAK_G = 1.0 / distance(1.0)   # peak acceleration for a 1 m move


def write(name):
    """The scenario file (datasheet noise, seeded, with biases)."""
    keys = ([(0, 0, 0, 0, 0, 0, 0)] + [(t, 0, 0, 0, a, 0, 0) for t, a in profile(PEAK_G)] +
            [(END, 0, 0, 0, 0, 0, 0)])
    return pr.write_scenario(name, ["noise datasheet", "seed 9", "accel_bias_g 0.03 0.02 -0.04",
                                    "gyro_bias_dps 0.5 -0.8 1.2"], keys)


def true_motion(truth_path):
    """Velocity (m/s) and distance (m) along X from the simulator's truth
    file (lin_x in g at every tick): a list of (t, v, x)."""
    x = v = 0.0
    prev = None
    out = []
    for r in testlib.read_csv(truth_path):
        t = float(r["t"])
        if prev is not None:
            dt = t - prev
            v += float(r["lin_x"]) * G * dt
            x += v * dt
        out.append((t, v, x))
        prev = t
    return out


def true_distance(truth_path):
    """The distance at the end of the truth file, m."""
    return true_motion(truth_path)[-1][2]
