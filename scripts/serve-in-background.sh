# Sourced by the scripts that open the built page in headless Chromium (browser-test.sh,
# profile-page.sh). `serve_in_background DIR PORT LOG` serves DIR on 127.0.0.1:PORT with
# Python's http.server (its output to LOG), sets $server to the server's process id and
# returns once index.html answers, or after ten seconds.
serve_in_background() {
    local dir=$1 port=$2 log=$3
    python3 -m http.server "$port" --bind 127.0.0.1 --directory "$dir" >"$log" 2>&1 &
    server=$!
    for _ in $(seq 50); do
        if python3 -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:$port/index.html')" 2>/dev/null; then
            return 0
        fi
        sleep 0.2
    done
}
