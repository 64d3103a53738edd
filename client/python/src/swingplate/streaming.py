"""Streaming a simulation: SimulationStream iterates the Simulate stream's
sample batches as they arrive (for live plots) and keeps the header, events
and summary. If the connection drops (UNAVAILABLE), it asks for the rest with
resume_from_sample = the end of its last complete batch (a batch is complete
once the events_following events after it have arrived): the run is
deterministic, so nothing is lost or repeated, wherever the new call lands
(samples it already yielded from an incomplete batch are not yielded again).

Thread safety: one SimulationStream is iterated by one thread; cancel() may
be called from another.
"""
from __future__ import annotations

import threading
import time
from typing import Iterator, List, Optional

import grpc

from swingplate.errors import ProtocolError, SwingplateError, from_rpc_error
from swingplate.history import Batch, batch_array
from swingplate.v1 import scenario_pb2, service_pb2

_METHOD = "Simulate"


class SimulationStream:
    """Iterate for Batch objects; afterwards .summary is set.

    header: StreamHeader (after the first message), channels: channel names,
    events: Event messages, summary: Summary (at the end), resumes: how many
    times the stream was resumed after a dropped connection."""

    def __init__(self, channel: grpc.Channel, stub, request: service_pb2.SimulateRequest, *,
                 timeout: Optional[float], resume: bool = True, max_attempts: int = 4,
                 max_resumes: int = 100, reconnect_timeout: float = 30.0):
        self._channel = channel
        self._stub = stub
        self._reconnect_timeout = reconnect_timeout
        self._request = request
        self._timeout = timeout
        self._resume = resume
        self._max_attempts = max(1, max_attempts)
        self._max_resumes = max_resumes
        self._call = None
        self._cancelled = False
        self._lock = threading.Lock()
        self.header: Optional[service_pb2.StreamHeader] = None
        self.channels: List[str] = []
        self.events: List[service_pb2.Event] = []
        self.summary: Optional[scenario_pb2.Summary] = None
        self.resumes = 0
        self.next_sample = request.resume_from_sample
        self._resume_from = request.resume_from_sample  # end of the last complete batch
        self._batch_end = request.resume_from_sample    # end of the last batch received
        self._missing_events = 0                        # events it still owes
        self._iterated = False

    def cancel(self) -> None:
        """Cancels the call (the server stops the run); iteration then ends."""
        with self._lock:
            self._cancelled = True
            if self._call is not None:
                self._call.cancel()

    def __iter__(self) -> Iterator[Batch]:
        if self._iterated:
            raise RuntimeError("a SimulationStream can be iterated once")
        self._iterated = True
        return self._batches()

    def _open(self):
        request = service_pb2.SimulateRequest()
        request.CopyFrom(self._request)
        request.resume_from_sample = self._resume_from
        with self._lock:
            if self._cancelled:
                return None
            self._call = self._stub.Simulate(request, timeout=self._timeout)
            return self._call

    def _batches(self) -> Iterator[Batch]:
        failures = 0  # consecutive attempts that delivered nothing
        while True:
            call = self._open()
            if call is None:
                return
            progressed = False
            try:
                for response in call:
                    progressed = True
                    kind = response.WhichOneof("payload")
                    if kind == "batch":
                        batch = response.batch
                        if batch.first_sample > self.next_sample:
                            raise ProtocolError(f"expected sample {self.next_sample}, the server sent "
                                                f"{batch.first_sample}", _METHOD)
                        self._batch_end = batch.first_sample + batch.count
                        self._missing_events = batch.events_following
                        if self._missing_events == 0:
                            self._resume_from = self._batch_end
                        skip = self.next_sample - batch.first_sample  # yielded before a resume
                        if skip < batch.count:
                            data = batch_array(batch, len(self.channels))[:, skip:]
                            self.next_sample = self._batch_end
                            yield Batch(batch.sequence, self.next_sample - data.shape[1], data,
                                        self.channels)
                    elif kind == "header":
                        if self.header is None:
                            self.header = response.header
                            self.channels = [c.name for c in response.header.channels]
                    elif kind == "event":
                        if not _seen(self.events, response.event):
                            self.events.append(response.event)
                        if self._missing_events > 0:
                            self._missing_events -= 1
                            if self._missing_events == 0:
                                self._resume_from = self._batch_end
                    elif kind == "summary":
                        self.summary = response.summary
                if self.summary is None:
                    raise ProtocolError("the stream ended without a summary", _METHOD)
                return
            except grpc.RpcError as error:
                if self._cancelled:
                    return
                failures = 0 if progressed else failures + 1
                resumable = (self._resume and error.code() == grpc.StatusCode.UNAVAILABLE
                             and self.summary is None and self.resumes < self._max_resumes
                             and failures < self._max_attempts)
                if not resumable:
                    raise from_rpc_error(error, _METHOD) from None
                if progressed:
                    # Dropped mid-stream: wait (bounded) until some server is reachable again.
                    try:
                        grpc.channel_ready_future(self._channel).result(timeout=self._reconnect_timeout)
                    except grpc.FutureTimeoutError:
                        raise from_rpc_error(error, _METHOD) from None
                else:
                    time.sleep(min(0.1 * 2 ** failures, 2.0))
                self.resumes += 1
            finally:
                call.cancel()  # no-op when finished; stops the server's work if the caller broke off


def _seen(events: List[service_pb2.Event], event: service_pb2.Event) -> bool:
    """A resumed stream may repeat events from before the resume point."""
    return any(e.step == event.step and e.kind == event.kind and e.hinge == event.hinge
               and e.time_s == event.time_s for e in events)


__all__ = ["SimulationStream", "SwingplateError"]
