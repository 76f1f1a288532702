#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `mpirun -n 2 rime sweep`: the cases are dealt to both ranks, rank 0 writes the table, plots and resume
# state, and they are the serial sweep's byte for byte (wall time aside); a resume under mpirun too.
# usage: sweep_mpi.sh RIME MPIEXEC WORK_DIR
set -euo pipefail
rime=$1 mpiexec=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
mpi=("$mpiexec" --oversubscribe -n 2)
[ "$(id -u)" -ne 0 ] || mpi+=(--allow-run-as-root)  # Open MPI refuses root otherwise
# the studies profile: a flow stage of 4 R/U, so that the heat stage (and its checkpoints) comes soon
args=(--case hu --model studies --vary velocity=1,2,3 --resolution 5 --t-end 0.03 --quiet --threads 1 --checkpoint-steps 200)
table() { grep -v '^#' "$1/sweep.csv" | cut -d, -f1-7,9-; }  # column 8 is wall_seconds
same_as_serial() {
  [ "$(table "$out/serial")" = "$(table "$1")" ] || { echo "$1/sweep.csv differs from the serial sweep's"; diff <(table "$out/serial") <(table "$1"); exit 1; }
  cmp <(grep '^#' "$out/serial/sweep.csv") <(grep '^#' "$1/sweep.csv")
  for f in sweep_beta_max.svg sweep_icing_time.svg sweep_spreading.svg sweep_frozen_fraction.svg plot_sweep.gp; do cmp "$out/serial/$f" "$1/$f"; done
}
"$rime" sweep "${args[@]}" --out "$out/serial" > "$out/serial.log"
if grep -q "rank" "$out/serial.log"; then echo "a sweep without mpirun is one process"; exit 1; fi

"${mpi[@]}" "$rime" sweep "${args[@]}" --out "$out/ranks" > "$out/ranks.log"
# the three cases dealt in turn: velocity 1 and 3 to rank 0, velocity 2 to rank 1
grep -q "^rank 0 of 2: velocity = 1: beta_max" "$out/ranks.log"
grep -q "^rank 1 of 2: velocity = 2: beta_max" "$out/ranks.log"
grep -q "^rank 0 of 2: velocity = 3: beta_max" "$out/ranks.log"
[ "$(grep -c "^wrote " "$out/ranks.log")" -eq 1 ]  # rank 0 alone writes the table
[ -f "$out/ranks/sweep_args.txt" ]
same_as_serial "$out/ranks"

# a case cut short, resumed under mpirun from its checkpoint
rm "$out/ranks/velocity_3/summary.csv" "$out/ranks/sweep.csv"
"${mpi[@]}" "$rime" sweep --resume "$out/ranks" > "$out/resume.log"
grep -q "^rank 0 of 2: velocity = 3: resuming from $out/ranks/velocity_3/checkpoint.h5 at step" "$out/resume.log"
same_as_serial "$out/ranks"
cmp "$out/serial/velocity_3/run.csv" "$out/ranks/velocity_3/run.csv"

# SIGTERM to mpirun, which passes it to the ranks: each running case writes its checkpoint (which case
# runs then depends on the moment), rank 0 writes no table, and a resume under mpirun ends with the serial
# table
"${mpi[@]}" "$rime" sweep "${args[@]}" --out "$out/term" > "$out/term.log" 2>&1 &
pid=$!
until [ -f "$out/term/velocity_1/checkpoint.h5" ] && [ -f "$out/term/velocity_2/checkpoint.h5" ]; do
  kill -0 "$pid" 2> /dev/null || { echo "the sweep ended before both ranks' first checkpoints"; cat "$out/term.log"; exit 1; }
  sleep 0.02
done
kill -s TERM "$pid" || { echo "the sweep ended before SIGTERM"; exit 1; }
rc=0; wait "$pid" || rc=$?
[ "$rc" -ne 0 ] && [ ! -e "$out/term/sweep.csv" ] || { echo "SIGTERM: exit $rc, or a table written"; cat "$out/term.log"; exit 1; }
grep -q "^rime: sweep stopped by signal 15: [1-3] of 3 cases not finished" "$out/term.log"
"${mpi[@]}" "$rime" sweep --resume "$out/term" > "$out/term_resume.log"
same_as_serial "$out/term"
