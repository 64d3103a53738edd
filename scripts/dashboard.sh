#!/usr/bin/env bash
# Starts a local swingplate-server (free loopback port, job database in
# ${OUT:-reproduction}/dashboard/) and the browser dashboard in front of it on
# http://127.0.0.1:${PORT:-8080}/ ; Ctrl-C stops both. Builds first if needed
# (set BUILD_DIR to use another build). Extra arguments go to swingplate-dashboard.
set -euo pipefail
cd "$(dirname "$0")/.."
B=${BUILD_DIR:-build}
if [ ! -x "$B/client/dashboard/swingplate-dashboard" ] || [ ! -x "$B/server/tools/server/swingplate-server" ]; then
  bash scripts/setup.sh
  bash scripts/build.sh
fi
STATE=${OUT:-reproduction}/dashboard
mkdir -p "$STATE"
source scripts/local_server.sh
start_local_server "$B" "$STATE"
echo "server on 127.0.0.1:$port (log: $STATE/server.log)"
echo "dashboard: http://127.0.0.1:${PORT:-8080}/"
"$B/client/dashboard/swingplate-dashboard" --listen "127.0.0.1:${PORT:-8080}" --target "127.0.0.1:$port" "$@"
