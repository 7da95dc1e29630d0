#!/usr/bin/env bash
# Renders the built-in demo scene to demo.png (installing a Vulkan driver first when needed).
set -eu
cd "$(dirname "$0")/.."
bash scripts/ensure-vulkan.sh
cargo run --release --quiet -- render -o demo.png "$@"
echo "wrote demo.png"
