#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The command line tells: its version, every option's default in --help, the verification cases by
# name, an unknown case refused (exit 2) with the ones there are, a model profile's verification cases,
# how the flow stage ended, and progress with ETA for a run's stages and for a sweep.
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
# a model profile runs the surface cases with its numerics, under its name, and refuses the others
"$rime" verify --model settling --scale 0.25 oscillation > "$out/profile.out" || true
grep -Eq '^oscillation-settling +[0-9.e+-]+ ' "$out/profile.out"
set +e
"$rime" verify --model settling hydrostatic > /dev/null 2> "$out/profile.err"
rc=$?
set -e
[ "$rc" -eq 2 ]
grep -q "^rime: --model settling: case 'hydrostatic' does not take a model profile; these do: laplace," "$out/profile.err"
# the summary says how the flow stage ended: the settling profile's drop comes to rest (at R/dx = 6 by
# 11.4 R/U, past the studies' fixed 4 R/U), a --flow-until ends it at its limit
"$rime" run --case hu --resolution 6 --model settling --t-end 0.03 --quiet --out "$out/rest" > "$out/rest.log"
rest=$(sed -nE 's/^  flow stage +[0-9.]+ ms \(([0-9.]+) R\/U\), ended at rest$/\1/p' "$out/rest.log")
[ -n "$rest" ] && awk -v r="$rest" 'BEGIN { exit !(r > 4.0 && r < 60.0) }'
"$rime" run --case hu --resolution 4 --t-end 0.002 --flow-until 0.0005 --quiet --out "$out/limit" > "$out/limit.log"
grep -q "^  flow stage .* ended at its limit (--flow-until), not at rest$" "$out/limit.log"
# --threads runs, with the same result as the default thread count
"$rime" run --case hu --resolution 4 --flow-only --flow-times 0.5 --threads 1 --quiet --out "$out/one" > /dev/null
"$rime" run --case hu --resolution 4 --flow-only --flow-times 0.5 --quiet --out "$out/all" > /dev/null
cmp "$out/one/run.csv" "$out/all/run.csv"
# a run's flow stage tells its ETA; a parallel sweep prints each case's progress as it runs, with the
# case's ETA and the whole sweep's (before, it printed nothing until a case ended)
"$rime" run --case hu --resolution 4 --flow-only --flow-times 0.5 --out "$out/eta" > "$out/eta.log"
grep -Eq '^  t = .* flow .* ETA +[0-9.]+ s \(flow\)$' "$out/eta.log"
"$rime" sweep --case hu --vary velocity=1,2 --resolution 4 --flow-only --flow-times 0.5 --threads 2 --out "$out/sweep" > "$out/sweep.log"
grep -Eq '^velocity = 1: t = .* ETA .*  \| sweep [0-2] of 2 cases done, [0-9]+ %, wall [0-9.]+ s, ETA ' "$out/sweep.log"
grep -Eq '^velocity = 2: t = .* \| sweep ' "$out/sweep.log"
grep -q ' | sweep 2 of 2 cases done, 100 %, wall ' "$out/sweep.log"
