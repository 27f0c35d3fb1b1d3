#!/usr/bin/env python3
"""Writes tests/fixtures/scipy/butter_designs.csv: Butterworth (b, a) coefficients from
scipy.signal.butter for a grid of orders and bands, the reference for DesignButterworth.
Needs SciPy (pip install scipy); the tests only read the CSV."""
import csv
import pathlib
import scipy
import scipy.signal as ss

designs = []
for order in (1, 2, 3, 4, 6, 8):
    designs.append((order, "lowpass", 1000.0, 4.0, 0.0))
    designs.append((order, "lowpass", 1000.0, 40.0, 0.0))
    designs.append((order, "highpass", 1000.0, 20.0, 0.0))
    designs.append((order, "bandpass", 1000.0, 20.0, 450.0))
    designs.append((order, "bandstop", 1000.0, 45.0, 55.0))
    designs.append((order, "lowpass", 125.0, 6.0, 0.0))

out = pathlib.Path(__file__).resolve().parent.parent / "tests/fixtures/scipy/butter_designs.csv"
with open(out, "w", newline="") as f:
    w = csv.writer(f)
    # band: 0 lowpass, 1 highpass, 2 bandpass, 3 bandstop (numeric, so msk::ReadCsv reads it)
    w.writerow(["design", "order", "band", "fs", "low", "high", "index", "b", "a"])
    for d, (order, band, fs, lo, hi) in enumerate(designs):
        wn = [lo, hi] if band in ("bandpass", "bandstop") else lo
        b, a = ss.butter(order, wn, band, fs=fs)
        for i in range(len(a)):
            code = ["lowpass", "highpass", "bandpass", "bandstop"].index(band)
            w.writerow([d, order, code, repr(fs), repr(lo), repr(hi), i, "%.17g" % b[i], "%.17g" % a[i]])
(out.parent / "README.md").write_text(
    "# SciPy fixtures\n\n`butter_designs.csv`: `scipy.signal.butter(order, Wn, btype, fs=fs)` (b, a) from SciPy "
    + scipy.__version__ + ", written by `scripts/make_butter_fixture.py`. Columns: design, order, band (0 low, 1 high, "
    "2 band-pass, 3 band-stop), fs, low, high (Hz), index, b, a.\n")
print("wrote", out)
