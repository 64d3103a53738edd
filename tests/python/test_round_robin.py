"""Client-side round-robin over two server processes: a sweep's chunks (and
Evaluate calls) are spread over both, the results are identical to a single
server's, and a server that dies mid-sweep loses no point."""
import time

import pytest

import swingplate
from conftest import PAPER, start_server, without_timing

AXES = {"stiffness": swingplate.linear(5e7, 6.5e8, 20), "dl": [-1e-4, 0.0, 1e-4]}


@pytest.fixture()
def two_servers(tmp_path):
    a, b = start_server(tmp_path, "a"), start_server(tmp_path, "b")
    yield a, b
    a.close()
    b.close()


def calls(server, method):
    return server.log().count(f"method={method} ")


def wait_for_calls(servers, method, total, timeout=5.0):
    """Per-server call counts once their logs account for `total` calls."""
    deadline = time.monotonic() + timeout
    while True:
        counts = [calls(s, method) for s in servers]
        if sum(counts) >= total or time.monotonic() > deadline:
            return counts
        time.sleep(0.02)


def target(*servers):
    return "ipv4:" + ",".join(f"127.0.0.1:{s.port}" for s in servers)


def test_sweep_spreads_over_both_servers_with_identical_results(two_servers):
    a, b = two_servers
    with swingplate.Client(target(a, b)) as both:
        both.wait_ready()
        spread = both.sweep(base=PAPER, axes=AXES, chunk_size=3, parallel=4)
    counts = wait_for_calls([a, b], "RunSweep", 20)
    assert sum(counts) == 20 and min(counts) > 0, counts
    with swingplate.Client(a.target) as one:
        single = one.sweep(base=PAPER, axes=AXES, chunk_size=1000)
    assert len(spread) == len(single) == 60
    assert [p.parameters for p in spread] == [p.parameters for p in single]
    assert [without_timing(p.summary) for p in spread] == [without_timing(p.summary) for p in single]


def test_evaluate_calls_alternate(two_servers):
    a, b = two_servers
    with swingplate.Client(target(a, b)) as both:
        deadline = time.monotonic() + 10
        warm_up = 0
        while min(calls(a, "Evaluate"), calls(b, "Evaluate")) == 0 and time.monotonic() < deadline:
            both.evaluate(PAPER)  # until both subchannels are connected and have served
            warm_up += 1
        before = wait_for_calls([a, b], "Evaluate", warm_up)  # a call is logged when it has ended
        assert min(before) > 0 and sum(before) == warm_up, before
        results = [both.evaluate(both.scenario(PAPER, stiffness=c)) for c in (1e8, 2e8, 3e8, 4e8) * 5]
    after = wait_for_calls([a, b], "Evaluate", sum(before) + 20)
    served = [after[0] - before[0], after[1] - before[1]]
    assert sum(served) == 20 and min(served) >= 5, served  # round-robin: about 10 each
    assert [r.summary.delta_phi1_percent for r in results[:4]] == [r.summary.delta_phi1_percent for r in results[4:8]]


def test_a_server_dying_mid_sweep_loses_no_point(two_servers):
    a, b = two_servers
    with swingplate.Client(a.target) as one:
        single = one.sweep(base=PAPER, axes=AXES, chunk_size=1000)
    received = []

    def on_point(point):
        received.append(point.index)
        if len(received) == 10:
            b.kill()

    with swingplate.Client(target(a, b)) as both:
        both.wait_ready()
        spread = both.sweep(base=PAPER, axes=AXES, chunk_size=2, parallel=2, on_point=on_point)
    assert b.process.poll() is not None
    assert sorted(received) == list(range(60))  # every point once
    assert [without_timing(p.summary) for p in spread] == [without_timing(p.summary) for p in single]
