#!/usr/bin/python3
"""Python client benchmark: how fast the client turns a full-resolution
stream into numpy arrays, and the Evaluate round trip per scenario.

Stream: a frictionless 100 s run (100001 RK4 steps, no locking) with 20
channels, at batch sizes 1024 (the default) and 8192 (the maximum).
  decode  the client's conversion alone (np.frombuffer per batch + one
          np.concatenate) over responses already received;
  stream  end to end: client.simulate() (server solve + transport + decode),
          bounded by the server's solver (one sample per RK4 step; printed);
  naive   for comparison, a Python loop over the values of the same bytes.
Evaluate: one scenario per call (the optimisation-loop case), and 100 per call.

    /usr/bin/python3 python_client_bench.py [--target HOST:PORT | --server BINARY] [--json FILE]
"""
import argparse
import json
import statistics
import struct
import sys
import time

import numpy as np

import swingplate
from swingplate.history import batch_array, join

SCENARIO = {"preset": "paper_reproduction", "model": {"friction_radius_m": 0.0},
            "stop": {"kind": "STOP_FINAL_TIME", "final_time_s": 100.0}}
PAPER = {"preset": "paper_reproduction", "model": {"delta_l_m": 1e-4}}


def best_of(repeats, fn):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        value = fn()
        times.append(time.perf_counter() - start)
    return min(times), value


def bench_stream(client, channels, batch_size, repeats):
    request = client._simulate_request(SCENARIO, channels, 0, 0, False, batch_size, 0)
    responses = list(client._simulation_stub.Simulate(request))
    batches = [r.batch for r in responses if r.WhichOneof("payload") == "batch"]
    samples = sum(b.count for b in batches)

    def decode():
        return join([batch_array(b, len(channels)) for b in batches], len(channels))

    decode_s, matrix = best_of(repeats, decode)
    assert matrix.shape == (len(channels), samples)
    stream_s, result = best_of(repeats, lambda: client.simulate(SCENARIO, channels=channels, batch_size=batch_size))
    np.testing.assert_array_equal(result.matrix, matrix)
    return {"batch_size": batch_size, "messages": len(batches), "samples": samples, "channels": len(channels),
            "decode_samples_per_s": samples / decode_s, "stream_samples_per_s": samples / stream_s,
            "stream_mb_per_s": samples * len(channels) * 8 / stream_s / 1e6,
            "server_solve_steps_per_s": solver_rate(client)}


def solver_rate(client):
    """Steps per second of the server's solver on the stream's scenario, without streaming (Evaluate)."""
    stats = max((client.evaluate(SCENARIO).summary.stats for _ in range(3)), key=lambda st: st.steps / st.wall_seconds)
    return stats.steps / stats.wall_seconds


def bench_naive(client, channels):
    """A Python loop per value (what a repeated-double-to-list conversion costs)."""
    request = client._simulate_request(SCENARIO, channels, 0, 0, False, 8192, 0)
    batches = [r.batch for r in client._simulation_stub.Simulate(request) if r.WhichOneof("payload") == "batch"][:4]
    samples = sum(b.count for b in batches)
    start = time.perf_counter()
    for b in batches:
        values = [v for (v,) in struct.iter_unpack("<d", b.data)]
        np.array(values).reshape(len(channels), b.count)
    return samples / (time.perf_counter() - start)


def bench_evaluate(client, calls):
    scenario = swingplate.to_scenario(PAPER)
    client.evaluate(scenario)  # warm up
    single = []
    for _ in range(calls):
        start = time.perf_counter()
        client.evaluate(scenario)
        single.append(time.perf_counter() - start)
    batch = [swingplate.to_scenario(PAPER, stiffness=c) for c in np.linspace(5e7, 6.5e8, 100)]
    batch_s, _ = best_of(3, lambda: client.evaluate(batch, batch_size=100))
    solve_s = statistics.median([client.evaluate(scenario).summary.stats.wall_seconds for _ in range(20)])
    return {"single_median_ms": 1e3 * statistics.median(single), "single_p90_ms": 1e3 * sorted(single)[int(0.9 * calls)],
            "single_calls_per_s": calls / sum(single), "server_solve_ms": 1e3 * solve_s,
            "batch100_ms_per_scenario": 1e3 * batch_s / 100}


def run(client, repeats, calls):
    channels = [c.name for c in client.info().channels][:20]
    report = {"channels": channels, "stream": [bench_stream(client, channels, b, repeats) for b in (1024, 8192)],
              "naive_python_loop_samples_per_s": bench_naive(client, channels), "evaluate": bench_evaluate(client, calls)}
    for s in report["stream"]:
        print(f"stream batch {s['batch_size']:5d}: {s['samples']} samples x {s['channels']} channels in "
              f"{s['messages']} messages: decode {s['decode_samples_per_s'] / 1e6:7.1f} M samples/s, "
              f"end to end {s['stream_samples_per_s'] / 1e6:5.2f} M samples/s ({s['stream_mb_per_s']:.0f} MB/s; "
              f"the solver alone, via Evaluate: {s['server_solve_steps_per_s'] / 1e6:.2f} M steps/s)")
    print(f"naive Python loop per value:            {report['naive_python_loop_samples_per_s'] / 1e6:7.3f} M samples/s")
    e = report["evaluate"]
    print(f"Evaluate, 1 scenario per call: median {e['single_median_ms']:.3f} ms (p90 {e['single_p90_ms']:.3f} ms, "
          f"{e['single_calls_per_s']:.0f} calls/s; the server's solve takes {e['server_solve_ms']:.3f} ms)")
    print(f"Evaluate, 100 scenarios per call: {e['batch100_ms_per_scenario']:.3f} ms per scenario")
    return report


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--target", help="an existing server (default: start one)")
    p.add_argument("--server", help="swingplate-server binary to start")
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--calls", type=int, default=300)
    p.add_argument("--json", help="also write the numbers as JSON")
    args = p.parse_args()
    if args.target:
        with swingplate.Client(args.target) as client:
            report = run(client, args.repeats, args.calls)
    else:
        with swingplate.LocalServer(args.server) as server, swingplate.Client(server.target) as client:
            report = run(client, args.repeats, args.calls)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(report, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
