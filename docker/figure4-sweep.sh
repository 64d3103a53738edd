#!/bin/sh
# swingplate-figure4: Figure 4 of the paper through the server(s) -- Delta phi1
# against the member stiffness c1 = c2 = c3 (5e7..6.5e8 N/m) for the paper's
# five design variants (D = 0.1, r = 0.025 m, M0 = 0) -- as one sweep per
# curve, each spread by the client over every server of the target
# (round robin). Writes one CSV (curve, delta_l_m, delta_b_m, then the
# columns of `swingplate sweep`) to the file given as $1, or to stdout.
#
# Environment: SWINGPLATE_TARGET (any gRPC target, e.g.
# ipv4:10.0.0.11:50051,10.0.0.12:50051 or dns:///swingplate:50051),
# FIGURE4_PRESET (paper_reproduction), FIGURE4_POINTS (25),
# FIGURE4_PARALLEL (calls in flight, 6).
set -eu
preset=${FIGURE4_PRESET:-paper_reproduction}
points=${FIGURE4_POINTS:-25}
parallel=${FIGURE4_PARALLEL:-6}
out=${1:-}
if [ -n "$out" ]; then exec >"$out"; fi

header_done=0
# curve number, Dl [m], Db [m] (the paper's numbering)
for curve in "1 0 0" "2 -1e-4 0" "3 -1e-4 0.5" "4 1e-4 0.5" "5 1e-4 0"; do
  set -- $curve
  # Captured rather than piped: sh has no pipefail, and a failed sweep must
  # fail the script.
  rows=$(swingplate sweep --quiet --preset "$preset" --damping 0.1 --r 0.025 --m0 0 \
           --dl "$2" --db "$3" --axis "stiffness=5e7:6.5e8:$points" --parallel "$parallel")
  if [ "$header_done" -eq 0 ]; then
    printf '%s\n' "$rows" | sed -n "1s/^/curve,delta_l_m,delta_b_m,/p"
    header_done=1
  fi
  printf '%s\n' "$rows" | sed -n "2,\$s/^/$1,$2,$3,/p"
  echo "figure4: curve $1 (Dl = $2 m, Db = $3 m): $points points" >&2
done
