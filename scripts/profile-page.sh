#!/usr/bin/env bash
# Where the page's main thread spends its time during the #bench drag: builds the web app with
# wasm-opt keeping the function names (--debuginfo; a copy of index.html with that one change,
# into target/profile-dist), serves it on 127.0.0.1, records a CPU profile of #bench in headless
# Chromium (the DevTools protocol's sampling profiler) and prints the functions that take the
# most of it, inclusive, and the bench's JSON line. The profile itself is written to
# target/bench.cpuprofile (Chromium's DevTools open it). Needs the web tools
# (scripts/install-web-tools.sh --browser).
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p target
export PATH="$PWD/web/node_modules/.bin:$PATH"
# Trunk resolves the links' paths from the HTML file's folder: the copy sits beside the original.
copy=profile-index.html
trap 'rm -f "$copy"' EXIT
sed 's/data-bin="fracride" data-cargo-profile-release="web-release" data-wasm-opt="2"/& data-wasm-opt-params="--debuginfo"/' \
    index.html >"$copy"
grep -q -- '--debuginfo' "$copy" || { echo "profile-page: the app's rust link in index.html changed; update this script" >&2; exit 1; }
trunk build --release --dist target/profile-dist "$copy"

port="${PORT:-8094}"
source scripts/serve-in-background.sh
trap 'rm -f "$copy"; kill "${server:-}" 2>/dev/null || true' EXIT
serve_in_background target/profile-dist "$port" target/profile-server.log
node tests/browser/profile-bench.mjs "http://127.0.0.1:$port/index.html" target/bench.cpuprofile
