#!/usr/bin/env bash
# The README's test command, which CI (.ci/run) runs too: formatting and clippy (warnings are
# errors), then the whole test suite on a real Vulkan device (lavapipe when there is no GPU).
# Arguments go to `cargo test`.
set -eu
cd "$(dirname "$0")/.."

# rustfmt and clippy are rustup components; add them when missing, else say how.
need() { # $1 = rustup component, $2 = cargo subcommand
    if cargo "$2" --version >/dev/null 2>&1; then
        return
    fi
    if command -v rustup >/dev/null 2>&1; then
        rustup component add "$1" >&2 || true
    fi
    if ! cargo "$2" --version >/dev/null 2>&1; then
        echo "scripts/test.sh: 'cargo $2' is not installed; add it with 'rustup component add $1'" >&2
        exit 1
    fi
}
need rustfmt fmt
need clippy clippy

bash scripts/ensure-vulkan.sh
cargo fmt --check || {
    echo "scripts/test.sh: formatting differs; run 'cargo fmt'" >&2
    exit 1
}
cargo clippy --locked --all-targets -- -D warnings
# The test processes create devices themselves (the shared renderer, egui_kittest), and Mesa's
# device-select layer prints "XDG_RUNTIME_DIR is invalid" while probing for Wayland when the
# variable is unset (containers, CI). The binary skips that layer itself in that case
# (gpu::context::quiet_headless_env, tested by
# headless_runs_without_xdg_runtime_dir_print_nothing_alarming); the tests do the same here.
if [ -z "${XDG_RUNTIME_DIR:-}" ] || [ ! -d "${XDG_RUNTIME_DIR:-}" ]; then
    export NODEVICE_SELECT="${NODEVICE_SELECT:-1}"
fi
cargo test --locked "$@"
