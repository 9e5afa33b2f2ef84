#!/usr/bin/python3
"""Reference impulses of the MZV, 2-hump EI and 3-hump EI shapers for tst_shaper_registry, computed from
the published formulas independently of the C++ code (plain Python, no third-party modules).

MZV: Klipper's klippy/extras/shaper_defs.py get_mzv_shaper: K = exp(-0.75 zeta pi / sqrt(1 - zeta^2)),
    A = [1 - 1/sqrt2, (sqrt2 - 1) K, (1 - 1/sqrt2) K^2] at [0, 0.375, 0.75] T_d, T_d = 2 pi / omega_d.
2-hump / 3-hump EI: shaper_defs.py get_2hump_ei_shaper / get_3hump_ei_shaper (cubics in zeta for each
    impulse's time in units of 1/f = 2 pi / omega_n and its amplitude, V = 5 %); for another V each
    amplitude is multiplied by the ratio of Singhose's undamped closed form at V and at 5 %:
    2 humps: X = (V^2 (sqrt(1 - V^2) + 1))^(1/3), A1 = A4 = (3X^2 + 2X + 3V^2)/(16X), A2 = A3 = 1/2 - A1;
    3 humps: A1 = A5 = (1 + 3V + 2 sqrt(2V(V+1)))/16, A2 = A4 = (1 - V)/4, A3 = 1 - 2(A1 + A2).
All amplitudes normalised to a unit sum.
Output klipper_shapers_reference.csv: method, omega_n [rad/s], zeta, V, index, time [s], amplitude.
Run: python3 make_klipper_shapers.py
"""
import csv
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))

T2 = [[0.0, 0.0, 0.0, 0.0], [0.49890, 0.16270, -0.54262, 6.16180], [0.99748, 0.18382, -1.58270, 8.17120],
      [1.49920, -0.09297, -0.28338, 1.85710]]
A2 = [[0.16054, 0.76699, 2.26560, -1.22750], [0.33911, 0.45081, -2.58080, 1.73650],
      [0.34089, -0.61533, -0.68765, 0.42261], [0.15997, -0.60246, 1.00280, -0.93145]]
T3 = [[0.0, 0.0, 0.0, 0.0], [0.49974, 0.23834, 0.44559, 12.4720], [0.99849, 0.29808, -2.36460, 23.3990],
      [1.49870, 0.10306, -2.01390, 17.0320], [1.99960, -0.28231, 0.61536, 5.40450]]
A3 = [[0.11275, 0.76632, 3.29160, -1.44380], [0.23698, 0.61164, -2.57850, 4.85220],
      [0.30008, -0.19062, -2.14560, 0.13744], [0.23775, -0.73297, 0.46885, -2.08650],
      [0.11244, -0.45439, 0.96382, -1.46000]]


def normalised(a):
    s = sum(a)
    return [x / s for x in a]


def mzv(wn, zeta, _v):
    df = math.sqrt(1 - zeta * zeta)
    k = math.exp(-0.75 * zeta * math.pi / df)
    td = 2 * math.pi / (wn * df)
    a1 = 1 - 1 / math.sqrt(2)
    return [0.0, 0.375 * td, 0.75 * td], normalised([a1, (math.sqrt(2) - 1) * k, a1 * k * k])


def two_hump_closed(v):
    x = (v * v * (math.sqrt(1 - v * v) + 1)) ** (1 / 3)
    a1 = (3 * x * x + 2 * x + 3 * v * v) / (16 * x)
    return [a1, 0.5 - a1, 0.5 - a1, a1]


def three_hump_closed(v):
    a1 = (1 + 3 * v + 2 * math.sqrt(2 * v * (v + 1))) / 16
    a2 = (1 - v) / 4
    return [a1, a2, 1 - 2 * (a1 + a2), a2, a1]


def expansion(wn, zeta, v, tc, ac, closed):
    tau = 2 * math.pi / wn
    poly = lambda c: sum(ci * zeta ** i for i, ci in enumerate(c))
    times = [poly(c) * tau for c in tc]
    amps = [poly(c) * closed(v)[i] / closed(0.05)[i] for i, c in enumerate(ac)]
    return times, normalised(amps)


def two_hump(wn, zeta, v):
    return expansion(wn, zeta, v, T2, A2, two_hump_closed)


def three_hump(wn, zeta, v):
    return expansion(wn, zeta, v, T3, A3, three_hump_closed)


CASES = [(10.0, 0.0, 0.05), (10.0, 0.05, 0.05), (12.709, 0.0844, 0.05), (2.83, 0.0935, 0.05),
         (40.0, 0.2, 0.05), (10.0, 0.1, 0.02), (10.0, 0.1, 0.1), (6.82, 0.15, 0.15), (10.0, 0.0, 0.1)]


def main():
    with open(os.path.join(HERE, "klipper_shapers_reference.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["method", "omega_n", "zeta", "V", "index", "time", "amplitude"])
        for name, design, max_zeta in [("mzv", mzv, 0.99), ("2hump_ei", two_hump, 0.3), ("3hump_ei", three_hump, 0.2)]:
            for wn, zeta, v in CASES:
                if zeta > max_zeta or (name == "mzv" and v != 0.05):
                    continue
                times, amps = design(wn, zeta, v)
                for i, (t, a) in enumerate(zip(times, amps)):
                    w.writerow([name, wn, zeta, v, i, "%.15g" % t, "%.15g" % a])


if __name__ == "__main__":
    main()
