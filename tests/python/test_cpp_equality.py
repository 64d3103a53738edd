"""The Python client's numpy arrays equal the C++ results bit for bit: the
local in-library solver (swingplate-solve --history CSV, %.17g) and the C++
command-line client (swingplate run --history / sweep CSV, shortest
round-trip numbers)."""
import csv
import io
import json
import os
import subprocess

import numpy as np
import pytest

import swingplate
from conftest import ITEM3

SOLVE = os.environ.get("SWINGPLATE_SOLVE")
CLI = os.environ.get("SWINGPLATE_CLI")


def read_csv(path):
    with open(path) as f:
        header = next(csv.reader(f))
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    names = [h.split(" [")[0] for h in header]
    return {name: data[:, i] for i, name in enumerate(names)}


@pytest.mark.skipif(not SOLVE, reason="needs SWINGPLATE_SOLVE (swingplate-solve)")
def test_history_equals_the_in_library_solver(client, tmp_path):
    scenario_file = tmp_path / "scenario.json"
    scenario_file.write_text(json.dumps(ITEM3))
    subprocess.run([SOLVE, "--scenario", str(scenario_file), "--history", str(tmp_path / "solve.csv")],
                   check=True, stdout=subprocess.DEVNULL)
    local = read_csv(tmp_path / "solve.csv")
    remote = client.simulate(ITEM3)
    assert list(local) == remote.channels
    for name in remote.channels:
        np.testing.assert_array_equal(remote.history[name], local[name], err_msg=name)


@pytest.mark.skipif(not CLI, reason="needs SWINGPLATE_CLI (swingplate)")
def test_history_equals_the_cpp_client(client, server, tmp_path):
    out = tmp_path / "cli.csv"
    subprocess.run([CLI, "--target", server.target, "run", "--preset", "paper_reproduction", "--dl", "1e-4",
                    "--stiffness", "5e8", "--damping", "0.1", "--channels", "t,phi1,N2,M1", "--decimation", "3",
                    "--history", str(out)], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    cpp = read_csv(out)
    remote = client.simulate(ITEM3, channels=["t", "phi1", "N2", "M1"], decimation=3)
    assert list(cpp) == ["t", "phi1", "N2", "M1"]
    for name in cpp:
        np.testing.assert_array_equal(remote.history[name], cpp[name], err_msg=name)


@pytest.mark.skipif(not CLI, reason="needs SWINGPLATE_CLI (swingplate)")
def test_sweep_csv_equals_the_python_sweep(client, server):
    args = ["--axis", "stiffness=5e7:6.5e8:20", "--axis", "dl=-1e-4,0,1e-4"]
    run = subprocess.run([CLI, "-t", server.target, "sweep", "--preset", "paper_reproduction", *args, "-q"],
                         check=True, capture_output=True, text=True)
    rows = list(csv.DictReader(io.StringIO(run.stdout)))
    py = client.sweep(base={"preset": "paper_reproduction"},
                      axes={"stiffness": swingplate.linear(5e7, 6.5e8, 20), "dl": [-1e-4, 0.0, 1e-4]})
    assert [int(r["index"]) for r in rows] == list(range(60))
    assert [float(r["model.stiffness_n_per_m [N/m]"]) for r in rows] == list(py.parameter("stiffness"))
    assert [float(r["delta_phi1_percent [%]"]) for r in rows] == list(py.column("delta_phi1_percent"))
    assert [float(r["members.N2.maximum_n [N]"]) for r in rows] == list(py.column("members.N2.maximum_n"))
    assert {r["status"] for r in rows} == {"OK"}
