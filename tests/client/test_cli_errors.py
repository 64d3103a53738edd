"""Usage errors and exit codes: 2 invalid flags or input file,
4 unreachable server, 6 rejected request (with the field violations),
7 server limit, 1 not serving; messages that say what is wrong."""
import json
import signal
import socket
import time

import pytest

from conftest import run_cli, start_server


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.parametrize("args, message", [
    ([], "A subcommand is required"),
    (["run", "--bogus"], "--bogus"),
    (["run", "--stiffness", "abc"], "Could not convert"),
    (["sweep", "--axis", "stiffness=1:2"], "start:stop:count"),
    (["sweep", "--axis", "stiffness"], "field=start:stop:count"),
    (["sweep", "--log-axis", "stiffness=-1:5:3"], "start, stop > 0"),
    (["sweep", "--preset", "as_printed"], "at least one --axis"),
    (["sweep", "--axis", "dl=1,2", "--axis", "r=1,2,3", "--zip"], "equally long"),
    (["run", "--set", "model.bogus=1", "--dry-run"], "bogus"),
    (["run", "--set", "nonsense"], "path=value"),
    (["--attempts", "9", "health"], "--attempts"),
    (["jobs"], "A subcommand is required"),
    (["jobs", "status"], "job is required"),
    (["run", "no-such-file.json"], "File does not exist"),
])
def test_usage_errors_exit_2(args, message):
    done = run_cli(*args, check=2)
    assert message in done.stderr and done.stdout == ""


def test_help_exits_0_and_lists_exit_codes():
    done = run_cli("--help", check=0)
    assert "sweep" in done.stdout and "4 server unreachable" in done.stdout


def test_invalid_json_file_exits_2(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"model": {"stiffnes_n_per_m": 5e8}}')
    done = run_cli("run", bad, "--dry-run", check=2)
    assert "bad.json" in done.stderr and "stiffnes_n_per_m" in done.stderr


def test_unreachable_server_exits_4():
    target = f"127.0.0.1:{free_port()}"
    done = run_cli("run", target=target, check=4)  # after the default 4 attempts
    assert f"cannot reach the server at '{target}'" in done.stderr and "is the server running?" in done.stderr
    for args in (["health"], ["sweep", "--axis", "stiffness=1e8,2e8"], ["jobs", "list"], ["info"]):
        done = run_cli("--attempts", "1", *args, target=target, check=4)
        assert f"cannot reach the server at '{target}'" in done.stderr, args


def test_invalid_scenario_exits_6_with_the_field(cli):
    done = cli("run", "--stiffness", "-5", check=6)
    assert "scenario.model.stiffness_n_per_m: must be > 0" in done.stderr
    done = cli("run", "--damping", "0.1", "--viscosity", "1000", check=6)
    assert "scenario.model.damping_factor" in done.stderr and "viscosity_n_s_per_m" in done.stderr


def test_invalid_sweep_point_names_the_points(cli):
    done = cli("sweep", "--axis", "stiffness=5e8,-1", "--chunk", "1", "-q", check=6)
    assert "sweep.axes[0]" in done.stderr and "must be > 0" in done.stderr
    assert "the call had sweep points 1..1" in done.stderr


def test_limit_exits_7(cli, server):
    done = cli("run", "--set", "stop.kind=STOP_FINAL_TIME", "--set", "stop.final_time_s=1e6", check=7)
    assert "max_simulated_time_s" in done.stderr


def test_deadline_exits_5(cli):
    done = cli("--timeout", "0.05", "sweep", "--axis", "stiffness=5e7:6.5e8:4000", "--chunk", "4000", "-q", check=5)
    assert "within the deadline" in done.stderr


def test_dry_run_needs_no_server():
    scenario = json.loads(run_cli("run", "--preset", "paper_reproduction", "--dl", "1e-4", "--dry-run", check=0).stdout)
    assert scenario == {"preset": "paper_reproduction", "model": {"delta_l_m": 1e-4}, "label": ""}


def test_health_exits_1_while_the_server_drains(tmp_path):
    server = start_server(tmp_path, args=["--drain-delay", "3"])
    try:
        assert run_cli("health", target=server.target, check=0).stdout.strip() == "SERVING"
        server.process.send_signal(signal.SIGTERM)
        deadline = time.monotonic() + 2
        while True:  # the server flips to NOT_SERVING as soon as it sees the signal
            done = run_cli("health", target=server.target)
            if done.returncode != 0 or time.monotonic() > deadline:
                break
            time.sleep(0.05)
        assert done.returncode == 1 and done.stdout.strip() == "NOT_SERVING"
        assert "is NOT_SERVING" in done.stderr
        assert server.wait_exit(15) == 0
    finally:
        server.close()
