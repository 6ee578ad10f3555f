#!/usr/bin/env bash
# Installs what the web build needs and is missing: the wasm32 target, Trunk 0.21.14, the
# wasm-bindgen-cli that matches Cargo.lock, and wasm-opt from npm's binaryen 132 (into
# web/node_modules, git-ignored). With --browser also Chromium (Debian) and playwright-core
# (tests/browser/node_modules) for the browser test. Safe to run again: it skips what is there.
set -euo pipefail
cd "$(dirname "$0")/.."

browser=false
[[ "${1:-}" == "--browser" ]] && browser=true

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
    rustup target add wasm32-unknown-unknown
fi

# Trunk 0.22 needs a newer rustc than this toolchain; 0.21.14 builds here.
if ! trunk --version 2>/dev/null | grep -q ' 0\.21\.14'; then
    cargo install --locked trunk --version 0.21.14
fi

# Trunk uses the wasm-bindgen on PATH only if it equals the version in Cargo.lock.
wasm_bindgen_version=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)
if [[ -z "$wasm_bindgen_version" ]]; then
    echo "install-web-tools: no wasm-bindgen in Cargo.lock (run cargo metadata first)" >&2
    exit 1
fi
if ! wasm-bindgen --version 2>/dev/null | grep -q " $wasm_bindgen_version\b"; then
    # Without --locked: its lock file pins a crate version that the registry here lacks.
    cargo install wasm-bindgen-cli --version "$wasm_bindgen_version"
fi

# Debian's binaryen 108 produces a wasm that fails at run time; npm's 132 works.
if ! web/node_modules/.bin/wasm-opt --version 2>/dev/null | grep -q 'version 132'; then
    npm install --no-save --no-audit --no-fund --prefix web binaryen@132.0.0
fi

if $browser; then
    if ! command -v chromium >/dev/null; then
        apt-get update
        apt-get install -y chromium
    fi
    if [[ ! -d tests/browser/node_modules/playwright-core ]]; then
        # Only the library: `npx playwright install` would try to download a browser.
        npm install --no-audit --no-fund --prefix tests/browser
    fi
fi
echo "install-web-tools: wasm32 target, trunk, wasm-bindgen $wasm_bindgen_version, wasm-opt 132$($browser && echo ', chromium, playwright-core') ready"
