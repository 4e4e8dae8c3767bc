#!/usr/bin/env bash
# Installs kinsim into a scratch prefix, builds examples/ against it with find_package(kinsim),
# and runs the examples: the exported CMake package works for other projects.
set -euo pipefail
build_dir=$1
source_dir=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build_dir" --prefix "$scratch/prefix" >/dev/null
cmake -S "$source_dir/examples" -B "$scratch/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$scratch/prefix" >/dev/null
cmake --build "$scratch/build" -j 2 >/dev/null
"$scratch/build/render_one_frame" "$scratch/frame.pcd"
head -c 200 "$scratch/frame.pcd" | grep -q "WIDTH 640"
"$scratch/build/one_generated_model" 7 | grep -q "triangles"
echo "installed package OK"
