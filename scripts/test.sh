#!/usr/bin/env bash
# The test command (README; .ci/run calls it): the solver's and the app's tests in
# `cargo test`, then the web build and the browser test (installing what is missing).
# FRACRIDE_SKIP_BROWSER=1 runs only `cargo test`.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test
if [[ "${FRACRIDE_SKIP_BROWSER:-0}" != "1" ]]; then
    scripts/browser-test.sh
fi
