#!/usr/bin/python3
"""Checks an HDF5 episode written by `teleop-console --record` (docs/recording.md).

check_episode.py FILE [--killed] [--ticks N] [--decimation D]
  ACT datasets exist with the right shapes, dtypes and equal lengths; /raw/ datasets all have the
  same length; the ACT length matches the decimation; the root attributes are there. Every
  dataset is read in full (a corrupt chunk fails). --killed: the run was killed, so `complete`
  must be False and lengths > 0; otherwise `complete` is True and /raw/ has --ticks rows.
"""
import argparse
import math
import sys

import h5py
import numpy as np


def fail(msg):
    print("check_episode: FAIL: " + msg)
    sys.exit(1)


ap = argparse.ArgumentParser()
ap.add_argument("file")
ap.add_argument("--killed", action="store_true")
ap.add_argument("--ticks", type=int, default=0)
ap.add_argument("--decimation", type=int, default=20)
a = ap.parse_args()

f = h5py.File(a.file, "r")
for key in ["sim", "complete", "scenario_yaml", "scenario_name", "seed", "rate_hz",
            "record_rate_hz", "console_version", "plugins", "device_plugin", "controller_plugin",
            "feedback_plugin", "remote_plugin"]:
    if key not in f.attrs:
        fail("root attribute '%s' missing" % key)
if not isinstance(f.attrs["sim"], (bool, np.bool_)) or not f.attrs["sim"]:
    fail("attribute sim should be the boolean True, got %r" % f.attrs["sim"])
if "name:" not in f.attrs["scenario_yaml"] or "controller:" not in f.attrs["scenario_yaml"]:
    fail("scenario_yaml does not look like a resolved scenario")
if bool(f.attrs["complete"]) == a.killed:
    fail("complete = %r, expected %r" % (f.attrs["complete"], not a.killed))

act = {"observations/qpos": None, "observations/qvel": None, "observations/effort": None,
       "observations/ee_pose": 7, "observations/ft_wrench": 6, "action": 7, "observations/t": 0}
lengths = set()
dof = None
for name, cols in act.items():
    if name not in f:
        fail("dataset /%s missing" % name)
    d = f[name]
    if d.dtype != np.float64:
        fail("/%s: dtype %s, expected float64" % (name, d.dtype))
    if cols == 0:
        if d.ndim != 1:
            fail("/%s: expected 1-D" % name)
    else:
        if d.ndim != 2:
            fail("/%s: expected 2-D, got shape %s" % (name, d.shape))
        if cols is None:
            dof = dof or d.shape[1]
            if d.shape[1] != dof:
                fail("/%s: %d columns, qpos has %d" % (name, d.shape[1], dof))
        elif d.shape[1] != cols:
            fail("/%s: shape %s, expected (N, %d)" % (name, d.shape, cols))
    if d.compression != "gzip":
        fail("/%s: not deflate-compressed" % name)
    np.asarray(d[...])  # reads every chunk
    lengths.add(d.shape[0])
if len(lengths) != 1:
    fail("ACT datasets have different lengths: %s" % sorted(lengths))
n = lengths.pop()

raw_lengths = {}
for name, d in f["raw"].items():
    np.asarray(d[...])
    raw_lengths[name] = d.shape[0]
for name in ["t", "stylus", "p_h", "p_d", "p_c", "f_e", "f_h", "sat", "contact_state", "events"]:
    if name not in raw_lengths:
        fail("dataset /raw/%s missing" % name)
if len(set(raw_lengths.values())) != 1:
    fail("/raw/ datasets have different lengths: %s" % raw_lengths)
m = raw_lengths["t"]
if m == 0 or n == 0:
    fail("empty episode (raw %d rows, ACT %d rows)" % (m, n))
if n != math.ceil(m / a.decimation):
    fail("ACT has %d rows, expected ceil(%d / %d)" % (n, m, a.decimation))
if a.ticks and m != a.ticks:
    fail("/raw/ has %d rows, expected %d" % (m, a.ticks))
t = f["raw/t"][...]
if not np.all(np.diff(t) > 0):
    fail("/raw/t does not increase")
rate = float(f.attrs["record_rate_hz"])
q = f["observations/qpos"][...]
qv = f["observations/qvel"][...]
if n > 1 and not np.allclose(qv[1:], np.diff(q, axis=0) * rate, rtol=1e-9, atol=1e-12):
    fail("qvel is not the backward difference of qpos at %g Hz" % rate)
if not np.allclose(f["observations/t"][...], t[::a.decimation]):
    fail("/observations/t is not /raw/t decimated")
print("check_episode: OK: %s: %d raw rows, %d ACT rows (dof %d), complete=%s"
      % (a.file, m, n, dof, bool(f.attrs["complete"])))
