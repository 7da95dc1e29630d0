#!/usr/bin/env bash
# Renders the built-in demo scene to demo.png (installing a Vulkan driver first when needed).
set -eu
cd "$(dirname "$0")/.."
bash scripts/ensure-vulkan.sh
# `render` itself says "wrote demo.png".
cargo run --release --quiet -- render -o demo.png "$@"
