#!/usr/bin/env bash
# mesh_md5s.sh PROGRAM DATA_DIR [MODEL...]
# Meshes models of CGAL's data set with the command-line program PROGRAM at its defaults and prints,
# per model, its name and the MD5 of the Medit file: a change meant to leave the meshes alone (a
# refactoring, a speed-up of a stage) is checked against the list kept with the package:
#   benchmark/Meccano_3/mesh_md5s.sh build/examples/Meccano_3/meccano_mesh_3 build/data/meshes |
#     diff benchmark/Meccano_3/results/mesh_md5s.txt -
# Without MODEL, the models of that list (compact and CAD solids, a box meccano, the normals'
# partition; about two minutes on two cores).
set -euo pipefail
program=$1
data=$2
shift 2
models=("$@")
if [ ${#models[@]} -eq 0 ]; then
  models=(armadillo bear bunny00 hand sphere fandisk colored_tetra part cross retinal spool)
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for model in "${models[@]}"; do
  file=$(ls "$data/$model".* | head -1)
  if "$program" "$file" -o "$work/$model.mesh" --quiet > /dev/null 2>&1; then
    echo "$model $(md5sum < "$work/$model.mesh" | cut -c1-32)"
  else
    echo "$model failed"
  fi
done
