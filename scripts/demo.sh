#!/usr/bin/env bash
# README command one: install dependencies, build, and render the demo figure (demo.png).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --parallel 2
./build/app/halo-render --out demo.png
echo "demo figure: $(pwd)/demo.png"
