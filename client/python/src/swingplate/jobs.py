"""Jobs: sweeps (or single scenarios) that run on the server independently
of the connection and are stored in its database. Client.jobs is a Jobs.

watch() follows a job's progress and results; when the connection drops it
waits (bounded) for the server and resumes with from_index = the number of
results already received, so no result is lost or repeated.

Jobs live in one server's database: use a single-server target for jobs (a
round-robin target could ask a replica that does not know the job).

Thread safety: the methods may be called from several threads.
"""
from __future__ import annotations

import time
import uuid
from typing import Any, Iterator, List, NamedTuple, Optional, Union

import grpc

from swingplate.errors import UnavailableError, from_rpc_error
from swingplate.scenarios import to_message, to_scenario
from swingplate.sweeps import Point, SweepResult, build_spec, progress_reporter
from swingplate.v1 import service_pb2

_TERMINAL = (service_pb2.JOB_STATE_SUCCEEDED, service_pb2.JOB_STATE_FAILED, service_pb2.JOB_STATE_CANCELLED)


class JobUpdate(NamedTuple):
    job: service_pb2.Job          # the job's status with every update
    point: Optional[Point]        # a result, or None in pure progress updates
    result_index: int             # arrival order of `point` (for from_index)


def state_value(state: Union[str, int, None]) -> int:
    """"running" / "JOB_STATE_RUNNING" / JOB_STATE_RUNNING -> the enum value (None -> all)."""
    if state is None:
        return service_pb2.JOB_STATE_UNSPECIFIED
    if isinstance(state, str):
        name = state.upper()
        if not name.startswith("JOB_STATE_"):
            name = "JOB_STATE_" + name
        return service_pb2.JobState.Value(name)
    return int(state)


def is_finished(job: service_pb2.Job) -> bool:
    return job.state in _TERMINAL


class Jobs:
    """The job calls of a Client (Client.jobs): submit, status, cancel, list, results, watch, wait."""

    def __init__(self, client):
        self._client = client

    def _unary(self, method: str, request):
        try:
            return getattr(self._client._jobs_stub, method)(request, timeout=self._client.timeout)
        except grpc.RpcError as error:
            raise from_rpc_error(error, method) from None

    def submit(self, sweep: Any = None, *, scenario: Any = None, request_id: Optional[str] = None,
               label: str = "", history: Any = None, base: Any = None, axes: Any = None, zip: bool = False,
               scenarios: Any = None) -> service_pb2.Job:
        """Submits a sweep (a SweepSpec/dict, or base=/axes=/zip=/scenarios= as
        for Client.sweep) or one scenario. request_id makes it idempotent:
        submitting again with the same id returns the existing job."""
        request = service_pb2.SubmitJobRequest(request_id=request_id or f"py-{uuid.uuid4().hex}", label=label)
        if scenario is not None:
            request.scenario.CopyFrom(to_scenario(scenario))
        else:
            request.sweep.CopyFrom(build_spec(sweep, base=base, axes=axes, zip=zip, scenarios=scenarios))
        if history is not None:
            request.history.CopyFrom(to_message(history, service_pb2.HistoryOptions))
        return self._unary("SubmitJob", request)

    def status(self, job_id: str) -> service_pb2.Job:
        """The job's state and progress (GetJob); NotFoundError for an unknown id."""
        return self._unary("GetJob", service_pb2.GetJobRequest(job_id=job_id))

    def cancel(self, job_id: str) -> service_pb2.Job:
        """Asks the server to cancel the job (CancelJob); its status after the request."""
        return self._unary("CancelJob", service_pb2.CancelJobRequest(job_id=job_id))

    def list(self, state: Union[str, int, None] = None, page_size: int = 0) -> List[service_pb2.Job]:
        """Every job (in the given state), following the pages."""
        request = service_pb2.ListJobsRequest(state=state_value(state), page_size=page_size)
        jobs: List[service_pb2.Job] = []
        while True:
            response = self._unary("ListJobs", request)
            jobs.extend(response.jobs)
            if not response.next_page_token:
                return jobs
            request.page_token = response.next_page_token

    def results(self, job_id: str, start_index: int = 0, page_size: int = 0) -> SweepResult:
        """The stored results by point index, following the pages."""
        request = service_pb2.GetJobResultsRequest(job_id=job_id, start_index=start_index, page_size=page_size)
        points: List[Point] = []
        while True:
            response = self._unary("GetJobResults", request)
            points.extend(Point(r) for r in response.results)
            if response.next_index == 0 or response.next_index <= request.start_index:
                return SweepResult(points, self._client.model)
            request.start_index = response.next_index

    def watch(self, job_id: str, from_index: int = 0, *, resume: bool = True,
              reconnect_timeout: float = 60.0) -> Iterator[JobUpdate]:
        """Updates until the job ends; reconnects and resumes after a dropped connection."""
        client = self._client
        next_index = from_index
        last_contact = time.monotonic()
        contacted = False  # reconnect only to a server that answered before
        while True:
            call = client._jobs_stub.WatchJob(service_pb2.WatchJobRequest(job_id=job_id, from_index=next_index),
                                              timeout=client.stream_timeout)
            try:
                for update in call:
                    contacted = True
                    last_contact = time.monotonic()
                    point = None
                    if update.HasField("result"):
                        if update.result_index < next_index:
                            continue  # already delivered before a reconnect
                        point = Point(update.result)
                        next_index = update.result_index + 1
                    yield JobUpdate(update.job, point, update.result_index)
                return
            except grpc.RpcError as error:
                left = reconnect_timeout - (time.monotonic() - last_contact)
                if not (resume and contacted) or error.code() != grpc.StatusCode.UNAVAILABLE or left <= 0:
                    raise from_rpc_error(error, "WatchJob") from None
                time.sleep(0.1)  # a draining server answers UNAVAILABLE at once
                try:
                    grpc.channel_ready_future(client.channel).result(timeout=left)
                except grpc.FutureTimeoutError:
                    raise UnavailableError(grpc.StatusCode.UNAVAILABLE,
                                           f"no connection for {reconnect_timeout} s", method="WatchJob") from None
            finally:
                call.cancel()

    def wait(self, job_id: str, *, progress: Any = None, reconnect_timeout: float = 60.0) -> service_pb2.Job:
        """Watches until the job ends; returns its final status (progress as in Client.sweep)."""
        job = self.status(job_id)
        update_progress, close = progress_reporter(progress, job.progress.total, "job")
        try:
            for update in self.watch(job_id, reconnect_timeout=reconnect_timeout):
                job = update.job
                update_progress(job.progress.done, job.progress.total)
        finally:
            close()
        return job if is_finished(job) else self.status(job_id)
