#!/usr/bin/env bash
# The browser test: build the web app (trunk build --release), serve dist/ on 127.0.0.1, open
# it in headless Chromium through playwright-core, fail on any console error or panic, drag a
# slider and check that the plots changed, run the #bench mode, and save
# target/screenshot.png and target/bench.json (in the worktree's target/ folder, also when
# CARGO_TARGET_DIR puts the build elsewhere).
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p target
scripts/install-web-tools.sh --browser
export PATH="$PWD/web/node_modules/.bin:$PATH"
trunk build --release

port="${PORT:-8093}"
source scripts/serve-in-background.sh
trap 'kill "${server:-}" 2>/dev/null || true' EXIT
serve_in_background dist "$port" target/browser-test-server.log

node tests/browser/app-test.mjs "http://127.0.0.1:$port/index.html" target
