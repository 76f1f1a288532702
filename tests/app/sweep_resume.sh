#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `rime sweep --resume DIR`: a sweep whose cases were cut short (a finished case's summary.csv deleted, a
# case never started, a sweep stopped by SIGTERM) continues from DIR alone, reuses the finished cases,
# resumes the cut ones from their checkpoints, and ends with the uninterrupted sweep's table (wall time
# aside), plots and gnuplot script. Options given with --resume must be the stored ones (exit 2).
set -euo pipefail
rime=$1 out=$2
rm -rf "$out" && mkdir -p "$out"
# the studies profile: a flow stage of 4 R/U, so that the heat stage (and its checkpoints) comes soon
args=(--case hu --model studies --vary velocity=1,2,3 --resolution 5 --t-end 0.03 --quiet --threads 1)
table() { grep -v '^#' "$1/sweep.csv" | cut -d, -f1-7,9-; }  # column 8 is wall_seconds
same_as_whole() {
  [ "$(table "$out/whole")" = "$(table "$1")" ] || { echo "$1/sweep.csv differs from the uninterrupted sweep's"; diff <(table "$out/whole") <(table "$1"); exit 1; }
  for f in sweep_beta_max.svg sweep_icing_time.svg sweep_spreading.svg sweep_frozen_fraction.svg plot_sweep.gp; do cmp "$out/whole/$f" "$1/$f"; done
}
# the uninterrupted sweep, without checkpoints: a checkpoint changes nothing of a run
"$rime" sweep "${args[@]}" --checkpoint-seconds 0 --out "$out/whole" > /dev/null
[ "$(table "$out/whole" | wc -l)" -eq 4 ]
for v in 1 2 3; do [ -f "$out/whole/velocity_$v/summary.csv" ]; done
[ -f "$out/whole/sweep_args.txt" ]

# a sweep cut short by hand: velocity_1 finished (its wall time marked, to see it reused, not rerun),
# velocity_2 cut after its last checkpoint, velocity_3 never started, and no table or plots
cut=$out/cut
"$rime" sweep "${args[@]}" --checkpoint-steps 200 --out "$cut" > /dev/null
sed -i 's/^wall_seconds,.*/wall_seconds,12345/' "$cut/velocity_1/summary.csv"
rm "$cut/velocity_2/summary.csv" && [ -f "$cut/velocity_2/checkpoint.h5" ]
rm -r "$cut/velocity_3" "$cut"/sweep*.svg "$cut/sweep.csv" "$cut/plot_sweep.gp"
"$rime" sweep --resume "$cut" > "$out/cut.log"
grep -q "velocity = 1: finished, reused" "$out/cut.log"
grep -qE "velocity = 2: resuming from $cut/velocity_2/checkpoint.h5 at step [1-9][0-9]*[02468]00$" "$out/cut.log"  # its last, a multiple of 200
[ "$(awk -F, 'NR == 3 { print $8 }' "$cut/sweep.csv")" = 12345 ]
same_as_whole "$cut"
# the resumed case's output is the uninterrupted run's, bit for bit
cmp "$out/whole/velocity_2/run.csv" "$cut/velocity_2/run.csv"
h5diff "$out/whole/velocity_2/run.h5" "$cut/velocity_2/run.h5"

# a case resumed from a checkpoint in its heat stage (its last, with one every step) still draws the
# whole flow stage's spreading curve
heat=$out/heat
"$rime" sweep "${args[@]}" --checkpoint-steps 1 --out "$heat" > /dev/null
rm "$heat/velocity_2/summary.csv" "$heat/sweep.csv"
"$rime" sweep --resume "$heat" > "$out/heat.log"
grep -q "velocity = 2: resuming from $heat/velocity_2/checkpoint.h5 at step" "$out/heat.log"
same_as_whole "$heat"

# SIGTERM while velocity_2 runs: its checkpoint written, no table, exit 143; then --resume
term=$out/term
"$rime" sweep "${args[@]}" --checkpoint-steps 100 --out "$term" > "$out/term.log" 2>&1 &
pid=$!
while [ ! -f "$term/velocity_2/checkpoint.h5" ]; do
  kill -0 "$pid" 2> /dev/null || { echo "the sweep ended before velocity_2's first checkpoint"; cat "$out/term.log"; exit 1; }
  sleep 0.02
done
kill -s TERM "$pid" || { echo "the sweep ended before SIGTERM"; exit 1; }
rc=0; wait "$pid" || rc=$?
[ "$rc" -eq 143 ] || { echo "expected exit code 143 after SIGTERM, got $rc"; cat "$out/term.log"; exit 1; }
[ ! -e "$term/sweep.csv" ] && [ ! -e "$term/velocity_2/summary.csv" ]
grep -q "rime sweep --resume $term" "$out/term.log"
"$rime" sweep --resume "$term" > "$out/term_resume.log"
grep -q "velocity = 2: resuming from" "$out/term_resume.log"
same_as_whole "$term"
cmp "$out/whole/velocity_2/run.csv" "$term/velocity_2/run.csv"

# a checkpoint that does not read (cut short) is named and its case runs again from its start
rm "$term/velocity_1/summary.csv" && head -c 100 "$term/velocity_1/checkpoint.h5" > "$out/cut.h5"
mv "$out/cut.h5" "$term/velocity_1/checkpoint.h5"
"$rime" sweep --resume "$term" > "$out/unreadable.log" 2> /dev/null
grep -q "velocity = 1: cannot resume (.*$term/velocity_1/checkpoint.h5.*): running it again from its start" "$out/unreadable.log"
same_as_whole "$term"

# a finished sweep resumed reruns nothing; the options it is given must be its own
"$rime" sweep --resume "$term" --resolution 5 --threads 2 > "$out/again.log"
[ "$(grep -c "finished, reused" "$out/again.log")" -eq 3 ]
bad() {  # expected message, then the options
  local expected=$1; shift
  local rc=0; "$rime" sweep "$@" > /dev/null 2> "$out/bad.err" || rc=$?
  [ "$rc" -eq 2 ] || { echo "exit $rc, not 2, for $*"; exit 1; }
  grep -qF -- "$expected" "$out/bad.err" || { echo "no '$expected' in:"; cat "$out/bad.err"; exit 1; }
}
bad "--resume $term: --vary velocity=1,2 differs from the sweep's velocity=1,2,3 ($term/sweep_args.txt)" --resume "$term" --vary velocity=1,2
bad "--resume $term: --resolution 6 differs from the sweep's 5 ($term/sweep_args.txt)" --resume "$term" --resolution 6
bad "--resume $term: --flow-only was not given to the sweep ($term/sweep_args.txt)" --resume "$term" --flow-only
bad "--resume $term: --out is the sweep's directory, DIR itself" --resume "$term" --out "$out/elsewhere"
bad "--resume $out/nothing: no sweep_args.txt there (not a sweep's directory)" --resume "$out/nothing"
bad "--vary NAME=v1,v2,... is required (or --resume DIR)" --case hu
# a sweep's case continues through its sweep, not as a run of its own
rc=0; "$rime" run --resume "$cut/velocity_2" > /dev/null 2> "$out/bad.err" || rc=$?
[ "$rc" -eq 2 ] && grep -qF "$cut/velocity_2/checkpoint.h5 is a sweep's case: continue it with rime sweep --resume" "$out/bad.err"
