#!/usr/bin/env bash
# Interleaved A/B timing of two smush-viewer binaries (before, after, before, after, ...), for a
# machine that is not quiet: only the ratio within a pair of medians means anything.
#   bash scripts/ab_bench.sh BEFORE_BIN AFTER_BIN MODELS_DIR [PAIRS]
# MODELS_DIR: e.g. `cargo run --example make_gltf_batch -- /tmp/batch 100`. Prints one line per
# run: case, which binary, seconds.
set -eu
before=$1 after=$2 models=$3 pairs=${4:-5}
out=$(mktemp -d)
export NODEVICE_SELECT=1
time_it() { local s e; s=$(date +%s.%N); "$@" >/dev/null 2>&1 || true; e=$(date +%s.%N); echo "$e - $s" | bc; }
for _ in $(seq 1 "$pairs"); do
    for v in before after; do
        bin=$before; [ "$v" = after ] && bin=$after
        rm -rf "$out/b"; echo "batch_warm $v $(time_it "$bin" render --width 256 --height 256 -o "$out/b" "$models")"
        rm -rf "$out/b"; echo "batch_nocache $v $(MESA_SHADER_CACHE_DISABLE=true time_it "$bin" render --width 256 --height 256 -o "$out/b" "$models")"
        echo "cold_nocache $v $(MESA_SHADER_CACHE_DISABLE=true time_it "$bin" render --width 512 --height 512 -o "$out/c.png")"
        echo "cold_warm $v $(time_it "$bin" render --width 512 --height 512 -o "$out/c.png")"
    done
done
rm -rf "$out"
