"""Scenarios the pipeline tests share, generated (seeded) into build/test-tmp."""
import math
import random

import pipeline_run as pr


def body_rate(droll, dpitch, dyaw, roll, pitch):
    """Largest body-axis rate (deg/s) for Euler rates (deg/s) at an attitude:
    p = roll' - yaw' sin(pitch), q = pitch' cos(roll) + yaw' sin(roll) cos(pitch),
    r = -pitch' sin(roll) + yaw' cos(roll) cos(pitch)."""
    r, p = math.radians(roll), math.radians(pitch)
    wx = droll - dyaw * math.sin(p)
    wy = dpitch * math.cos(r) + dyaw * math.sin(r) * math.cos(p)
    wz = -dpitch * math.sin(r) + dyaw * math.cos(r) * math.cos(p)
    return max(abs(wx), abs(wy), abs(wz))


def dynamic_keys():
    rnd = random.Random(2024)
    keys = [(0.0, 0, 0, 0, 0, 0, 0), (3.0, 0, 0, 0, 0, 0, 0)]
    t, roll, pitch, yaw = 3.0, 0.0, 0.0, 0.0
    max_rate = 0.0
    while t < 58.0:
        # A rotation to a new attitude at 50..200 deg/s on its largest axis.
        nr = rnd.uniform(-60, 60)
        np_ = rnd.uniform(-50, 50)
        ny = yaw + rnd.uniform(-180, 180)
        rate = rnd.uniform(50, 200)
        # The duration that keeps the body rate (what the gyro measures, from
        # the Euler rates) at `rate` at most along the whole segment.
        dt = 0.05
        for k in range(21):
            f = k / 20.0
            r_, p_ = roll + (nr - roll) * f, pitch + (np_ - pitch) * f
            w = body_rate((nr - roll), (np_ - pitch), (ny - yaw), r_, p_)
            dt = max(dt, w / rate)
        max_rate = max(max_rate, max(body_rate((nr - roll) / dt, (np_ - pitch) / dt, (ny - yaw) / dt,
                                               roll + (nr - roll) * k / 20.0,
                                               pitch + (np_ - pitch) * k / 20.0) for k in range(21)))
        t += dt
        roll, pitch, yaw = nr, np_, ny
        keys.append((t, roll, pitch, yaw, 0, 0, 0))
        # Hold, with a burst of 0.5 g along a random world axis half the time.
        hold = rnd.uniform(0.6, 1.6)
        if rnd.random() < 0.5:
            axis = rnd.randrange(3)
            sign = rnd.choice((-0.5, 0.5))
            a = [0, 0, 0]
            a[axis] = sign
            ramp, burst = 0.05, rnd.uniform(0.3, 0.7)
            keys.append((t + 0.1, roll, pitch, yaw, 0, 0, 0))
            keys.append((t + 0.1 + ramp, roll, pitch, yaw, *a))
            keys.append((t + 0.1 + ramp + burst, roll, pitch, yaw, *a))
            keys.append((t + 0.1 + 2 * ramp + burst, roll, pitch, yaw, 0, 0, 0))
            hold = max(hold, 0.2 + 2 * ramp + burst + 0.1)
        t += hold
        keys.append((t, roll, pitch, yaw, 0, 0, 0))
    return keys, t, max_rate




def dynamic60():
    """60 s of rotations up to 200 deg/s and bursts of 0.5 g, with noise and
    biases. Returns (path, end_time, fastest_rate_deg_s, n_keyframes)."""
    keys, end, max_rate = dynamic_keys()
    path = pr.write_scenario("dynamic60.csv", [
        "noise datasheet", "seed 5", "accel_bias_g -0.03 0.05 -0.02",
        "gyro_bias_dps -1.0 2.0 -1.5"], keys)
    return path, end, max_rate, len(keys)
