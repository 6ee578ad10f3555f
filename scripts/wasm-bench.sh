#!/usr/bin/env bash
# The full recompute as the web app's compute worker runs it, timed in Node: the wasm
# recompute without the page's (software) rendering competing for the CPU. Needs the web
# tools (scripts/install-web-tools.sh: the wasm32 target and wasm-bindgen) and node.
# Prints {"wasm_in_node": {"recompute_median_ms": …, "recompute_alpha_sweep_median_ms": …}}.
set -euo pipefail
cd "$(dirname "$0")/.."
crate=tools/wasm-bench
target=$(realpath -m "${CARGO_TARGET_DIR:-target}/wasm-bench")
cargo build --quiet --release --target wasm32-unknown-unknown \
    --manifest-path "$crate/Cargo.toml" --target-dir "$target"
wasm-bindgen --target nodejs --out-dir "$target/pkg" \
    "$target/wasm32-unknown-unknown/release/fracride_wasm_bench.wasm"
node "$crate/bench.cjs" "$target/pkg/fracride_wasm_bench.js"
