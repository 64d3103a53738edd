"""Error mapping: server statuses become SwingplateError subclasses carrying
the google.rpc details decoded from the grpc-status-details-bin trailer."""
import socket

import grpc
import pytest

import swingplate
from conftest import PAPER


def test_invalid_field_raises_invalid_argument_with_violation(client):
    with pytest.raises(swingplate.InvalidArgumentError) as caught:
        client.simulate({"model": {"stiffness_n_per_m": -1}})
    error = caught.value
    assert error.code == grpc.StatusCode.INVALID_ARGUMENT
    assert error.field_violations == [swingplate.FieldViolation("scenario.model.stiffness_n_per_m", "must be > 0")]
    assert "scenario.model.stiffness_n_per_m" in str(error) and isinstance(error, ValueError)


def test_exclusive_fields_are_named(client):
    with pytest.raises(swingplate.InvalidArgumentError) as caught:
        client.evaluate({"model": {"damping_factor": 0.1, "viscosity_n_s_per_m": 5.0}})
    fields = [v.field for v in caught.value.field_violations]
    assert len(fields) == 1 and fields[0].endswith("model.damping_factor")
    assert "viscosity_n_s_per_m" in caught.value.field_violations[0].description


def test_evaluate_names_the_bad_scenario(client):
    with pytest.raises(swingplate.InvalidArgumentError) as caught:
        client.evaluate([PAPER, {"solver": {"step_s": 0}}])
    assert [v.field for v in caught.value.field_violations] == ["scenarios[1].solver.step_s"]


def test_unknown_channel(client):
    with pytest.raises(swingplate.InvalidArgumentError) as caught:
        client.simulate(PAPER, channels=["t", "bogus"])
    assert caught.value.field_violations[0].field == "history.channels[1]"


def test_limit_raises_resource_exhausted_naming_it(client):
    limit = client.info().limits.max_simulated_time_s
    with pytest.raises(swingplate.ResourceExhaustedError) as caught:
        client.simulate({"stop": {"kind": "STOP_FINAL_TIME", "final_time_s": 2 * limit}})
    assert caught.value.code == grpc.StatusCode.RESOURCE_EXHAUSTED
    assert [v.subject for v in caught.value.quota_violations] == ["max_simulated_time_s"]


def test_sweep_error_is_raised_from_the_workers(client):
    with pytest.raises(swingplate.InvalidArgumentError) as caught:
        client.sweep(base=PAPER, axes={"stiffness": [5e8, -1.0]}, chunk_size=1)
    violation = caught.value.field_violations[0]
    assert violation.field == "sweep.axes[0]" and "must be > 0" in violation.description
    # The server numbers points within the call; the client says which points the call had.
    assert "sweep points 1..1" in str(caught.value)


def test_unknown_job_raises_not_found(client):
    with pytest.raises(swingplate.NotFoundError) as caught:
        client.jobs.status("no-such-job")
    assert isinstance(caught.value, LookupError) and caught.value.method == "GetJob"


def test_unknown_field_in_a_dict_is_rejected_locally(client):
    with pytest.raises(ValueError, match="stiffnes"):
        client.simulate({"model": {"stiffnes": 5e8}})


def test_local_errors_quote_caller_text_as_an_excerpt():
    from swingplate.errors import excerpt
    assert excerpt('a"b\\c\n') == '"a\\"b\\\\c\\x0a"'  # as the server's Excerpt
    long_path = "model." + "x" * 100_000
    with pytest.raises(ValueError) as caught:
        swingplate.to_scenario(PAPER, **{long_path.replace(".", "__"): 1.0})
    message = str(caught.value)
    assert len(message) < 400 and "(100006 bytes)" in message


def test_deadline_exceeded():
    # A sweep far longer than the deadline (the server runs ~1000 scenarios/s here).
    with swingplate.LocalServer() as server, swingplate.Client(server.target) as client:
        client.stream_timeout = 0.05
        with pytest.raises(swingplate.DeadlineExceededError) as caught:
            client.sweep(base=PAPER, axes={"stiffness": swingplate.linear(5e7, 6.5e8, 2000)}, parallel=1,
                         chunk_size=2000)
        assert isinstance(caught.value, TimeoutError)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_unreachable_server_raises_unavailable():
    with swingplate.Client(f"127.0.0.1:{free_port()}", timeout=5) as client:
        with pytest.raises(swingplate.UnavailableError) as caught:
            client.evaluate(PAPER)
        assert isinstance(caught.value, ConnectionError)
        with pytest.raises(swingplate.UnavailableError):
            client.simulate(PAPER)
        with pytest.raises(swingplate.UnavailableError):
            client.sweep(base=PAPER, axes={"stiffness": [5e8]})
