"""swingplate run / sweep / info / health against a real server."""
import csv
import json
import subprocess
import time

import numpy as np
import pytest

from conftest import CLI, run_cli, start_server


def test_health_and_info(cli, server):
    assert cli("health").stdout.strip() == "SERVING"
    # A DNS target with round-robin over what the name resolves to (as a headless Kubernetes service).
    assert run_cli("health", target=f"dns:///localhost:{server.port}", check=0).stdout.strip() == "SERVING"
    text = cli("info").stdout
    assert "paper_reproduction" in text and "model.stiffness_n_per_m" in text and "max_sweep_points" in text
    info = json.loads(cli("info", "--json").stdout)
    assert [c["name"] for c in info["channels"]][:3] == ["t", "phi1", "L1"]


def test_run_prints_the_summary_table(cli):
    out = cli("run", "--preset", "paper_reproduction").stdout
    assert "status                 OK" in out
    assert "Delta phi1             21.9170 %" in out
    assert "phi1(tau)              23.4249 deg" in out


def test_run_json_and_history_csv(cli, tmp_path):
    scenario = tmp_path / "item3.json"
    scenario.write_text(json.dumps({"preset": "paper_reproduction", "model": {"delta_l_m": 1e-4}}))
    history = tmp_path / "history.csv"
    done = cli("run", scenario, "--damping", "0.1", "--json", "--history", history, "--channels", "t,phi1,N2")
    summary = json.loads(done.stdout)
    assert summary["status"] == "RUN_STATUS_OK"
    assert summary["phi1_tau_deg"] == pytest.approx(14.5712, abs=0.002)
    rows = list(csv.reader(history.open()))
    assert rows[0] == ["t [s]", "phi1 [rad]", "N2 [N]"]
    assert len(rows) - 1 == 1017 and "wrote 1017 samples" in done.stderr
    assert float(rows[1][0]) == 0.0 and float(rows[2][0]) == 0.001
    assert max(float(r[2]) for r in rows[2:]) == pytest.approx(
        next(f["max"] for f in summary["forces"] if f["channel"] == "N2"), rel=1e-12)


def test_run_dry_run_shows_flags_and_sets(cli):
    done = cli("run", "--stiffness", "4e8", "--dl", "-1e-4", "--set", "solver.integrator=INTEGRATOR_DORMAND_PRINCE_45",
               "--set", "model.link2.length_m=1.0002", "--set", "stop.semicycles=2", "--dry-run")
    scenario = json.loads(done.stdout)
    assert scenario["model"]["stiffness_n_per_m"] == 4e8 and scenario["model"]["delta_l_m"] == -1e-4
    assert scenario["model"]["link2"]["length_m"] == 1.0002
    assert scenario["solver"]["integrator"] == "INTEGRATOR_DORMAND_PRINCE_45"
    assert scenario["stop"]["semicycles"] == 2


def test_sweep_csv(cli, tmp_path):
    out = tmp_path / "sweep.csv"
    done = cli("sweep", "--preset", "paper_reproduction", "--axis", "stiffness=5e7:6.5e8:7", "--axis", "dl=-1e-4,0,1e-4",
               "-o", out)
    assert "wrote 21 points" in done.stderr
    rows = list(csv.DictReader(out.open()))
    assert [int(r["index"]) for r in rows] == list(range(21))
    # Headers: name [unit], as in the history CSV (units of axes from ModelInfo).
    assert list(rows[0])[:3] == ["index", "model.stiffness_n_per_m [N/m]", "model.delta_l_m [m]"]
    assert "delta_phi1_percent [%]" in rows[0] and "members.N2.maximum_n [N]" in rows[0] and "status" in rows[0]
    c, dl, dphi = "model.stiffness_n_per_m [N/m]", "model.delta_l_m [m]", "delta_phi1_percent [%]"
    assert [float(r[c]) for r in rows[::3]] == [5e7, 1.5e8, 2.5e8, 3.5e8, 4.5e8, 5.5e8, 6.5e8]
    flat = [float(r[dphi]) for r in rows if float(r[dl]) == 0]
    rising = [float(r[dphi]) for r in rows if float(r[dl]) > 0]
    assert all(abs(d - 21.92) < 0.01 for d in flat) and rising == sorted(rising) and rising[-1] > 60


def test_sweep_chunking_does_not_change_results(cli):
    args = ["sweep", "--axis", "stiffness=5e7:6.5e8:20", "--dl", "1e-4", "-q"]
    whole = cli(*args, "--chunk", "1000", "--parallel", "1").stdout
    chunked = cli(*args, "--chunk", "3", "--parallel", "4").stdout
    assert len(whole.splitlines()) == 21 and whole == chunked  # the CSV has no timing column


def test_sweep_jsonl_file_zip_and_log(cli, tmp_path):
    spec = tmp_path / "sweep.json"
    spec.write_text(json.dumps({"base": {"preset": "paper_reproduction", "model": {"delta_l_m": 1e-4}},
                                "axes": [{"field": "stiffness", "log": {"start": 1e8, "stop": 4e8, "count": 3}},
                                         {"field": "damping", "list": {"values": [0.3, 0.2, 0.1]}}],
                                "combination": "COMBINATION_ZIP"}))
    lines = cli("sweep", "--sweep", spec, "-f", "jsonl", "-q").stdout.splitlines()
    points = [json.loads(line) for line in lines]
    assert [p["index"] for p in points] == ["0", "1", "2"]  # uint64 is a JSON string
    assert [[a["value"] for a in p["parameters"]] for p in points] == [[1e8, 0.3], [2e8, 0.2], [4e8, 0.1]]
    assert all(p["summary"]["status"] == "RUN_STATUS_OK" for p in points)
    flags = cli("sweep", "--dl", "1e-4", "--preset", "paper_reproduction", "--log-axis", "stiffness=1e8:4e8:3",
                "--axis", "damping=0.3,0.2,0.1", "--zip", "-f", "jsonl", "-q").stdout.splitlines()
    assert ([json.loads(line)["summary"]["delta_phi1_percent"] for line in flags]
            == [p["summary"]["delta_phi1_percent"] for p in points])


def test_sweep_table_and_progress_lines(cli):
    done = cli("sweep", "--axis", "stiffness=1e8,2e8", "-f", "table")
    assert "dphi1 [%]" in done.stdout and len(done.stdout.splitlines()) == 3
    assert "sweep 2/2 100%" in done.stderr and "done in" in done.stderr


def test_round_robin_target_spreads_a_sweep(tmp_path):
    a, b = start_server(tmp_path, "a"), start_server(tmp_path, "b")
    try:
        target = f"ipv4:127.0.0.1:{a.port},127.0.0.1:{b.port}"
        spread = run_cli("sweep", "--axis", "stiffness=5e7:6.5e8:24", "--chunk", "2", "-q", target=target, check=0)
        single = run_cli("sweep", "--axis", "stiffness=5e7:6.5e8:24", "-q", target=a.target, check=0)
        assert len(spread.stdout.splitlines()) == 25 and spread.stdout == single.stdout
        deadline = time.monotonic() + 5  # the servers log a call when it has ended
        while True:
            calls = [s.log().count("method=RunSweep ") for s in (a, b)]
            if sum(calls) >= 12 + 1 or time.monotonic() > deadline:
                break
            time.sleep(0.02)
        assert calls[0] > 0 and calls[1] > 0, calls
    finally:
        a.close()
        b.close()


def test_run_resumes_a_stream_after_the_server_crashes(tmp_path):
    """kill -9 the server while `run --history` streams 200001 samples; the
    CLI waits for it to come back and resumes from the next sample."""
    server = start_server(tmp_path, "crash")
    try:
        history = tmp_path / "history.csv"
        run = subprocess.Popen([CLI, "--target", server.target, "run", "--r", "0", "--set", "stop.kind=STOP_FINAL_TIME",
                                "--set", "stop.final_time_s=200", "--history", str(history), "--channels", "t,phi1",
                                "--batch-size", "256"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        while not history.exists() or history.stat().st_size == 0:  # the stream has started
            time.sleep(0.002)
        server.kill()
        time.sleep(0.3)
        server.start()  # same port
        _, stderr = run.communicate(timeout=60)
        assert run.returncode == 0, stderr
        assert "stream interrupted" in stderr and "wrote 200001 samples" in stderr
        t = np.loadtxt(history, delimiter=",", skiprows=1, usecols=0)
        assert len(t) == 200001 and np.allclose(np.diff(t), 1e-3) and t[-1] == 200.0
    finally:
        server.close()
