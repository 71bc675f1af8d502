#!/usr/bin/env python3
"""Writes ideal-wall-demo-stylus.csv: a stylus recording (device frame, z up, 500 Hz) that
approaches the wall, presses, presses harder (so saturation engages), slides along a loop and
lifts. A 9 Hz, 80 um tremor rides on top so the tremor filter has something to remove.
Deterministic: rerunning it reproduces the committed file byte for byte."""
import math

RATE = 500
DURATION = 30.0


def smooth(u):
    """Minimum-jerk blend 0 -> 1 for u in [0, 1]."""
    u = min(max(u, 0.0), 1.0)
    return u * u * u * (10 - 15 * u + 6 * u * u)


def blend(t, t0, t1, a, b):
    return a + (b - a) * smooth((t - t0) / (t1 - t0))


def stylus(t):
    z_free, z_press, z_deep = 0.020, -0.016, -0.030
    x = y = 0.0
    if t < 1.0:
        z = z_free
    elif t < 4.0:
        z = blend(t, 1.0, 4.0, z_free, z_press)
    elif t < 5.0:
        z = blend(t, 4.0, 5.0, z_press, z_deep)
    elif t < 6.0:
        z = blend(t, 5.0, 6.0, z_deep, z_press)
    elif t < 20.0:
        # slide: one loop of a 30 mm circle, then a straight stroke back to the start
        u = smooth((t - 6.0) / 14.0)
        a = 2.0 * math.pi * u
        x = 0.03 * math.sin(a)
        y = 0.03 * (1.0 - math.cos(a))
        z = z_press + 0.003 * math.sin(2.0 * math.pi * 0.25 * (t - 6.0))
    elif t < 24.0:
        z = blend(t, 20.0, 24.0, z_press, z_free)
    else:
        z = z_free
    tremor = 80e-6 * math.sin(2.0 * math.pi * 9.0 * t)
    roll = math.radians(2.0) * math.sin(2.0 * math.pi * 0.1 * t)
    return x + tremor, y + 0.5 * tremor, z + 0.3 * tremor, roll


def main():
    with open("ideal-wall-demo-stylus.csv", "w", newline="\n") as f:
        f.write("t,x,y,z,qx,qy,qz,qw\n")
        for i in range(int(DURATION * RATE) + 1):
            t = i / RATE
            x, y, z, roll = stylus(t)
            qx, qw = math.sin(roll / 2.0), math.cos(roll / 2.0)
            f.write(f"{t:.3f},{x:.6f},{y:.6f},{z:.6f},{qx:.9f},0,0,{qw:.9f}\n")


if __name__ == "__main__":
    main()
