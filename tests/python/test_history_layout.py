"""HistoryOptions.layout = SAMPLE_LAYOUT_COLUMNS (issue 11.3): samples as one
list of doubles per channel for JSON tools, the same values as the packed
default (buf curl reads them: test_buf_curl.py)."""
import grpc
import numpy as np
import pytest

import swingplate
from swingplate.v1 import service_pb2
from conftest import PAPER

HISTORY = {"channels": ["t", "phi1", "N2"], "max_samples": 40}


def simulate_batches(client, layout):
    request = service_pb2.SimulateRequest(scenario=swingplate.to_scenario(PAPER), batch_size=16)
    request.history.channels.extend(HISTORY["channels"])
    request.history.max_samples = HISTORY["max_samples"]
    request.history.layout = layout
    return [r.batch for r in client._simulation_stub.Simulate(request) if r.HasField("batch")]


def test_columns_hold_the_packed_values(client):
    packed = simulate_batches(client, service_pb2.SAMPLE_LAYOUT_PACKED)
    columns = simulate_batches(client, service_pb2.SAMPLE_LAYOUT_COLUMNS)
    assert len(packed) == len(columns) > 1
    for p, c in zip(packed, columns):
        assert (p.first_sample, p.count) == (c.first_sample, c.count) and c.data == b""
        assert [col.channel for col in c.columns] == HISTORY["channels"]
        expected = np.frombuffer(p.data, "<f8").reshape(3, p.count)
        assert np.array_equal(np.array([col.values for col in c.columns]), expected)


def test_sweep_point_histories_in_columns(client):
    packed = client.sweep(base=PAPER, axes={"dl": [0.0, 1e-4]}, history=HISTORY)
    columns = client.sweep(base=PAPER, axes={"dl": [0.0, 1e-4]},
                           history=dict(HISTORY, layout="SAMPLE_LAYOUT_COLUMNS"))
    for p, c in zip(packed, columns):
        assert list(c.history) == HISTORY["channels"]
        for name in HISTORY["channels"]:
            assert np.array_equal(p.history[name], c.history[name])


def test_an_unknown_layout_is_refused_naming_the_field(client):
    request = service_pb2.SimulateRequest(scenario=swingplate.to_scenario(PAPER))
    request.history.layout = 7
    with pytest.raises(grpc.RpcError) as info:
        list(client._simulation_stub.Simulate(request))
    assert info.value.code() == grpc.StatusCode.INVALID_ARGUMENT and "history.layout" in info.value.details()
