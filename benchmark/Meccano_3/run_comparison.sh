#!/usr/bin/env bash
# The comparison of README.md: Meccano_3, TetGen and Mesh_3 on the default corpus of CGAL data models
# (or on the files given), written to benchmark/Meccano_3/results/comparison.{md,csv}.
# Run from the repository root after the build: benchmark/Meccano_3/run_comparison.sh [INPUT...]
set -euo pipefail
cd "$(dirname "$0")/../.."
data=build/data/meshes
corpus=(armadillo bunny00 bear dino hand homer fandisk triceratops retinal tripod)
inputs=("$@")
[ ${#inputs[@]} -eq 0 ] && for m in "${corpus[@]}"; do inputs+=("$data/$m.off"); done
mkdir -p benchmark/Meccano_3/results
build/benchmark/Meccano_3/compare_meshers --runs 3 --csv benchmark/Meccano_3/results/comparison.csv "${inputs[@]}" \
  | tee benchmark/Meccano_3/results/comparison.md
