#!/bin/sh
# swingplate-entrypoint: the image's entrypoint.
#   (no arguments, or arguments starting with -)  run swingplate-server with the
#       settings from the SWINGPLATE_* environment, plus those arguments (any
#       other server flag, e.g. --max-sweep-points 200000);
#   anything else                                  run that command, e.g.
#       `swingplate --target dns:///swingplate:50051 sweep ...` or a shell.
# exec, so the server is the container's process 1 and receives SIGTERM itself
# (it waits for the signal with sigwait, which works for process 1 too).
set -eu
case "${1:-}" in
  "" | -*)
    exec swingplate-server \
      --listen "${SWINGPLATE_LISTEN_HOST:-0.0.0.0}:${SWINGPLATE_PORT:-50051}" \
      --db "${SWINGPLATE_DB:-/var/lib/swingplate/jobs.sqlite}" \
      --threads "${SWINGPLATE_THREADS:-0}" \
      --grace "${SWINGPLATE_GRACE_S:-6}" \
      --drain-delay "${SWINGPLATE_DRAIN_DELAY_S:-2}" \
      --log-level "${SWINGPLATE_LOG_LEVEL:-info}" \
      "$@"
    ;;
  *)
    exec "$@"
    ;;
esac
