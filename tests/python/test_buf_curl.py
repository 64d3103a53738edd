"""The API through buf curl (npm's @bufbuild/buf, tools/buf) against a real
server, with no schema but the server's reflection (issue 11, checks):
--list-methods over reflection v1 and v1alpha, health Check, GetModelInfo,
Evaluate, and Simulate with per-channel doubles (HistoryOptions.layout)."""
import json
import os
import subprocess

import numpy as np
import pytest

from conftest import PAPER

BUF = os.environ.get("SWINGPLATE_BUF")
pytestmark = pytest.mark.skipif(not BUF, reason="needs SWINGPLATE_BUF (tools/buf, scripts/setup.sh)")


def buf_curl(server, tmp_path, *args, body=None, method=""):
    command = [BUF, "curl", "--protocol", "grpc", "--http2-prior-knowledge", *args]
    if body is not None:
        command += ["-d", json.dumps(body)]
    command.append(f"http://{server.target}/{method}".rstrip("/"))
    done = subprocess.run(command, capture_output=True, text=True, timeout=60,
                          env=dict(os.environ, BUF_CACHE_DIR=str(tmp_path / "cache")))
    assert done.returncode == 0, done.stderr
    return done.stdout


def messages(text):
    """The JSON messages buf curl prints one after another."""
    decoder, text, found = json.JSONDecoder(), text.strip(), []
    while text:
        message, end = decoder.raw_decode(text)
        found.append(message)
        text = text[end:].strip()
    return found


@pytest.mark.parametrize("protocol", ["grpc-v1", "grpc-v1alpha"])
def test_list_methods_via_reflection(server, tmp_path, protocol):
    methods = buf_curl(server, tmp_path, "--list-methods", "--reflect-protocol", protocol).split()
    for method in ("swingplate.v1.SimulationService/Simulate", "swingplate.v1.JobService/SubmitJob",
                   "grpc.health.v1.Health/Check"):
        assert method in methods, methods


def test_health_model_info_and_evaluate(server, tmp_path):
    health = messages(buf_curl(server, tmp_path, body={"service": "swingplate.v1.SimulationService"},
                               method="grpc.health.v1.Health/Check"))
    assert health == [{"status": "SERVING"}]
    info = messages(buf_curl(server, tmp_path, body={}, method="swingplate.v1.SimulationService/GetModelInfo"))[0]
    assert {"alias": "c", "field": "model.stiffness_n_per_m"} in info["aliases"]
    evaluated = messages(buf_curl(server, tmp_path, body={"scenarios": [PAPER]},
                                  method="swingplate.v1.SimulationService/Evaluate"))[0]
    assert round(evaluated["results"][0]["summary"]["deltaPhi1Percent"], 2) == 21.92


def test_simulate_with_per_channel_doubles(client, server, tmp_path):
    history = {"channels": ["t", "phi1", "N2"], "max_samples": 40, "layout": "SAMPLE_LAYOUT_COLUMNS"}
    out = buf_curl(server, tmp_path, body={"scenario": PAPER, "history": history},
                   method="swingplate.v1.SimulationService/Simulate")
    batches = [m["batch"] for m in messages(out) if "batch" in m]
    assert batches and all("data" not in b for b in batches)
    reference = client.simulate(PAPER, channels=history["channels"], max_samples=history["max_samples"])
    for c, name in enumerate(history["channels"]):
        assert all(b["columns"][c]["channel"] == name for b in batches)
        values = [v for b in batches for v in b["columns"][c]["values"]]
        assert np.array_equal(np.array(values, dtype=float), reference.history[name]), name
