"""Client: the thin Python client of a swingplate server.

    import swingplate
    with swingplate.Client("127.0.0.1:50051") as client:
        run = client.simulate({"preset": "paper_reproduction", "model": {"delta_l_m": 1e-4}})
        run.summary.delta_phi1_percent, run.history["N2"]         # numpy arrays by channel
        for batch in client.stream(scenario): plot(batch["t"], batch["phi1"])
        client.evaluate([s1, s2], sensitivity={"parameters": ["stiffness"], "outputs": ["delta_phi1_percent"]})
        client.sweep(base=s, axes={"stiffness": swingplate.linear(5e7, 6.5e8, 25)}, progress=True)
        job = client.jobs.submit(axes=..., base=...); client.jobs.wait(job.job_id)

Scenarios are Scenario messages, dicts in the proto JSON mapping, or JSON
strings. Errors raise SwingplateError subclasses with the server's details.

Thread safety: a Client may be shared by threads (gRPC channels and stubs
are thread-safe); each stream is iterated by one thread.
"""
from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from typing import Any, Dict, Iterable, List, Mapping, NamedTuple, Optional, Sequence, Tuple, Union

import grpc

from swingplate._channel import make_channel, resolve_token, with_token
from swingplate.errors import from_rpc_error
from swingplate.history import SimulationResult, join
from swingplate.jobs import Jobs
from swingplate.model import ModelCatalog
from swingplate.scenarios import ScenarioLike, canonical_path, to_dict, to_message, to_scenario
from swingplate.streaming import SimulationStream
from swingplate.sweeps import ProgressCallback, SweepResult, build_spec, run_sweep
from swingplate.v1 import scenario_pb2, service_pb2, service_pb2_grpc

DEFAULT_TARGET = "127.0.0.1:50051"

# grpc.health.v1 without generated stubs: HealthCheckRequest{service = 1}, HealthCheckResponse{status = 1}.
_HEALTH_CHECK = "/grpc.health.v1.Health/Check"
_SERVING_STATUS = {0: "UNKNOWN", 1: "SERVING", 2: "NOT_SERVING", 3: "SERVICE_UNKNOWN"}


def _encode_health_request(service: str) -> bytes:
    data = service.encode()
    if not data:
        return b""
    if len(data) > 127:
        raise ValueError("service name too long")
    return b"\x0a" + bytes([len(data)]) + data


def _decode_health_response(data: bytes) -> str:
    status = data[1] if len(data) >= 2 and data[0] == 0x08 else 0
    return _SERVING_STATUS.get(status, str(status))


class Evaluation(NamedTuple):
    """One scenario's Evaluate result: summary (Summary message),
    sensitivities {(output, parameter as requested): d output / d parameter}
    (NaN where a perturbed run failed) and reports {(output, parameter):
    Sensitivity message} with each derivative's status, message and step."""

    summary: scenario_pb2.Summary
    sensitivities: Dict[Tuple[str, str], float]
    aliases: Mapping[str, str] = {}  # the server's (Client.model.aliases), for derivative()
    reports: Mapping[Tuple[str, str], service_pb2.Sensitivity] = {}

    def report(self, output: str, parameter: str) -> service_pb2.Sensitivity:
        """The Sensitivity message of d output / d parameter: .status
        (RUN_STATUS_OK, or why the derivative is NaN), .message, .step."""
        wanted = canonical_path(parameter, self.aliases)
        for (o, p), value in self.reports.items():
            if o == output and canonical_path(p, self.aliases) == wanted:
                return value
        raise KeyError((output, parameter))

    def derivative(self, output: str, parameter: str) -> float:
        """d output / d parameter; the parameter by path or by any of the server's aliases."""
        if (output, parameter) in self.sensitivities:
            return self.sensitivities[(output, parameter)]
        wanted = canonical_path(parameter, self.aliases)
        for (o, p), value in self.sensitivities.items():
            if o == output and canonical_path(p, self.aliases) == wanted:
                return value
        raise KeyError((output, parameter))

    def to_dict(self) -> dict:
        """{"summary": to_dict(summary), "sensitivities": [{"output", "parameter", "derivative"}]}."""
        return {"summary": to_dict(self.summary),
                "sensitivities": [to_dict(s) for s in self.reports.values()] or
                                 [{"output": o, "parameter": p, "derivative": d}
                                  for (o, p), d in self.sensitivities.items()]}


class Client:
    """A connection to one server or, with a multi-address target
    ("ipv4:127.0.0.1:50051,127.0.0.1:50052", "dns:///swingplate:50051"), to
    several, with round-robin load balancing.

    timeout: deadline of unary calls in seconds (None: no deadline);
    stream_timeout: deadline of streams (default none). TLS: tls=True and
    optionally root_certificates / private_key / certificate_chain (PEM bytes),
    server_name (override of the expected certificate name). Authentication:
    token (a bearer token), else token_file (its first line), else
    $SWINGPLATE_TOKEN; sent as `authorization: Bearer ...` with every call."""

    def __init__(self, target: str = DEFAULT_TARGET, *, timeout: Optional[float] = 60.0,
                 stream_timeout: Optional[float] = None, tls: bool = False,
                 root_certificates: Optional[bytes] = None, private_key: Optional[bytes] = None,
                 certificate_chain: Optional[bytes] = None, server_name: Optional[str] = None,
                 load_balancing: str = "round_robin", max_attempts: int = 4,
                 channel: Optional[grpc.Channel] = None, token: Optional[str] = None,
                 token_file: Optional[str] = None):
        self.target = target
        self.timeout = timeout
        self.stream_timeout = stream_timeout
        self.max_attempts = max_attempts
        self.channel = with_token(channel or make_channel(
            target, tls=tls, root_certificates=root_certificates, private_key=private_key,
            certificate_chain=certificate_chain, server_name=server_name,
            load_balancing=load_balancing, max_attempts=max_attempts), resolve_token(token, token_file))
        self._simulation_stub = service_pb2_grpc.SimulationServiceStub(self.channel)
        self._jobs_stub = service_pb2_grpc.JobServiceStub(self.channel)
        self._health_check = self.channel.unary_unary(_HEALTH_CHECK)
        self._model: Optional[ModelCatalog] = None
        self.jobs = Jobs(self)

    # -- lifecycle ---------------------------------------------------------
    def close(self) -> None:
        """Closes the channel (calls in flight are cancelled)."""
        self.channel.close()

    def __enter__(self) -> "Client":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def wait_ready(self, timeout: float = 10.0) -> None:
        """Blocks until the channel is connected (grpc.FutureTimeoutError otherwise)."""
        grpc.channel_ready_future(self.channel).result(timeout=timeout)

    # -- information -------------------------------------------------------
    def info(self) -> service_pb2.ModelInfo:
        """The server's ModelInfo (GetModelInfo): parameters with units and
        ranges, presets, channels, aliases, limits. Asked anew each call;
        Client.model keeps the first answer."""
        try:
            return self._simulation_stub.GetModelInfo(service_pb2.GetModelInfoRequest(), timeout=self.timeout)
        except grpc.RpcError as error:
            raise from_rpc_error(error, "GetModelInfo") from None

    def health(self, service: str = "", *, wait: bool = False) -> str:
        """"SERVING", "NOT_SERVING", ... of grpc.health.v1 (the whole server by default)."""
        try:
            response = self._health_check(_encode_health_request(service), timeout=self.timeout,
                                          wait_for_ready=wait)
        except grpc.RpcError as error:
            raise from_rpc_error(error, "health check") from None
        return _decode_health_response(response)

    # -- one scenario ------------------------------------------------------
    def _simulate_request(self, scenario: ScenarioLike, channels: Optional[Sequence[str]], decimation: int,
                          max_samples: int, events: bool, batch_size: int,
                          resume_from_sample: int, max_batch_latency_s: float = 0.0) -> service_pb2.SimulateRequest:
        request = service_pb2.SimulateRequest(scenario=to_scenario(scenario), include_events=events,
                                              batch_size=batch_size, resume_from_sample=resume_from_sample,
                                              max_batch_latency_s=max_batch_latency_s)
        request.history.decimation = decimation
        request.history.max_samples = max_samples
        if channels:
            request.history.channels.extend(channels)
        return request

    def stream(self, scenario: ScenarioLike, *, channels: Optional[Sequence[str]] = None, decimation: int = 0,
               max_samples: int = 0, events: bool = False, batch_size: int = 0, resume_from_sample: int = 0,
               resume: bool = True, max_batch_latency_s: float = 0.0) -> SimulationStream:
        """The Simulate stream: iterate for Batch objects as they arrive
        (batch["N2"] is a numpy array); .header, .events, .summary are set as
        they arrive. A dropped connection is resumed from the next sample.
        A batch leaves when it holds batch_size samples or its oldest sample
        has waited max_batch_latency_s (0: the server's default, 0.05 s)."""
        request = self._simulate_request(scenario, channels, decimation, max_samples, events, batch_size,
                                         resume_from_sample, max_batch_latency_s)
        return SimulationStream(self.channel, self._simulation_stub, request, timeout=self.stream_timeout,
                                resume=resume, max_attempts=self.max_attempts)

    def simulate(self, scenario: ScenarioLike, *, channels: Optional[Sequence[str]] = None, decimation: int = 0,
                 max_samples: int = 0, events: bool = False, batch_size: int = 0,
                 resume: bool = True) -> SimulationResult:
        """Runs one scenario; .summary, .history ({channel: numpy array}), .units, .header, .events."""
        stream = self.stream(scenario, channels=channels, decimation=decimation, max_samples=max_samples,
                             events=events, batch_size=batch_size, resume=resume)
        arrays = [batch.data for batch in stream]
        return SimulationResult(stream.header, stream.summary, join(arrays, len(stream.channels)),
                                stream.events, stream.resumes)

    # -- batches -----------------------------------------------------------
    @property
    def model(self) -> ModelCatalog:
        """The server's aliases, parameter units and channels (GetModelInfo,
        fetched once): the client's only source of names."""
        if self._model is None:
            self._model = ModelCatalog(self.info())
        return self._model

    def limits(self) -> service_pb2.Limits:
        """The server's limits (ModelInfo.limits), fetched once."""
        return self.model.info.limits

    def scenario(self, scenario: ScenarioLike, **values: float) -> scenario_pb2.Scenario:
        """to_scenario with the server's aliases: client.scenario(base, c=4e8, D=0.1, model__delta_l_m=1e-4)."""
        return to_scenario(scenario, aliases=self.model.aliases, **values)

    def evaluate(self, scenarios: Union[ScenarioLike, Iterable[ScenarioLike]], *, sensitivity: Any = None,
                 batch_size: Optional[int] = None, parallel: int = 4) -> Union[Evaluation, List[Evaluation]]:
        """Summaries (and optional sensitivities: {"parameters": [...], "outputs":
        [...], "relative_step": 1e-4}) of scenarios, in order. One scenario in,
        one Evaluation out; a list in, a list out. Long lists are split into
        calls of at most batch_size (default: the server's limit) that run in
        parallel (over replicas with a round-robin target)."""
        single = isinstance(scenarios, (scenario_pb2.Scenario, Mapping, str))
        messages = [to_scenario(scenarios)] if single else [to_scenario(s) for s in scenarios]
        request_sensitivity = (to_message(sensitivity, service_pb2.SensitivityRequest)
                               if sensitivity is not None else None)
        aliases = self.model.aliases if request_sensitivity is not None else {}
        if batch_size is None:
            batch_size = len(messages) if len(messages) <= 1 else (self.limits().max_scenarios_per_evaluate or 64)
        batch_size = max(1, batch_size)
        groups = [messages[i:i + batch_size] for i in range(0, len(messages), batch_size)] or [[]]

        def call(group: List[scenario_pb2.Scenario]) -> List[Evaluation]:
            request = service_pb2.EvaluateRequest(scenarios=group)
            if request_sensitivity is not None:
                request.sensitivity.CopyFrom(request_sensitivity)
            try:
                response = self._simulation_stub.Evaluate(request, timeout=self.timeout)
            except grpc.RpcError as error:
                raise from_rpc_error(error, "Evaluate") from None
            return [Evaluation(r.summary, {(s.output, s.parameter): s.derivative for s in r.sensitivities},
                               aliases, {(s.output, s.parameter): s for s in r.sensitivities})
                    for r in response.results]

        if len(groups) == 1:
            results = call(groups[0])
        else:
            with ThreadPoolExecutor(max_workers=max(1, parallel)) as pool:
                results = [e for part in pool.map(call, groups) for e in part]
        return results[0] if single else results

    def sweep(self, spec: Any = None, *, base: Any = None, axes: Any = None, zip: bool = False,
              scenarios: Optional[Iterable[Any]] = None, history: Any = None,
              progress: Union[bool, ProgressCallback, None] = None, chunk_size: Optional[int] = None,
              parallel: int = 4, on_point=None) -> SweepResult:
        """Runs a sweep: a SweepSpec (message/dict), or base + axes
        ({"stiffness": swingplate.linear(5e7, 6.5e8, 25), "dl": [-1e-4, 0, 1e-4]};
        Cartesian, or zip=True), or an explicit list of scenarios. history
        (a HistoryOptions dict, e.g. {"channels": ["N2"], "max_samples": 200})
        attaches a decimated history to each point. progress=True shows a tqdm
        bar; a callable(done, total) gets the counts. The sweep runs as
        concurrent calls of chunk_size points (parallel in flight) so that a
        round-robin target spreads it over replicas: each call is a point
        range of the same sweep (the server expands it; the values are those
        of the whole sweep, bit for bit). The server's max_sweep_points
        limits each call, not the sweep."""
        message = build_spec(spec, base=base, axes=axes, zip=zip, scenarios=scenarios)
        history_options = to_message(history, service_pb2.HistoryOptions) if history is not None else None
        return run_sweep(self._simulation_stub, message, history=history_options, chunk_size=chunk_size,
                         parallel=parallel, max_attempts=self.max_attempts, timeout=self.stream_timeout,
                         progress=progress, on_point=on_point, model=self.model)


__all__ = ["Client", "Evaluation", "DEFAULT_TARGET"]
