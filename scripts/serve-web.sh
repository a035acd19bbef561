# Sourced by scripts/web-test.sh and scripts/web-bench.sh: serves dist/web
# on a free port of 127.0.0.1 (log in dist/web-server.log), stops the server
# when the calling script exits, and waits until index.html answers. Sets
# $port.
port="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
python3 -m http.server --bind 127.0.0.1 --directory dist/web "$port" >dist/web-server.log 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true' EXIT
for _ in $(seq 50); do
    python3 -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:$port/index.html', timeout=1)" 2>/dev/null && break
    sleep 0.2
done
