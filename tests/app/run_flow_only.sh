#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `rime run --flow-only`: no heat crosses the wall and nothing freezes, and the run ends at the flow
# stage's limit, not at --t-end: here the studies profile's 4 R/U (2.6 ms for the Hu droplet at 2 m/s); the
# default's is 60 R/U, at rest or not (test_case_file.cpp).
set -euo pipefail
rime=$1 out=$2
rm -rf "$out"
"$rime" run --case hu --resolution 4 --model studies --flow-only --t-end 1 --quiet --out "$out" > "$out.log"
grep -q "icing time *none (--flow-only)" "$out.log"
# t, frozen_fraction and heat_to_wall of the last row
awk -F, 'END { exit !($1 >= 0.0026 && $1 < 0.00262 && $7 == 0 && $12 == 0) }' "$out/run.csv"
# its spreading curve is plotted; there is no frozen fraction to plot
grep -q '<polyline' "$out/run_spreading.svg"
[ ! -e "$out/run_frozen_fraction.svg" ]
# --flow-times gives the flow stage in droplet times R/U: 2 R/U = 1.3 ms at 2 m/s
rm -rf "$out"
"$rime" run --case hu --resolution 4 --flow-only --flow-times 2 --quiet --out "$out" > "$out.log"
awk -F, 'END { exit !($1 >= 0.0013 && $1 < 0.00132) }' "$out/run.csv"
# ... and is either that or --flow-until, not both
if "$rime" run --case hu --resolution 4 --flow-only --flow-times 2 --flow-until 0.001 --quiet --out "$out" 2> "$out.err"; then exit 1; fi
grep -q "excludes" "$out.err"
# a flow stage of no length is refused (0 had run the default 4 R/U)
if "$rime" run --case hu --resolution 4 --flow-only --flow-times 0 --quiet --out "$out" 2> "$out.err"; then exit 1; fi
grep -q "flow-times" "$out.err"
# the artificial viscosity held at its R/dx = 4 value: alpha = 0.1 * 8 / 4 = 0.2 at R/dx = 8, as run.h5 records
rm -rf "$out"
"$rime" run --case hu --resolution 8 --artificial-viscosity-resolution 4 --flow-only --flow-times 0.1 --quiet --out "$out" > "$out.log"
h5dump -a /case/artificial_viscosity "$out/run.h5" | grep -q "(0): 0.2$"
grep -q "artificial viscosity alpha   0.2 " "$out.log"
# the preset holds alpha h c / 8 at its R/dx = 20 value on finer lattices: alpha 0.15 at R/dx = 30; 0 takes it off
rm -rf "$out"
"$rime" run --case hu --resolution 30 --flow-only --flow-times 0.005 --quiet --out "$out" > "$out.log"
h5dump -a /case/artificial_viscosity "$out/run.h5" | grep -q "(0): 0.15$"
rm -rf "$out"
"$rime" run --case hu --resolution 30 --artificial-viscosity-resolution 0 --flow-only --flow-times 0.005 --quiet --out "$out" > "$out.log"
h5dump -a /case/artificial_viscosity "$out/run.h5" | grep -q "(0): 0.1$"
# ... and refused, naming it, where alpha would pass 1
if "$rime" run --case hu --resolution 80 --artificial-viscosity-resolution 4 --flow-only --quiet --out "$out" 2> "$out.err"; then exit 1; fi
grep -q "alpha at this resolution" "$out.err"
# the particle shifting held the same way: A = 0.5 * 8 / 4 = 1 at R/dx = 8
rm -rf "$out"
"$rime" run --case hu --resolution 8 --particle-shifting 0.5 --particle-shifting-resolution 4 --flow-only --flow-times 0.1 --quiet --out "$out" > "$out.log"
h5dump -a /case/particle_shifting "$out/run.h5" | grep -q "(0): 1$"
# ... and refused past Skillen et al.'s A = 6 (A = 10 at R/dx = 80)
if "$rime" run --case hu --resolution 80 --particle-shifting 0.5 --particle-shifting-resolution 4 --flow-only --quiet --out "$out" 2> "$out.err"; then exit 1; fi
grep -q "particle shifting A at this resolution" "$out.err"
