#!/usr/bin/env bash
# One command on a fresh machine: install the missing web tools, build the app with Trunk
# (release) and serve it on http://127.0.0.1:8080 (PORT=… to change). Add #dev to the URL to
# bypass the offline service worker while developing, #bench to run the benchmark.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-web-tools.sh
export PATH="$PWD/web/node_modules/.bin:$PATH"
trunk build --release
port="${PORT:-8080}"
echo "fracride: serving dist/ on http://127.0.0.1:$port/"
exec python3 -m http.server "$port" --bind 127.0.0.1 --directory dist
