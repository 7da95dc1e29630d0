#!/usr/bin/env bash
# Runs the whole test suite on a real Vulkan device (lavapipe when there is no GPU).
set -eu
cd "$(dirname "$0")/.."
bash scripts/ensure-vulkan.sh
cargo test --locked "$@"
