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
# Authentication (docs/security.md): SWINGPLATE_TOKEN_FILE names the token
# file (in Kubernetes: the Secret mounted by deployment.yaml). Without it (or
# --tls-client-ca in the arguments) the server refuses to listen beyond
# loopback; --allow-unauthenticated is passed only when asked for explicitly
# with SWINGPLATE_ALLOW_UNAUTHENTICATED=1.
case "${1:-}" in
  "" | -*)
    if [ -n "${SWINGPLATE_TOKEN_FILE:-}" ]; then
      set -- --token-file "${SWINGPLATE_TOKEN_FILE}" "$@"
    fi
    # A postgresql:// SWINGPLATE_DB takes its password from the URI, from
    # PGPASSWORD / PGPASSFILE (libpq), or from this file (a mounted Secret).
    if [ -n "${SWINGPLATE_DB_PASSWORD_FILE:-}" ]; then
      set -- --db-password-file "${SWINGPLATE_DB_PASSWORD_FILE}" "$@"
    fi
    if [ "${SWINGPLATE_ALLOW_UNAUTHENTICATED:-0}" = 1 ]; then
      set -- --allow-unauthenticated "$@"
    fi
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
