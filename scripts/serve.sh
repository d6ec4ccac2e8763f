#!/usr/bin/env bash
# Builds the page and serves web/ on localhost (PORT, default 8080).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
bash scripts/setup.sh --no-browser
bash scripts/build-web.sh
port="${PORT:-8080}"
echo
echo "ARC Lab is served at http://localhost:${port}/  (Ctrl-C stops it)"
exec python3 -m http.server "$port" --bind 127.0.0.1 --directory web
