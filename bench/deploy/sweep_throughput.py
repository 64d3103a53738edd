#!/usr/bin/python3
"""Sweep throughput with 1, 2 and 3 local server processes (scale-out over
replicas, as with compose or Kubernetes, but on this machine's loopback).

Each replica is a `swingplate-server --threads 1` process; the client is
`swingplate sweep` with the round-robin target listing them
(ipv4:127.0.0.1:P1,...), so the sweep's chunks spread over the replicas.
Reports scenarios per second (best of --repeat runs), the ratio to one
replica, the CPU time per point of the servers and of the client (these do
not depend on what else the machine runs), each replica's share of the
points and its peak RSS (the basis of the Kubernetes resource requests).

    /usr/bin/python3 bench/deploy/sweep_throughput.py --server BUILD/server/tools/server/swingplate-server \
        --client BUILD/client/cpp/swingplate [--points 100] [--repeat 3] [--replicas 1,2,3]

The default sweep is 3 x --points scenarios (Dl = -0.1, 0, +0.1 mm x c =
5e7..6.5e8 N/m, paper_reproduction, D = 0.1), each one semicycle (about
1000 RK4 steps) as in Figure 4. On a 2-core machine expect saturation at 2.
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tests" / "deploy"))
from local_servers import round_robin_target, start_replicas  # noqa: E402


def sweep_args(points: int, parallel: int, chunk: int):
    return ["sweep", "--quiet", "--preset", "paper_reproduction", "--damping", "0.1",
            "--axis", "dl=-1e-4,0,1e-4", "--axis", f"stiffness=5e7:6.5e8:{points}",
            "--parallel", str(parallel), "--chunk", str(chunk), "--format", "csv"]


def run_sweep(client: str, target: str, args, out: Path):
    """(wall seconds, client CPU seconds) of one sweep."""
    start, before = time.perf_counter(), os.times()
    subprocess.run([client, "--target", target, *args, "--output", str(out)], check=True)
    after = os.times()
    cpu = (after.children_user - before.children_user) + (after.children_system - before.children_system)
    return time.perf_counter() - start, cpu


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--server", required=True, help="swingplate-server binary")
    p.add_argument("--client", required=True, help="swingplate binary")
    p.add_argument("--points", type=int, default=100, help="stiffness values per curve (3 curves)")
    p.add_argument("--repeat", type=int, default=3, help="runs per configuration (best is reported)")
    p.add_argument("--replicas", default="1,2,3", help="replica counts to measure")
    p.add_argument("--parallel", type=int, default=6, help="client calls in flight")
    p.add_argument("--chunk", type=int, default=10, help="points per call")
    p.add_argument("--threads", type=int, default=1, help="worker threads per replica")
    a = p.parse_args()
    total = 3 * a.points
    args = sweep_args(a.points, a.parallel, a.chunk)
    print(f"sweep: {total} scenarios, {a.parallel} calls in flight, {a.chunk} points per call, "
          f"{a.threads} worker thread(s) per replica; {os.cpu_count()} cores, "
          f"load average {os.getloadavg()[0]:.2f} at start")
    print(f"{'replicas':>8} {'best s':>8} {'median s':>9} {'scenarios/s':>12} {'ratio':>6}  "
          f"{'server CPU':>10} {'client CPU':>10}  {'points per replica':<22} {'peak RSS MiB':<14}")
    print(f"{'':>46}  {'ms/point':>10} {'ms/point':>10}")
    base_rate = None
    reference = None
    with tempfile.TemporaryDirectory(prefix="swingplate-bench-") as tmp:
        for n in [int(x) for x in a.replicas.split(",")]:
            work = Path(tmp) / f"r{n}"
            work.mkdir()
            replicas = start_replicas(a.server, work, n, a.threads)
            try:
                target = round_robin_target(replicas)
                out = work / "sweep.csv"
                run_sweep(a.client, target, args, out)  # warm-up: connections, page cache
                offsets = [r.log_offset() for r in replicas]
                server_cpu = sum(r.cpu_seconds() for r in replicas)
                runs = [run_sweep(a.client, target, args, out) for _ in range(a.repeat)]
                server_cpu = sum(r.cpu_seconds() for r in replicas) - server_cpu
                client_cpu = sum(c for _, c in runs)
                times = sorted(t for t, _ in runs)
                shares = [r.ok_sweep_points(o) // a.repeat for r, o in zip(replicas, offsets)]
                rss = [r.peak_rss_kib() / 1024 for r in replicas]
                text = out.read_text()
                if reference is None:
                    reference = text
                elif text != reference:
                    print(f"ERROR: results with {n} replicas differ from 1 replica", file=sys.stderr)
                    return 1
            finally:
                for r in replicas:
                    r.stop()
            best, median = times[0], times[len(times) // 2]
            rate = total / best
            base_rate = base_rate or rate
            per_point_ms = 1e3 / (total * a.repeat)
            print(f"{n:>8} {best:>8.3f} {median:>9.3f} {rate:>12.0f} {rate / base_rate:>6.2f}  "
                  f"{server_cpu * per_point_ms:>10.2f} {client_cpu * per_point_ms:>10.3f}  "
                  f"{'/'.join(map(str, shares)):<22} {'/'.join(f'{x:.0f}' for x in rss):<14}")
    print(f"load average {os.getloadavg()[0]:.2f} at end")
    return 0


if __name__ == "__main__":
    sys.exit(main())
