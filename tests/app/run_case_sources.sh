#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A run's case comes from the preset, then the case file's keys, then the command line's options: an
# option beats the file, and the summary and run.h5 say where every parameter came from.
set -euo pipefail
rime=$1 out=$2 cases=$3
rm -rf "$out"
# cases/hu_2ms.toml says resolution = 10 and contact_angle = 60; --resolution 6 must win over the file
"$rime" run --file "$cases/hu_2ms.toml" --resolution 6 --velocity 1.5 --flow-only --flow-times 0.2 --out "$out" > "$out.log"
grep -q "^  numerics.resolution = 6 (flag)$" "$out.log"
grep -q "^  droplet.speed = 1.5 (flag)$" "$out.log"
grep -q "^  run.heat = false (flag)$" "$out.log"
grep -q "^  surface.contact_angle = 60 (file)$" "$out.log"
grep -q "^  droplet.temperature = 20 (file)$" "$out.log"     # the file names it, with the preset's value
grep -q "^  droplet.viscosity = 0.001 (preset)$" "$out.log"
h5dump -a /parameters/value/numerics.resolution "$out/run.h5" | grep -q '"6"'
h5dump -a /parameters/source/numerics.resolution "$out/run.h5" | grep -q '"flag"'
h5dump -a /parameters/source/surface.contact_angle "$out/run.h5" | grep -q '"file"'
# the run itself is at the flag's resolution: dx = R / 6
h5dump -a /case/dx "$out/run.h5" | grep -q "(0): 0.000216667"
# without the flag the file's resolution holds, and says so
rm -rf "$out"
"$rime" run --file "$cases/hu_2ms.toml" --flow-only --flow-times 0.05 --out "$out" > "$out.log"
grep -q "^  numerics.resolution = 10 (file)$" "$out.log"
# a value out of range is refused in the same words from a flag, a case file and --vary: the parameter's
# case-file name, the value and the allowed range (the case layer's table); exit code 2, bad input
refused="droplet.speed = 99.000000 is out of range for the impact speed (allowed: [0, 50) m/s)"
rc=0; "$rime" run --case hu --velocity 99 --out "$out" 2> "$out.err" || rc=$?
[ "$rc" -eq 2 ]
grep -qF -- "--velocity: $refused" "$out.err"
printf '[droplet]\nspeed = 99\n' > "$out.toml"
rc=0; "$rime" run --file "$out.toml" --out "$out" 2> "$out.err" || rc=$?
[ "$rc" -eq 2 ]
grep -qF -- "$out.toml:2:9: $refused" "$out.err"
rc=0; "$rime" sweep --case hu --vary velocity=1,99 --out "$out" 2> "$out.err" || rc=$?
[ "$rc" -eq 2 ]
grep -qF -- "--vary: $refused" "$out.err"
