"""Bearer tokens from the Python client (swingplate/_channel.py) against a
real server with a token file: token=, token_file= and $SWINGPLATE_TOKEN on
unary calls and streams; none or an unknown token raises
UnauthenticatedError without the token in its message; another principal's
job is NotFoundError, the admin sees every job."""
import pytest

import swingplate
from conftest import PAPER
from server_fixtures import TOKENS, token_server  # noqa: F401 (fixture)

ALICE, BOB, ROOT = TOKENS["alice"], TOKENS["bob"], TOKENS["root"]


def test_token_argument_file_and_environment(token_server, tmp_path, monkeypatch):
    monkeypatch.delenv("SWINGPLATE_TOKEN", raising=False)
    with swingplate.Client(token_server.target, token=ALICE) as client:
        assert client.info().channels
        run = client.simulate(PAPER)  # a stream carries the token too
        assert run.summary.stats.steps > 0
    token_file = tmp_path / "token"
    token_file.write_text(BOB + "\n")
    with swingplate.Client(token_server.target, token_file=str(token_file)) as client:
        assert client.info().channels
    monkeypatch.setenv("SWINGPLATE_TOKEN", ROOT)
    with swingplate.Client(token_server.target) as client:
        assert client.info().channels


def test_missing_or_unknown_token_raises_unauthenticated(token_server, monkeypatch):
    monkeypatch.delenv("SWINGPLATE_TOKEN", raising=False)
    for token in (None, "guess-0123456789abcdef"):
        with swingplate.Client(token_server.target, token=token, max_attempts=1) as client:
            with pytest.raises(swingplate.UnauthenticatedError) as raised:
                client.info()
            assert "guess" not in str(raised.value)
            with pytest.raises(swingplate.UnauthenticatedError):
                client.simulate(PAPER)
            assert client.health() == "SERVING"  # probes need no token
    with pytest.raises(ValueError) as bad:
        swingplate.Client(token_server.target, token="has space")
    assert "has space" not in str(bad.value)


def test_jobs_belong_to_their_principal(token_server):
    with swingplate.Client(token_server.target, token=ALICE) as alice, \
            swingplate.Client(token_server.target, token=BOB) as bob, \
            swingplate.Client(token_server.target, token=ROOT) as root:
        job = alice.jobs.submit(base=PAPER, axes={"stiffness": [1e8, 2e8]}, request_id="same-key")
        assert alice.jobs.wait(job.job_id).state == swingplate.service_pb2.JOB_STATE_SUCCEEDED
        for call in (bob.jobs.status, bob.jobs.cancel, bob.jobs.results):
            with pytest.raises(swingplate.NotFoundError):
                call(job.job_id)
        with pytest.raises(swingplate.NotFoundError):
            list(bob.jobs.watch(job.job_id))
        assert job.job_id not in [j.job_id for j in bob.jobs.list()]
        # the same request_id is bob's own key
        bobs = bob.jobs.submit(base=PAPER, axes={"stiffness": [3e8]}, request_id="same-key")
        assert bobs.job_id != job.job_id
        assert [j.job_id for j in alice.jobs.list()] == [job.job_id]
        assert {job.job_id, bobs.job_id} <= {j.job_id for j in root.jobs.list()}
        assert len(root.jobs.results(job.job_id).points) == 2
