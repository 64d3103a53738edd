"""The CLI's conventions (issue 11.8): `run` exits 3 when the run ends but not
OK (as swingplate-solve), stop flags, unknown flags reported as such, and
--set taking the same values (numbers, enum names, booleans) in `swingplate`
and `swingplate-solve`."""
import json
import os
import subprocess

import pytest

from conftest import run_cli

SOLVE = os.environ.get("SWINGPLATE_SOLVE")
# A hinge friction torque this large holds the plate at rest: friction locking.
LOCKING = ["--preset", "paper_reproduction", "--m0", "1e7"]


def solve(*args, check=None):
    done = subprocess.run([SOLVE] + [str(a) for a in args], capture_output=True, text=True, timeout=120)
    if check is not None:
        assert done.returncode == check, f"{args}: exit {done.returncode}\n{done.stdout}\n{done.stderr}"
    return done


def test_run_exits_3_when_the_run_locks_and_still_prints_the_summary(cli):
    done = cli("run", *LOCKING, "--json", check=3)
    summary = json.loads(done.stdout)
    assert summary["status"] == "RUN_STATUS_FRICTION_LOCKING"
    assert "RUN_STATUS_FRICTION_LOCKING" in done.stderr
    table = cli("run", *LOCKING, check=3)
    assert "FRICTION_LOCKING" in table.stdout
    cli("run", "--preset", "paper_reproduction", check=0)


@pytest.mark.skipif(not SOLVE, reason="needs SWINGPLATE_SOLVE")
def test_solve_exits_3_on_the_same_scenario():
    solve("--preset", "paper_reproduction", "--m0", "1e7", check=3)


def test_stop_flags(cli):
    two = json.loads(cli("run", "--preset", "paper_reproduction", "--semicycles", "2", "--json").stdout)
    assert len(two["semicycle_end_times_s"]) == 2
    timed = json.loads(cli("run", "--preset", "paper_reproduction", "--final-time", "0.25", "--json").stdout)
    assert timed["stats"]["final_time_s"] == pytest.approx(0.25)
    sent = json.loads(run_cli("run", "--semicycles", "3", "--max-time", "7", "--dry-run", check=0).stdout)
    assert sent["stop"] == {"kind": "STOP_SEMICYCLES", "semicycles": 3, "max_time_s": 7}


def test_unknown_flags_are_named_not_taken_for_a_file():
    done = run_cli("run", "--stiffnes", "5e8", check=2)
    assert "--stiffnes" in done.stderr and "File does not exist" not in done.stderr
    done = run_cli("run", "missing.json", check=2)
    assert "File does not exist: missing.json" in done.stderr


SETS = ["solver.integrator=INTEGRATOR_DORMAND_PRINCE_45", "initial.equilibrium.start_short_by_delta_l=true",
        "stiffness=4e8", "stop.kind=STOP_SEMICYCLES", "stop.semicycles=2"]


@pytest.mark.skipif(not SOLVE, reason="needs SWINGPLATE_SOLVE")
def test_set_takes_the_same_values_in_both_tools():
    flags = [a for s in SETS for a in ("--set", s)]
    sent = json.loads(run_cli("run", *flags, "--dry-run", check=0).stdout)
    resolved = json.loads(solve(*flags, "--print-resolved", check=0).stdout)
    assert sent["initial"]["equilibrium"]["start_short_by_delta_l"] is True
    # A resolved scenario folds the flag into L1's offset and keeps it as provenance.
    assert resolved["provenance"]["start_short_by_delta_l"] is True
    for scenario in (sent, resolved):
        assert scenario["solver"]["integrator"] == "INTEGRATOR_DORMAND_PRINCE_45"
        assert scenario["model"]["stiffness_n_per_m"] == 4e8
        assert scenario["stop"]["kind"] == "STOP_SEMICYCLES" and scenario["stop"]["semicycles"] == 2
    for bad, named in (("solver.integrator=NOT_AN_INTEGRATOR", "NOT_AN_INTEGRATOR"), ("model.bogus=1", "bogus"),
                       ("model.bogus=x", "bogus")):
        assert named in run_cli("run", "--set", bad, "--dry-run", check=2).stderr
        assert named in solve("--set", bad, "--print-resolved", check=2).stderr


def csv_rows(text):
    import csv
    import io
    return list(csv.reader(io.StringIO(text)))


def test_sweep_and_job_csv_choose_columns_and_carry_units(cli):
    axes = ["--preset", "paper_reproduction", "--axis", "c=1e8,3e8,5e8", "--axis", "D=0.05,0.1"]
    rows = csv_rows(cli("sweep", *axes, "-q", "--columns", "status,delta_phi1_percent,stats.steps").stdout)
    assert rows[0] == ["index", "model.stiffness_n_per_m [N/m]", "model.damping_factor [1]", "status",
                       "delta_phi1_percent [%]", "stats.steps"]
    assert len(rows) == 7 and all(len(r) == 6 for r in rows) and rows[1][3] == "OK"
    job_id = cli("jobs", "submit", *axes).stdout.strip()
    watched = csv_rows(cli("jobs", "watch", job_id, "-f", "csv", "--columns", "tau_s,status").stdout)
    assert watched[0] == ["index", "model.stiffness_n_per_m [N/m]", "model.damping_factor [1]", "tau_s [s]",
                          "status"]
    assert [int(r[0]) for r in watched[1:]] == list(range(6))
    arrival = csv_rows(cli("jobs", "watch", job_id, "-f", "csv", "--order", "arrival").stdout)
    assert sorted(int(r[0]) for r in arrival[1:]) == list(range(6))
    stored = csv_rows(cli("jobs", "results", job_id, "--columns", "tau_s,status").stdout)
    assert stored == watched
    bad = cli("sweep", *axes, "-q", "--columns", "tau", check=2)
    assert "no column 'tau'" in bad.stderr and "delta_phi1_percent" in bad.stderr
