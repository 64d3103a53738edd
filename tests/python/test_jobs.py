"""The jobs API: submit (idempotent on request_id), status, watch (with
from_index, and across a server crash and restart), cancel, list, results."""
import uuid

import pytest

import swingplate
from swingplate.v1 import service_pb2
from conftest import ITEM3, PAPER, start_server, without_timing

AXES = {"stiffness": swingplate.linear(5e7, 6.5e8, 5), "dl": [-1e-4, 0.0, 1e-4]}


def test_job_lifecycle_and_results_equal_a_sweep(client):
    job = client.jobs.submit(base=PAPER, axes=AXES, label="lifecycle")
    assert job.job_id and job.label == "lifecycle"
    updates = list(client.jobs.watch(job.job_id))
    points = [u.point for u in updates if u.point is not None]
    assert sorted(p.index for p in points) == list(range(15))
    assert [u.result_index for u in updates if u.point is not None] == list(range(15))
    final = updates[-1].job
    assert final.state == service_pb2.JOB_STATE_SUCCEEDED and final.progress.done == final.progress.total == 15
    assert client.jobs.status(job.job_id).state == service_pb2.JOB_STATE_SUCCEEDED
    stored = client.jobs.results(job.job_id)
    swept = client.sweep(base=PAPER, axes=AXES)
    assert [p.parameters for p in stored] == [p.parameters for p in swept]
    assert [without_timing(p.summary) for p in stored] == [without_timing(p.summary) for p in swept]
    # Pages: the same results when fetched a few at a time.
    paged = client.jobs.results(job.job_id, page_size=4)
    assert [p.index for p in paged] == list(range(15))
    assert job.job_id in [j.job_id for j in client.jobs.list()]
    assert job.job_id in [j.job_id for j in client.jobs.list(state="succeeded", page_size=1)]
    assert job.job_id not in [j.job_id for j in client.jobs.list(state="running")]


def test_submit_is_idempotent_on_request_id(client):
    request_id = f"test-{uuid.uuid4().hex}"
    first = client.jobs.submit(scenario=ITEM3, request_id=request_id)
    again = client.jobs.submit(scenario=ITEM3, request_id=request_id)
    assert again.job_id == first.job_id
    final = client.jobs.wait(first.job_id)
    assert final.state == service_pb2.JOB_STATE_SUCCEEDED
    (point,) = client.jobs.results(first.job_id)
    assert point.summary.phi1_tau_deg == pytest.approx(14.5712, abs=0.002)


def test_watch_from_index_skips_what_was_received(client):
    job = client.jobs.submit(base=PAPER, axes=AXES)
    client.jobs.wait(job.job_id)
    everything = [u for u in client.jobs.watch(job.job_id) if u.point is not None]
    rest = [u for u in client.jobs.watch(job.job_id, from_index=10) if u.point is not None]
    assert [u.result_index for u in rest] == [10, 11, 12, 13, 14]
    assert [u.point.index for u in rest] == [u.point.index for u in everything[10:]]


def test_cancel_stops_a_job(client):
    job = client.jobs.submit(base=PAPER, axes={"stiffness": swingplate.linear(5e7, 6.5e8, 3000)})
    cancelled = client.jobs.cancel(job.job_id)
    assert cancelled.job_id == job.job_id
    final = client.jobs.wait(job.job_id)
    assert final.state == service_pb2.JOB_STATE_CANCELLED
    assert final.progress.done < 3000


def test_a_job_cancelled_while_running_states_no_time_left(client):
    job = client.jobs.submit(base=PAPER, axes={"stiffness": swingplate.linear(5e7, 6.5e8, 3000)})
    for update in client.jobs.watch(job.job_id):
        if update.job.progress.done > 0 and update.job.progress.estimated_remaining_s > 0:
            break  # running, with an estimate
    cancelled = client.jobs.cancel(job.job_id)
    final = client.jobs.wait(job.job_id)
    assert final.state == service_pb2.JOB_STATE_CANCELLED and 0 < final.progress.done < 3000
    assert cancelled.progress.estimated_remaining_s == 0 and final.progress.estimated_remaining_s == 0


def test_watch_resumes_after_the_server_crashes(tmp_path):
    server = start_server(tmp_path)
    try:
        with swingplate.Client(server.target) as client:
            job = client.jobs.submit(base=PAPER, axes={"stiffness": swingplate.linear(5e7, 6.5e8, 600)})
            seen = []
            restarted = False
            for update in client.jobs.watch(job.job_id, reconnect_timeout=30):
                if update.point is not None:
                    seen.append(update.result_index)
                if len(seen) == 20 and not restarted:
                    server.kill()      # kill -9: the job and its results are in the database
                    server.start()
                    restarted = True
            assert restarted and update.job.state == service_pb2.JOB_STATE_SUCCEEDED
            assert seen == list(range(len(seen)))  # no result twice, none missing
            results = client.jobs.results(job.job_id)
            assert [p.index for p in results] == list(range(600))
    finally:
        server.close()
