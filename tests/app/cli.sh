#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The command line tells: its version, every option's default in --help, the verification cases by
# name, and an unknown case refused (exit 2) with the ones there are.
set -euo pipefail
rime=$1 out=$2
rm -rf "$out"; mkdir -p "$out"
"$rime" --version | grep -Eq '^rime [0-9]+\.[0-9]+\.[0-9]+$'
"$rime" run --help > "$out/help"
grep -Eq -- '--resolution .*=10$' "$out/help"      # the defaults a user otherwise cannot see
grep -Eq -- '--t-end .*=10$' "$out/help"
grep -Eq -- '--every .*=0.0002$' "$out/help"
grep -Eq -- "--artificial-viscosity .*=the case's$" "$out/help"
"$rime" verify --list > "$out/list"
grep -q "^default:" "$out/list" && grep -q "laplace" "$out/list" && grep -q "oscillation-damping" "$out/list"
set +e
"$rime" verify no-such-case > "$out/unknown.out" 2> "$out/unknown.err"
rc=$?
set -e
[ "$rc" -eq 2 ]
grep -q "unknown verification case 'no-such-case'; the cases: hydrostatic, laplace" "$out/unknown.err"
# --threads runs, with the same result as the default thread count
"$rime" run --case hu --resolution 4 --flow-only --flow-times 0.5 --threads 1 --quiet --out "$out/one" > /dev/null
"$rime" run --case hu --resolution 4 --flow-only --flow-times 0.5 --quiet --out "$out/all" > /dev/null
cmp "$out/one/run.csv" "$out/all/run.csv"
