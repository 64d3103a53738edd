"""The client as data users meet it (issue 11.7): names and units from the
server's ModelInfo, DataFrames, stable dicts, readable errors, docstrings."""
import inspect
import json
import os
import subprocess
import sys

import numpy as np
import pytest
from google.protobuf import json_format

import swingplate
from swingplate.scenarios import get_field
from conftest import PAPER, without_timing

# A hinge friction torque this large holds the plate: the run ends locked, not OK.
LOCKING_M0 = 1e7


def test_every_server_alias_works_in_sweeps_parameter_and_scenario(client):
    aliases = {a.alias: a.field for a in client.info().aliases}
    assert len(aliases) >= 21 and dict(client.model.aliases) == aliases
    resolved = client.simulate(PAPER, max_samples=2).header.resolved
    for alias, path in aliases.items():
        value = get_field(resolved, path)
        if value == 0 and path.startswith("model.") and "delta" not in path and "torque" not in path:
            value = 0.1  # the unset member of a oneof (damping_factor under a viscosity)
        sweep = client.sweep(base=PAPER, axes={alias: [value]})
        assert sweep.fields == [path], alias
        assert sweep.parameter(alias).tolist() == [value] == sweep.parameter(path).tolist(), alias
        assert sweep[0].summary.status == swingplate.scenario_pb2.RUN_STATUS_OK, (alias, sweep[0].summary.message)
        assert get_field(client.scenario(PAPER, **{alias: value}), path) == value, alias


def test_parameter_of_a_field_that_is_no_axis_raises(client):
    sweep = client.sweep(base=PAPER, axes={"c": [1e8, 2e8]})
    with pytest.raises(KeyError, match="model.stiffness_n_per_m"):
        sweep.parameter("D")  # was silently NaN
    with pytest.raises(ValueError, match="Client.scenario"):
        swingplate.to_scenario(PAPER, c=1e8)  # without the server's aliases a name must be a path


def test_units_come_from_the_server(client):
    info = {p.field: p.unit for p in client.info().parameters}
    assert client.model.unit("c") == info["model.stiffness_n_per_m"] == "N/m"
    assert client.model.unit("N2") == "N" and client.model.channels[:2] == ["t", "phi1"]
    run = client.simulate(PAPER, channels=["t", "N2", "M1"], max_samples=20)
    df = run.to_dataframe()
    assert list(df.columns) == ["t", "N2", "M1"] and len(df) == run.samples
    assert df.attrs["units"] == {"t": "s", "N2": "N", "M1": "N m"}
    assert np.array_equal(df["N2"].to_numpy(), run.history["N2"])


def test_sweep_dataframe_columns_are_stable_across_rows_and_calls(client):
    axes = {"m0": [0.0, LOCKING_M0, 50.0], "dl": [0.0, 1e-4]}
    whole = client.sweep(base=PAPER, axes=axes)
    assert "RUN_STATUS_OK" in whole.status and "RUN_STATUS_FRICTION_LOCKING" in whole.status, whole.status
    df = whole.to_dataframe()
    assert list(df.index) == list(range(6)) and list(df.columns[:2]) == whole.fields
    assert df.attrs["units"] == {"model.friction_torque_nm": "N m", "model.delta_l_m": "m"}
    for column in ("status", "message", "delta_phi1_percent", "stats.steps", "members.N2.maximum_n",
                   "forces.M1.max", "initial.phi1_deg", "semicycle_complete", "label"):
        assert column in df.columns, column
    assert df["status"].tolist() == whole.status
    assert np.array_equal(df["model.friction_torque_nm"].to_numpy(), whole.parameter("m0"))
    ok = df["status"] == "RUN_STATUS_OK"
    assert np.array_equal(df["delta_phi1_percent"][ok].to_numpy(), whole.column("delta_phi1_percent")[ok.to_numpy()])
    # Zero-valued fields are columns too: the same columns whatever the points hold.
    first_half = client.sweep(base=PAPER, axes={"m0": [0.0], "dl": [0.0, 1e-4]}).to_dataframe()
    assert list(first_half.columns) == list(df.columns)


def test_job_results_dataframe_matches_the_sweep(client):
    spec = {"base": PAPER, "axes": [{"field": "c", "list": {"values": [1e8, 3e8, 5e8]}}]}
    job = client.jobs.submit(spec)
    assert client.jobs.wait(job.job_id).state == swingplate.service_pb2.JOB_STATE_SUCCEEDED
    jobs_df = client.jobs.results(job.job_id).to_dataframe().drop(columns=["stats.wall_seconds"])
    sweep_df = client.sweep(spec).to_dataframe().drop(columns=["stats.wall_seconds"])
    assert list(jobs_df.columns) == list(sweep_df.columns)
    assert jobs_df.equals(sweep_df)


def test_to_dict_has_every_field_and_numbers_as_numbers(client):
    sweep = client.sweep(base=PAPER, axes={"dl": [0.0, 1e-4]})
    a, b = (swingplate.to_dict(p.summary) for p in sweep)
    assert list(a) == list(b) == [f.name for f in swingplate.scenario_pb2.Summary.DESCRIPTOR.fields]
    assert list(a["stats"]) == [f.name for f in swingplate.scenario_pb2.SolverStatistics.DESCRIPTOR.fields]
    assert isinstance(a["stats"]["steps"], int) and a["stats"]["steps"] > 0  # uint64, not a string
    assert a["message"] == "" and a["failure_time_s"] == 0.0  # defaults are present
    assert a["status"] == "RUN_STATUS_OK"
    # Back through the proto JSON parser, and through standard JSON text.
    back = json_format.ParseDict(json.loads(swingplate.to_json(sweep[1].summary)), swingplate.scenario_pb2.Summary())
    assert back == sweep[1].summary
    point = sweep[1].to_dict()
    assert point["index"] == 1 and point["parameters"] == {"model.delta_l_m": 1e-4} and point["history"] is None
    json.dumps(point, allow_nan=False)


def test_client_side_errors_name_snake_case_fields_and_say_each_message_once(client):
    with pytest.raises(ValueError) as info:
        client.evaluate({"preset": "paper_reproduction", "model": {"plate": {"massKg": 1, "masss_kg": 2}}})
    text = str(info.value)
    assert '"model.plate.masss_kg"' in text and "mass_kg" in text and "massKg" not in text
    with pytest.raises(swingplate.InvalidArgumentError) as info:
        client.evaluate({"model": {"stiffness_n_per_m": -1}, "solver": {"step_s": -1}})
    error = info.value
    assert len(error.field_violations) >= 2
    text = str(error)
    for v in error.field_violations:
        assert text.count(f"{v.field}: {v.description}") == 1, text


def _public_members(obj):
    for name, member in inspect.getmembers(obj):
        if name.startswith("_"):
            continue
        if isinstance(member, property) or inspect.isfunction(member):
            yield name, member


def test_every_public_name_has_a_docstring():
    missing = []
    for name in swingplate.__all__:
        obj = getattr(swingplate, name)
        if inspect.ismodule(obj) or not (inspect.isclass(obj) or callable(obj)):
            continue
        if not inspect.getdoc(obj):
            missing.append(name)
        if inspect.isclass(obj) and obj.__module__.startswith("swingplate") and not issubclass(obj, tuple):
            for member_name, member in _public_members(obj):
                if getattr(member, "__module__", "swingplate").startswith("swingplate") and not inspect.getdoc(member):
                    missing.append(f"{name}.{member_name}")
    jobs = swingplate.jobs.Jobs
    missing += [f"Jobs.{n}" for n, m in _public_members(jobs) if not inspect.getdoc(m)]
    assert not missing, missing


def test_to_dataframe_without_pandas_says_how_to_install_it(client):
    run = client.simulate(PAPER, channels=["t"], max_samples=3)
    code = ("import sys; sys.modules['pandas'] = None\n"
            "from swingplate.frames import pandas\n"
            "try:\n    pandas()\nexcept ImportError as e:\n    print(e)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         env=dict(os.environ)).stdout
    assert "python3-pandas" in out and "to_dataframe" in out
    assert len(run.to_dataframe()) == 3  # with pandas present it works


def test_pyproject_declares_its_dependencies():
    package = os.environ.get("SWINGPLATE_PACKAGE_DIR")
    if not package:
        pytest.skip("needs SWINGPLATE_PACKAGE_DIR")
    tomllib = pytest.importorskip("tomllib")
    with open(os.path.join(package, "pyproject.toml"), "rb") as f:
        project = tomllib.load(f)["project"]
    names = {d.split(">")[0].split("=")[0].split("<")[0].strip() for d in project["dependencies"]}
    assert names == {"grpcio", "protobuf", "numpy"}
    assert any(d.startswith("pandas") for d in project["optional-dependencies"]["dataframe"])


def test_to_xarray_is_the_sweep_grid(client):
    pytest.importorskip("xarray")
    sweep = client.sweep(base=PAPER, axes={"c": [1e8, 3e8, 5e8], "dl": [0.0, 1e-4]})
    ds = sweep.to_xarray()
    assert dict(ds.sizes) == {"model.stiffness_n_per_m": 3, "model.delta_l_m": 2}
    assert ds.attrs["units"]["model.delta_l_m"] == "m"
    grid = ds["delta_phi1_percent"].values
    assert np.array_equal(grid.ravel(), sweep.column("delta_phi1_percent"))  # last axis fastest
    assert ds["delta_phi1_percent"].sel({"model.stiffness_n_per_m": 3e8, "model.delta_l_m": 1e-4}).item() == \
        sweep[3].summary.delta_phi1_percent
    assert ds["status"].values.shape == (3, 2)
    zipped = client.sweep(base=PAPER, axes={"c": [1e8, 3e8], "dl": [0.0, 1e-4]}, zip=True)
    with pytest.raises(ValueError, match="not a full Cartesian grid"):
        zipped.to_xarray()
