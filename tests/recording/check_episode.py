#!/usr/bin/python3
"""Checks an HDF5 episode written by `teleop-console --record` (docs/recording.md).

check_episode.py FILE [--killed] [--ticks N] [--decimation D] [--images WxH] [--gui]
  ACT datasets exist with the right shapes, dtypes and equal lengths; /raw/ datasets all have the
  same length; the ACT length matches the decimation; the root attributes are there. Every
  dataset is read in full (a corrupt chunk fails). --killed: the run was killed, so `complete`
  must be False and lengths > 0; otherwise `complete` is True and /raw/ has --ticks rows.
  ACT rows are the ticks that are multiples of the decimation (a GUI recording can start at any
  tick). --images WxH: /observations/images/view is N x H x W x 3 uint8, compressed, a real
  render (many colours), with /observations/image_ticks/view and `repeated_frames`. --gui: the
  episode says it was recorded from the GUI.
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
ap.add_argument("--images", default="")
ap.add_argument("--gui", action="store_true")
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
ticks = f["raw/tick"][...]
on_row = ticks % a.decimation == 0
if n != int(np.count_nonzero(on_row)):
    fail("ACT has %d rows, expected %d (ticks that are multiples of %d)"
         % (n, np.count_nonzero(on_row), a.decimation))
if ticks[0] == 0 and n != math.ceil(m / a.decimation):
    fail("ACT has %d rows, expected ceil(%d / %d)" % (n, m, a.decimation))
if not np.all(np.diff(ticks) == 1):
    fail("/raw/tick has gaps")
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
if not np.allclose(f["observations/t"][...], t[on_row]):
    fail("/observations/t is not /raw/t decimated")
if a.gui and f.attrs.get("recorded_from") != "gui":
    fail("attribute recorded_from = %r, expected 'gui'" % f.attrs.get("recorded_from"))
if a.images:
    w, h = (int(x) for x in a.images.split("x"))
    if "observations/images/view" not in f:
        fail("dataset /observations/images/view missing")
    img = f["observations/images/view"]
    if img.dtype != np.uint8 or img.shape != (n, h, w, 3):
        fail("images/view: %s %s, expected uint8 (%d, %d, %d, 3)" % (img.dtype, img.shape, n, h, w))
    if img.chunks is None or img.compression != "gzip":
        fail("images/view: not chunked and deflate-compressed")
    frames = img[...]
    it = f["observations/image_ticks/view"][...]
    if it.shape != (n,):
        fail("image_ticks/view: shape %s, expected (%d,)" % (it.shape, n))
    rep = int(img.attrs["repeated_frames"])
    if not 0 <= rep < n:
        fail("repeated_frames = %d of %d frames" % (rep, n))
    act_ticks = ticks[on_row]
    if np.any(it > act_ticks):
        fail("a frame shows a tick after its ACT row")
    if np.count_nonzero(it == act_ticks) < n - rep:
        fail("%d frames show their own row's tick, expected %d" % (np.count_nonzero(it == act_ticks), n - rep))
    mid = frames[n // 2].reshape(-1, 3).astype(np.int64)
    _, counts = np.unique(mid[:, 0] * 65536 + mid[:, 1] * 256 + mid[:, 2], return_counts=True)
    colours = len(counts)
    # A failed render is a solid colour; the ideal-point scene at 320x240 has ~40 colours.
    if colours < 20 or counts.max() > 0.9 * len(mid):
        fail("images/view frame %d has %d colours (the commonest covers %.0f%%): not a real "
             "render" % (n // 2, colours, 100.0 * counts.max() / len(mid)))
    print("check_episode: images/view %s, %d repeated, frame %d has %d colours"
          % (img.shape, rep, n // 2, colours))
print("check_episode: OK: %s: %d raw rows, %d ACT rows (dof %d), complete=%s"
      % (a.file, m, n, dof, bool(f.attrs["complete"])))
