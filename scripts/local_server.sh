# Sourced by scripts/run.sh and scripts/dashboard.sh:
#   start_local_server BUILD_DIR STATE_DIR
# starts swingplate-server on a free loopback port (job database, stdout and
# log in STATE_DIR), sets $server (its pid) and $port, and stops it
# (SIGTERM, graceful drain) when the calling script exits.
start_local_server() {
  local build=$1 state=$2
  "$build/server/tools/server/swingplate-server" --listen 127.0.0.1:0 --db "$state/jobs.sqlite" \
    > "$state/stdout.log" 2> "$state/server.log" &
  server=$!
  trap 'kill -TERM $server 2>/dev/null || true; wait $server 2>/dev/null || true' EXIT
  port=""
  for _ in $(seq 1 100); do
    port=$(sed -n 's/^LISTENING \([0-9]*\)$/\1/p' "$state/stdout.log" | head -n 1)
    [ -n "$port" ] && break
    kill -0 $server 2>/dev/null || { cat "$state/server.log" >&2; exit 1; }
    sleep 0.1
  done
  [ -n "$port" ] || { echo "server did not start" >&2; exit 1; }
}
