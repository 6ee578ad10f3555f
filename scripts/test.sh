#!/usr/bin/env bash
# The test command (README; .ci/run calls it): the solver's and the app's tests in
# `cargo test` (with GNU parallel, installed if missing), then the web build and the browser
# test (installing what is missing).
# FRACRIDE_SKIP_BROWSER=1 runs only `cargo test`.
set -euo pipefail
cd "$(dirname "$0")/.."
# The batch recipe's test runs GNU parallel.
if ! command -v parallel >/dev/null; then
    apt-get update
    apt-get install -y parallel
fi
cargo test
if [[ "${FRACRIDE_SKIP_BROWSER:-0}" != "1" ]]; then
    scripts/browser-test.sh
fi
