"""swingplate jobs submit | status | watch | results | list | cancel."""
import csv
import io
import json
import re
import subprocess
import time

import swingplate
from conftest import CLI, run_cli, start_server


def test_job_lifecycle(cli, tmp_path):
    job_id = cli("jobs", "submit", "--preset", "paper_reproduction", "--axis", "stiffness=5e7:6.5e8:5",
                 "--axis", "dl=-1e-4,0,1e-4", "--job-label", "cli test").stdout.strip()
    assert re.fullmatch(r"[\w-]+", job_id)
    watched = cli("jobs", "watch", job_id, "-f", "csv")
    rows = list(csv.DictReader(io.StringIO(watched.stdout)))
    assert [int(r["index"]) for r in rows] == list(range(15))  # by point index, not by arrival
    assert f"job {job_id} SUCCEEDED, 15/15 points" in watched.stderr
    status = cli("jobs", "status", job_id).stdout
    assert "SUCCEEDED" in status and "15/15 points" in status and "(cli test)" in status
    assert json.loads(cli("jobs", "status", job_id, "--json").stdout)["state"] == "JOB_STATE_SUCCEEDED"
    results = tmp_path / "results.csv"
    cli("jobs", "results", job_id, "-o", results)
    stored = list(csv.DictReader(results.open()))
    assert [int(r["index"]) for r in stored] == list(range(15))
    # The same rows as a sweep of the same spec.
    swept = cli("sweep", "--preset", "paper_reproduction", "--axis", "stiffness=5e7:6.5e8:5",
                "--axis", "dl=-1e-4,0,1e-4", "-q").stdout
    assert results.read_text() == swept
    assert job_id in cli("jobs", "list").stdout
    assert job_id in cli("jobs", "list", "--state", "succeeded").stdout
    assert job_id not in cli("jobs", "list", "--state", "running").stdout


def test_submit_watch_and_idempotency(cli):
    first = cli("jobs", "submit", "--request-id", "cli-idempotent", "--dl", "1e-4", "--json").stdout
    again = cli("jobs", "submit", "--request-id", "cli-idempotent", "--dl", "1e-4").stdout.strip()
    assert json.loads(first)["job_id"] == again
    done = cli("jobs", "submit", "--axis", "stiffness=1e8,2e8", "--watch", "-f", "jsonl")
    lines = done.stdout.splitlines()
    assert len(lines) == 1 + 2  # the id, then one JSON line per result
    assert {json.loads(line)["index"] for line in lines[1:]} == {"0", "1"}


def test_cancel(cli):
    job_id = cli("jobs", "submit", "--axis", "stiffness=5e7:6.5e8:3000").stdout.strip()
    assert cli("jobs", "cancel", job_id).stdout.strip() == f"job {job_id} CANCELLED"
    watched = cli("jobs", "watch", job_id, check=1)
    assert "was cancelled" in watched.stderr
    assert "CANCELLED" in cli("jobs", "status", job_id).stdout


def test_unknown_job(cli):
    done = cli("jobs", "status", "no-such-job", check=6)
    assert "no job" in done.stderr


def test_watch_reconnects_after_the_server_crashes(tmp_path):
    server = start_server(tmp_path, "crash")
    try:
        job_id = run_cli("jobs", "submit", "--axis", "stiffness=5e7:6.5e8:2000", target=server.target,
                         check=0).stdout.strip()
        out = tmp_path / "watched.csv"
        watcher = subprocess.Popen([CLI, "--target", server.target, "jobs", "watch", job_id, "-f", "csv", "-o", str(out)],
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        while not out.exists() or len(out.read_text().splitlines()) < 2:  # the watcher has a result
            time.sleep(0.005)
        with swingplate.Client(server.target) as client:
            assert client.jobs.status(job_id).progress.done < 2000  # still running
        server.kill()  # kill -9 mid-job, then the same port and database again
        server.start()
        _, stderr = watcher.communicate(timeout=120)
        assert watcher.returncode == 0, stderr
        assert "lost the connection" in stderr and "reconnecting, resuming at result" in stderr
        indices = [int(r["index"]) for r in csv.DictReader(out.open())]
        assert sorted(indices) == list(range(2000))  # every point once, nothing repeated
    finally:
        server.close()
