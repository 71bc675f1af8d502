#!/usr/bin/python3
"""make_bad.py GOOD.h5 DIR: writes the bad episodes of the tests into DIR: not_hdf5.h5 (text),
truncated.h5 (the first 64 KiB of GOOD), missing.h5 (GOOD without /raw/stylus) and badshape.h5
(/raw/stylus with 2 columns)."""
import os
import sys

import h5py

good, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
with open(os.path.join(out, "not_hdf5.h5"), "w") as fh:
    fh.write("t,x,y,z\n0,0,0,0\n")
with open(good, "rb") as src, open(os.path.join(out, "truncated.h5"), "wb") as dst:
    dst.write(src.read(65536))
with h5py.File(good, "r") as src, h5py.File(os.path.join(out, "missing.h5"), "w") as dst:
    for k, v in src.attrs.items():
        dst.attrs[k] = v
    g = dst.create_group("raw")
    for name in src["raw"]:
        if name != "stylus":
            g.create_dataset(name, data=src["raw"][name][...])
with h5py.File(good, "r") as src, h5py.File(os.path.join(out, "badshape.h5"), "w") as dst:
    g = dst.create_group("raw")
    g.create_dataset("t", data=src["raw/t"][...])
    g.create_dataset("stylus", data=src["raw/stylus"][:, :2])
print("make_bad: wrote not_hdf5.h5, truncated.h5, missing.h5, badshape.h5 in " + out)
