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
