#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `rime run --dimensions 3`: a coarse 3-D impact through its flow and into its heat stage, ending at
# --t-end, with 3-component positions in run.h5, rows in run.csv and its two curve plots.
set -euo pipefail
rime=$1 out=$2
rm -rf "$out"
"$rime" run --case hu --dimensions 3 --resolution 4 --flow-until 2e-4 --t-end 3e-3 --quiet --out "$out" > "$out.log"
grep -q "icing time" "$out.log"
h5ls "$out/run.h5/fields/000000/x" | grep -q ', 3}'
[ "$(wc -l < "$out/run.csv")" -gt 3 ]
awk -F, 'END { exit !($1 > 0.0029999 && $1 < 0.0030001) }' "$out/run.csv"  # the last row at --t-end
grep -q '<polyline' "$out/run_spreading.svg"
grep -q '<polyline' "$out/run_frozen_fraction.svg"
