#!/usr/bin/python3
"""Reference output for tst_zero_phase_filter: scipy.signal.butter + filtfilt (default padding).

Run from this folder: /usr/bin/python3 make_filtfilt.py  (writes filtfilt_reference.csv)
Each case: a row "case,order,cutoff_hz,rate_hz,n", then the filter's b and a rows, then n rows "x,y".
"""
import numpy as np
from scipy import signal

cases = [(5, 50.0, 1000.0, 1500), (2, 10.0, 500.0, 800), (8, 120.0, 1000.0, 600), (1, 3.0, 100.0, 40)]
rng = np.random.default_rng(7)
with open("filtfilt_reference.csv", "w") as out:
    for order, fc, fs, n in cases:
        t = np.arange(n) / fs
        # a step, a low tone, a tone above the cut-off and noise: edges, pass band and stop band
        x = (t > 0.3 * n / fs).astype(float) + 0.5 * np.sin(2 * np.pi * 0.05 * fs * t) \
            + 0.3 * np.sin(2 * np.pi * 0.3 * fs * t) + 0.05 * rng.standard_normal(n)
        b, a = signal.butter(order, fc, btype="low", fs=fs)
        y = signal.filtfilt(b, a, x)
        out.write(f"case,{order},{fc!r},{fs!r},{n}\n")
        out.write("b," + ",".join(repr(v) for v in b) + "\n")
        out.write("a," + ",".join(repr(v) for v in a) + "\n")
        for xi, yi in zip(x, y):
            out.write(f"{xi!r},{yi!r}\n")
