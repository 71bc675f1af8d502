#!/usr/bin/python3
"""compare_logs.py BASE.csv OTHER.csv: the counterfactual run (same recorded stylus, another
strategy) has identical stylus columns, and differs in p_d exactly from the first tick where
saturation acts in one of the runs (identical before it)."""
import sys

import numpy as np


def load(path):
    with open(path) as fh:
        header = fh.readline().strip().split(",")
    return header, np.loadtxt(path, delimiter=",", skiprows=1)


hb, a = load(sys.argv[1])
ho, b = load(sys.argv[2])
if hb != ho or a.shape != b.shape:
    sys.exit("compare_logs: FAIL: the logs have different columns or lengths")
col = {n: i for i, n in enumerate(hb)}
sty = [col[c] for c in ("stylus_x", "stylus_y", "stylus_z")]
if not np.array_equal(a[:, sty], b[:, sty]):
    sys.exit("compare_logs: FAIL: the stylus columns differ")
pd = [col[c] for c in ("p_d_x", "p_d_y", "p_d_z")]
sat = [col[c] for c in ("sat_x", "sat_y", "sat_z")]
saturated = np.any(a[:, sat] != 0, axis=1) | np.any(b[:, sat] != 0, axis=1)
if not saturated.any():
    sys.exit("compare_logs: FAIL: saturation never acts, nothing to compare")
first = int(np.argmax(saturated))
differs = np.any(a[:, pd] != b[:, pd], axis=1)
if differs[:first].any():
    sys.exit("compare_logs: FAIL: p_d differs at row %d, before saturation acts (row %d)"
             % (int(np.argmax(differs)), first))
if not differs[saturated].any():
    sys.exit("compare_logs: FAIL: p_d is the same where saturation acts")
print("compare_logs: OK: stylus identical; p_d identical for %d rows, differs on %d of the %d "
      "saturated rows" % (first, int(differs[saturated].sum()), int(saturated.sum())))
