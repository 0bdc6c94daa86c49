#!/usr/bin/env bash
# time_command.sh RUNS THREADS INPUT PROGRAM [PROGRAM...]
# The wall time of the whole command-line run (read, check, mesh, write the mesh and the report), for
# each PROGRAM (a meccano_mesh_3 binary, with options if quoted: "build/.../meccano_mesh_3 --hausdorff"),
# RUNS times, interleaved so that the machine's drift falls on all of them alike; prints the times
# sorted and the median, per program. For comparing two revisions: build the other one elsewhere.
set -euo pipefail
runs=$1
threads=$2
input=$3
shift 3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
declare -A times
for run in $(seq "$runs"); do
  for k in $(seq $#); do
    program=${!k}
    start=$(date +%s.%N)
    $program "$input" -o "$work/mesh.mesh" --stats "$work/stats.json" --threads "$threads" --quiet > /dev/null 2>&1
    end=$(date +%s.%N)
    times[$k]="${times[$k]:-} $(echo "$end - $start" | bc)"
  done
done
for k in $(seq $#); do
  sorted=$(tr ' ' '\n' <<< "${times[$k]}" | sed '/^$/d' | sort -n | tr '\n' ' ')
  median=$(tr ' ' '\n' <<< "$sorted" | sed '/^$/d' | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}')
  echo "${!k}: median $median s ($sorted)"
done
