#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `rime run --flow-only`: no heat crosses the wall and nothing freezes, and the run ends at the flow
# stage's end (4 R/U = 2.6 ms for the Hu droplet at 2 m/s), not at --t-end.
set -euo pipefail
rime=$1 out=$2
rm -rf "$out"
"$rime" run --case hu --resolution 4 --flow-only --t-end 1 --quiet --out "$out" > "$out.log"
grep -q "icing time *none (--flow-only)" "$out.log"
# t, frozen_fraction and heat_to_wall of the last row
awk -F, 'END { exit !($1 >= 0.0026 && $1 < 0.00262 && $7 == 0 && $12 == 0) }' "$out/run.csv"
