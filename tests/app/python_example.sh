#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The README's Python example reads a short run's run.h5 (Debian's python3 with python3-h5py).
set -euo pipefail
rime=$1 out=$2 example=$3
rm -rf "$out"
"$rime" run --case hu --resolution 6 --quiet --out "$out" > "$out.log"
/usr/bin/python3 "$example" "$out/run.h5" > "$out.read"
grep -q "^field snapshots: " "$out.read"
grep -q "^numerics.resolution = 6 (flag)$" "$out.read"
grep -q "^droplet.speed = 2 (preset)$" "$out.read"
