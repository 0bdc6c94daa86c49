#!/usr/bin/env bash
# run_fuzz.sh BUILD FUZZ_BUILD RUNS: builds the fuzz target of the input layer with Clang's libFuzzer
# and runs it RUNS times (fixed seed) from a seed corpus: CGAL's files under 16 KB in BUILD/data and
# the malformed files the hardening tests wrote in BUILD. Fails on a crash, a sanitizer report, a
# leak or a hang (10 s per input); the input that did it is left in FUZZ_BUILD/artifact-*.
set -euo pipefail
build=$1 fuzz_build=$2 runs=$3
here=$(cd "$(dirname "$0")" && pwd)
CXX=clang++-14 cmake -S "$here" -B "$fuzz_build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$fuzz_build" -j2
seeds="$fuzz_build/seeds"
rm -rf "$seeds" "$fuzz_build/found" "$fuzz_build"/artifact-*
mkdir -p "$seeds" "$fuzz_build/found"
find "$build/data/meshes" -maxdepth 1 -type f -size -16k \( -name '*.off' -o -name '*.obj' -o -name '*.ply' -o -name '*.stl' \) \
  -exec cp {} "$seeds/" \;
if [ -d "$build/test/Meccano_3/hardening" ]; then
  find "$build/test/Meccano_3/hardening" -type f -size -16k \( -name '*.off' -o -name '*.obj' -o -name '*.ply' \) |
    while read -r f; do cp "$f" "$seeds/$(basename "$(dirname "$f")")_$(basename "$f")"; done
fi
echo "seed corpus: $(ls "$seeds" | wc -l) files"
"$fuzz_build/fuzz_surface_diagnosis" -runs="$runs" -seed=1 -max_len=16384 -timeout=10 -rss_limit_mb=4096 \
  -artifact_prefix="$fuzz_build/artifact-" "$fuzz_build/found" "$seeds"
