#!/usr/bin/env bash
# The main job. Installs what is needed (apt-get), builds, then
#  1. recomputes every figure the paper reports in-process (both presets):
#     reproduction/local/{reproduction.md,reproduction.json,figure4.csv,figure4.png};
#  2. starts a swingplate-server on a free loopback port and recomputes the same
#     table through it with the C++ client (reproduction/server/...), and
#     Figure 4 through the Python client (reproduction/figure4-python.png);
#  3. stops the server (SIGTERM, graceful drain).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
B=${BUILD_DIR:-build}
OUT=${OUT:-reproduction}
mkdir -p "$OUT/local" "$OUT/server"

echo "== 1. paper reproduction, in-process"
"$B/server/tools/reproduce/swingplate-reproduce" --out "$OUT/local"

echo "== 2. the same through a server"
source scripts/local_server.sh
start_local_server "$B" "$OUT/server"
target=127.0.0.1:$port
echo "server listening on $target"
"$B/client/cpp/swingplate" --target "$target" health
"$B/client/cpp/swingplate" --target "$target" reproduce --out "$OUT/server" --quiet
PYTHONPATH="$B/client/python/package/src" /usr/bin/python3 client/python/examples/figure4.py \
  --target "$target" --preset paper_reproduction --output "$OUT/figure4-python.png"

echo "== done: $OUT/local (in-process), $OUT/server (through the server), $OUT/figure4-python.png"
