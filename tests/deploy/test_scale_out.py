"""Scale-out over replicas, on loopback: three `swingplate-server` processes
(port 0, one worker thread and one job database each) and the `swingplate
sweep` client with the round-robin target listing them
(ipv4:127.0.0.1:P1,127.0.0.1:P2,127.0.0.1:P3).

- every replica does part of the sweep (its per-call log lines), and the
  results are byte-identical to the same sweep on one server;
- a replica that dies mid-sweep loses no point: it is frozen (SIGSTOP) while
  it has calls in flight, until the sweep cannot progress without it, then
  killed (SIGKILL); the client must retry its calls on the other two.
"""
import csv
import io
import signal
import subprocess
import time

import pytest

from local_servers import round_robin_target, start_replicas

# Figure 4's curves 1, 2 and 5 at 30 stiffnesses: 90 points of one semicycle each.
CURVE_VALUES = ("-1e-4", "0", "1e-4")
STIFFNESSES = 30
POINTS = len(CURVE_VALUES) * STIFFNESSES
PARALLEL = 4  # client calls in flight in the kill test, one point each
SWEEP = ["sweep", "--quiet", "--format", "csv", "--preset", "paper_reproduction", "--damping", "0.1",
         "--axis", "dl=" + ",".join(CURVE_VALUES), "--axis", f"stiffness=5e7:6.5e8:{STIFFNESSES}"]


def run_sweep(cli, target, *extra):
    done = subprocess.run([cli, "--target", target, *SWEEP, *extra], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, f"sweep on {target} failed ({done.returncode}): {done.stderr}"
    return done.stdout


@pytest.fixture(scope="module")
def replicas(server_binary, tmp_path_factory):
    started = start_replicas(server_binary, tmp_path_factory.mktemp("replicas"), 3, threads=1)
    yield started
    for r in started:
        r.stop()


@pytest.fixture(scope="module")
def reference(cli_binary, replicas):
    """The sweep on one server alone."""
    return run_sweep(cli_binary, replicas[0].address)


def test_reference_sweep_is_the_paper_physics(reference):
    reader = csv.DictReader(io.StringIO(reference))
    assert "delta_phi1_percent [%]" in reader.fieldnames  # CSV headers carry units (README)
    rows = [{k.split(" [")[0]: v for k, v in r.items()} for r in reader]
    assert [int(r["index"]) for r in rows] == list(range(POINTS))
    assert all(r["status"] == "OK" for r in rows)
    by_curve = {v: [r for r in rows if float(r["model.delta_l_m"]) == float(v)] for v in CURVE_VALUES}
    # Curve 1 (Dl = 0) is flat at 21.92 %; curves 2 and 5 rise with c (docs/model.md item 2).
    assert all(abs(float(r["delta_phi1_percent"]) - 21.92) < 0.01 for r in by_curve["0"])
    for v in ("-1e-4", "1e-4"):
        delta = [float(r["delta_phi1_percent"]) for r in by_curve[v]]
        assert delta[-1] > delta[0] + 5, f"curve Dl = {v} does not rise with c: {delta[0]} .. {delta[-1]}"


def test_every_replica_does_part_of_the_sweep_and_results_equal_one_server(cli_binary, replicas, reference):
    offsets = [r.log_offset() for r in replicas]
    spread = run_sweep(cli_binary, round_robin_target(replicas), "--parallel", "6", "--chunk", "3")
    assert spread == reference, "results through three replicas differ from one server's"
    shares = []
    for r, offset in zip(replicas, offsets):
        calls = r.sweep_calls(offset)
        assert calls and all(c["status"] == "OK" for c in calls), f"{r.name}: {calls}"
        shares.append(r.ok_sweep_points(offset))
    assert all(s > 0 for s in shares), f"points per replica {shares}: every replica must work"
    assert sum(shares) == POINTS, f"points per replica {shares} do not add up to {POINTS}"


def wait_for(condition, timeout_s, what):
    deadline = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() > deadline:
            pytest.fail(f"timed out waiting for {what}")
        time.sleep(0.005)


def test_a_replica_killed_mid_sweep_loses_no_point(cli_binary, replicas, reference):
    victim, survivors = replicas[2], replicas[:2]
    offsets = [r.log_offset() for r in replicas]
    client = subprocess.Popen([cli_binary, "--target", round_robin_target(replicas), *SWEEP,
                               "--parallel", str(PARALLEL), "--chunk", "1"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        wait_for(lambda: victim.ok_sweep_points(offsets[2]) > 0 or client.poll() is not None, 30,
                 f"{victim.name}'s first sweep call")
        victim.send(signal.SIGSTOP)
        assert client.poll() is None, "the sweep ended before the victim could be stopped; make it longer"

        # Calls picked for the frozen replica hang; once every call in flight
        # is one of them, the survivors' logs stop growing.
        def survivors_done():
            return sum(r.ok_sweep_points(o) for r, o in zip(survivors, offsets))
        last, since = survivors_done(), time.monotonic()
        while time.monotonic() - since < 1.0:
            time.sleep(0.05)
            now = survivors_done()
            if now != last:
                last, since = now, time.monotonic()
        assert client.poll() is None, "the sweep finished without the frozen replica"
        done_before_kill = last + victim.ok_sweep_points(offsets[2])
        assert done_before_kill < POINTS

        victim.kill()  # its sockets close: the calls in flight there fail with UNAVAILABLE
        out, err = client.communicate(timeout=60)
    finally:
        if client.poll() is None:
            client.kill()
    assert client.returncode == 0, (
        f"the client did not survive the loss of a replica (exit {client.returncode}); it must retry the "
        f"lost calls on the others: {err}")
    assert out == reference, "points were lost, duplicated or changed when a replica died"
    # The survivors did the rest after the kill. A replica logs a call after
    # sending its status, so the frozen one may have answered up to one call
    # (of one point) per client worker without a log line.
    after = survivors_done() - last
    missing = POINTS - done_before_kill
    assert after >= missing - PARALLEL, (
        f"the survivors computed {after} points after the kill, {missing} were missing")
