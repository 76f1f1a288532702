#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Read a rime run's run.h5: its field snapshots and its observer series.

Usage: python3 examples/python/read_run.py OUT/run.h5
Exits 1 if the file lacks a group or dataset that a finished run writes.
"""
import sys

import h5py
import numpy as np

if len(sys.argv) != 2:
    sys.exit("usage: read_run.py RUN_DIR/run.h5")
with h5py.File(sys.argv[1], "r") as f:
    missing = [g for g in ("case", "parameters", "fields", "observers") if g not in f]
    if missing:  # /observers is written when the run closes its output
        sys.exit(f"{sys.argv[1]}: no group {', '.join(missing)} (not a finished rime run?)")
    snapshots = sorted(f["fields"])  # 000000, 000001, ...
    if not snapshots:
        sys.exit(f"{sys.argv[1]}: no field snapshots")
    last = f["fields"][snapshots[-1]]
    obs = f["observers"]
    for name in ("t", "spreading", "frozen_fraction"):
        if name not in obs:
            sys.exit(f"{sys.argv[1]}: no dataset /observers/{name}")
    t, beta, frozen = (np.asarray(obs[n]).ravel() for n in ("t", "spreading", "frozen_fraction"))
    print(f"R/dx = {f['case'].attrs['droplet_radius'] / f['case'].attrs['dx']:.0f}, "
          f"{last['x'].shape[0]} particles (wall included)")
    print(f"field snapshots: {len(snapshots)}, the last at t = {last.attrs['t']:.6g} s")
    print(f"observer rows: {t.size}, t = {t[0]:.6g} .. {t[-1]:.6g} s")
    print(f"beta_max (largest spreading, wetted R/R_d): {beta.max():.3f}")
    print(f"frozen fraction at the end: {frozen[-1]:.4f}, icing time: {obs['icing_time'][-1]:.4g} s")
    fluid = np.asarray(last["kind"]).ravel() != 1  # kind: 0 liquid, 1 wall, 2 ice
    print(f"last snapshot: {fluid.sum()} droplet particles, mean T {np.asarray(last['T'])[fluid].mean():.2f} C")
    # the case as run: every parameter's value and where it came from (preset, file or flag)
    value, source = f["parameters/value"].attrs, f["parameters/source"].attrs
    text = lambda a: a.decode() if isinstance(a, bytes) else str(a)
    for name in ("numerics.resolution", "droplet.speed", "wall.temperature"):
        print(f"{name} = {text(value[name])} ({text(source[name])})")
