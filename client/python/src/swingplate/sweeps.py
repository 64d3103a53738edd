"""Sweeps: building a SweepSpec from Python values, splitting it into chunks
and running the chunks as concurrent RunSweep calls.

One RunSweep call runs on one server, so a sweep is split into chunks of
consecutive point indices that a round-robin channel spreads over every
replica: each chunk sends the whole SweepSpec with a PointRange
(service.proto), and the server, the only place that expands a sweep, runs
exactly those points of the whole sweep (bit for bit the same parameter
values) and reports them with their indices in the whole sweep. A chunk whose
call fails with UNAVAILABLE is run again on whichever replica answers, and
points already received are not reported twice.

The server's max_sweep_points limits one call, i.e. one chunk: a sweep sent in
chunks of at most that many points may be larger (the intended contract: the
limit bounds the cost of a call).

Thread safety: run_sweep blocks until the sweep ends; it calls `on_point`
from its worker threads one at a time (under a lock).
"""
from __future__ import annotations

import math
import threading
import time
from concurrent.futures import FIRST_EXCEPTION, ThreadPoolExecutor, wait
from typing import Any, Callable, Iterable, Iterator, List, Mapping, NamedTuple, Optional, Sequence, Tuple, Union

import grpc
import numpy as np

from swingplate import frames
from swingplate.errors import ProtocolError, SwingplateError, excerpt, from_rpc_error
from swingplate.frames import union_columns
from swingplate.history import point_history
from swingplate.model import ModelCatalog
from swingplate.scenarios import summary_value, to_dict, to_message, to_scenario
from swingplate.v1 import scenario_pb2, service_pb2


class Spacing(NamedTuple):
    """Values of an axis the server spaces: linear() or log()."""

    kind: str  # "linear" or "log"
    start: float
    stop: float  # inclusive
    count: int


def linear(start: float, stop: float, count: int) -> Spacing:
    """count values from start to stop inclusive, evenly spaced."""
    return Spacing("linear", float(start), float(stop), int(count))


def log(start: float, stop: float, count: int) -> Spacing:
    """count values from start to stop inclusive, geometrically spaced (start, stop > 0)."""
    return Spacing("log", float(start), float(stop), int(count))


AxisValues = Union[Spacing, Sequence[float], np.ndarray, float]
AxesLike = Union[Mapping[str, AxisValues], Sequence[Tuple[str, AxisValues]]]


def make_axis(field: str, values: AxisValues) -> service_pb2.Axis:
    """An Axis over `field` (a path or any of the server's aliases: the
    server resolves it) with a Spacing, a list/array of values or one value."""
    axis = service_pb2.Axis(field=field)
    if isinstance(values, Spacing):
        target = axis.linear if values.kind == "linear" else axis.log
        target.start, target.stop, target.count = values.start, values.stop, values.count
    elif isinstance(values, (int, float)):
        axis.list.values.append(float(values))
    else:
        axis.list.values.extend(float(v) for v in np.asarray(values, dtype=float).ravel())
    return axis


def build_spec(spec: Any = None, *, base: Any = None, axes: Optional[AxesLike] = None, zip: bool = False,
               scenarios: Optional[Iterable[Any]] = None) -> service_pb2.SweepSpec:
    """A SweepSpec from a message/dict, or from a base scenario and axes
    ({"stiffness": linear(5e7, 6.5e8, 25), "dl": [-1e-4, 0, 1e-4]}), or an
    explicit list of scenarios."""
    message = to_message(spec, service_pb2.SweepSpec) if spec is not None else service_pb2.SweepSpec()
    if base is not None:
        message.base.MergeFrom(to_scenario(base))
    if axes is not None:
        items = axes.items() if isinstance(axes, Mapping) else axes
        for field, values in items:
            message.axes.append(make_axis(field, values))
    if zip:
        message.combination = service_pb2.COMBINATION_ZIP
    if scenarios is not None:
        for s in scenarios:
            message.scenarios.append(to_scenario(s))
    if not message.axes and not message.scenarios:
        raise ValueError("a sweep needs axes or scenarios")
    if message.axes and message.scenarios:
        raise ValueError("a sweep has either axes or an explicit list of scenarios, not both")
    return message


def _axis_size(axis: service_pb2.Axis) -> int:
    kind = axis.WhichOneof("values")
    if kind is None:
        raise ValueError(f"sweep axis {excerpt(axis.field)} has no values")
    return len(axis.list.values) if kind == "list" else getattr(axis, kind).count


def _is_zip(spec: service_pb2.SweepSpec) -> bool:
    return spec.combination == service_pb2.COMBINATION_ZIP


def count_points(spec: service_pb2.SweepSpec) -> int:
    """The number of points of a sweep (ValueError for zipped axes of unequal length)."""
    if spec.scenarios:
        return len(spec.scenarios)
    sizes = [_axis_size(a) for a in spec.axes]
    if not sizes:
        raise ValueError("the sweep has neither axes nor scenarios")
    if _is_zip(spec):
        if len(set(sizes)) != 1:
            raise ValueError(f"zipped axes must be equally long, got sizes {sizes}")
        return sizes[0]
    return math.prod(sizes)


class Chunk(NamedTuple):
    """Points first_index .. first_index + count - 1 of a sweep."""

    first_index: int
    count: int


def split_sweep(spec: service_pb2.SweepSpec, max_points: int) -> List[Chunk]:
    """Chunks of at most max_points points covering the sweep in order."""
    total = count_points(spec)
    max_points = max(1, int(max_points))
    return [Chunk(b, min(max_points, total - b)) for b in range(0, total, max_points)]


class Point:
    """One sweep (or job) point: index, parameters {canonical field path:
    value}, summary (Summary message), history ({channel: array} or None)."""

    __slots__ = ("index", "parameters", "summary", "history")

    def __init__(self, result: service_pb2.PointResult, index: Optional[int] = None):
        self.index = result.index if index is None else index
        self.parameters = {p.field: p.value for p in result.parameters}
        self.summary = result.summary
        self.history = point_history(result.history) if result.HasField("history") else None

    def value(self, path: str) -> float:
        """A summary value by path ("delta_phi1_percent", "members.N2.maximum_n")."""
        return summary_value(self.summary, path)

    def to_dict(self) -> dict:
        """{"index", "parameters": {path: value}, "summary": to_dict(summary),
        "history": {channel: list} or None}: every key always present."""
        history = None if self.history is None else {k: v.tolist() for k, v in self.history.items()}
        return {"index": self.index, "parameters": dict(self.parameters), "summary": to_dict(self.summary),
                "history": history}

    def __repr__(self) -> str:
        status = scenario_pb2.RunStatus.Name(self.summary.status)
        return f"Point({self.index}, {self.parameters}, {status}, delta_phi1={self.summary.delta_phi1_percent:.4f} %)"


class SweepResult(Sequence[Point]):
    """The points of a sweep (or a job's results) by index. `model` is the
    server's ModelCatalog (Client.model): its aliases name axes in
    parameter() and its units go to to_dataframe()."""

    def __init__(self, points: Iterable[Point], model: Optional[ModelCatalog] = None):
        self.points = sorted(points, key=lambda p: p.index)
        self.model = model

    def __len__(self) -> int:
        return len(self.points)

    def __getitem__(self, i):  # type: ignore[override]
        return self.points[i]

    def __iter__(self) -> Iterator[Point]:
        return iter(self.points)

    @property
    def fields(self) -> List[str]:
        """The axes' field paths (as the server reports them), in axis order."""
        return union_columns([p.parameters for p in self.points])

    def parameter(self, field: str) -> np.ndarray:
        """The values of an axis (path or any server alias) over the points;
        KeyError for a field that is not an axis of the sweep."""
        path = self.model.path(field) if self.model is not None else field
        if self.points and path not in self.fields:
            known = ", ".join(self.fields) or "none (a list of scenarios)"
            raise KeyError(f"{excerpt(field)} is not an axis of this sweep (axes: {known})")
        return np.array([p.parameters.get(path, np.nan) for p in self.points])

    def column(self, path: str) -> np.ndarray:
        """A summary value over the points ("delta_phi1_percent", "members.N2.maximum_n")."""
        return np.array([p.value(path) for p in self.points])

    @property
    def status(self) -> List[str]:
        """The RunStatus names of the points."""
        return [scenario_pb2.RunStatus.Name(p.summary.status) for p in self.points]

    def to_dicts(self) -> List[dict]:
        """Point.to_dict of every point, by index."""
        return [p.to_dict() for p in self.points]

    def to_dataframe(self):
        """A pandas DataFrame, one row per point (index: the point index):
        the axes' field paths, then the flattened summary (frames.flatten:
        "status", "delta_phi1_percent", "stats.steps", "members.N2.maximum_n",
        ...). Every row has every column; df.attrs["units"] holds the axes'
        units from the server's ModelInfo. Needs pandas (ImportError says how
        to install it)."""
        frames.pandas()
        axes = self.fields
        rows = [dict(p.parameters, **frames.flatten(p.summary)) for p in self.points]
        units = {f: self.model.unit(f) for f in axes} if self.model is not None else {}
        return frames.frame(rows, frames.union_columns(rows, axes), [p.index for p in self.points],
                            attrs={"units": units})

    def to_xarray(self):
        """The sweep's grid as an xarray.Dataset: one dimension per axis (its
        coordinate the axis' values), every scalar summary column of
        to_dataframe() a variable over them (ds["delta_phi1_percent"].sel(
        {"model.stiffness_n_per_m": 5e8})); attrs["units"] the axes' units.
        Cartesian sweeps only (ValueError for zipped axes, a partial point
        range or a list of scenarios). Needs xarray (Debian python3-xarray)."""
        frames.xarray()
        df = self.to_dataframe()
        return frames.grid_dataset(df, self.fields, attrs=df.attrs)

    def __repr__(self) -> str:
        return f"SweepResult({len(self.points)} points, fields={self.fields})"


ProgressCallback = Callable[[int, int], None]


def progress_reporter(progress: Union[bool, ProgressCallback, None], total: int, description: str = "sweep"):
    """(update(done, total), close()) for progress=True (tqdm if installed,
    else nothing), a callable(done, total), or None/False."""
    if callable(progress):
        return progress, lambda: None
    if not progress:
        return (lambda done, all_: None), (lambda: None)
    try:
        from tqdm.auto import tqdm
    except ImportError:  # tqdm is optional
        return (lambda done, all_: None), (lambda: None)
    bar = tqdm(total=total, desc=description, unit="pt")

    def update(done: int, all_: int) -> None:
        bar.update(done - bar.n)

    return update, bar.close


def run_sweep(stub, spec: service_pb2.SweepSpec, *, history: Optional[service_pb2.HistoryOptions] = None,
              chunk_size: Optional[int] = None, parallel: int = 4, max_attempts: int = 4,
              timeout: Optional[float] = None, progress: Union[bool, ProgressCallback, None] = None,
              on_point: Optional[Callable[[Point], None]] = None,
              model: Optional[ModelCatalog] = None) -> SweepResult:
    """Runs `spec` as RunSweep calls over point ranges of chunk_size points,
    `parallel` at a time (see the module docstring); the points by index."""
    total = count_points(spec)
    parallel = max(1, int(parallel))
    if chunk_size is None:
        chunk_size = max(1, -(-total // (4 * parallel)))
    chunks = split_sweep(spec, chunk_size)
    seen = [False] * total
    points: List[Point] = []
    lock = threading.Lock()
    failed = threading.Event()
    calls = set()
    update, close = progress_reporter(progress, total)

    def run_chunk(chunk: Chunk) -> None:
        request = service_pb2.SweepRequest(sweep=spec)
        if chunk.count < total:
            request.point_range.first_point = chunk.first_index
            request.point_range.point_count = chunk.count
        if history is not None:
            request.history.CopyFrom(history)
        for attempt in range(1, max(1, max_attempts) + 1):
            if failed.is_set():
                return
            call = stub.RunSweep(request, timeout=timeout)
            with lock:
                calls.add(call)
            try:
                for response in call:
                    if response.WhichOneof("payload") != "point":
                        continue
                    index = response.point.index  # in the whole sweep
                    with lock:
                        if index >= total or seen[index]:
                            continue
                        seen[index] = True
                        point = Point(response.point, index)
                        points.append(point)
                        update(len(points), total)
                        if on_point is not None:
                            on_point(point)
                with lock:
                    missing = sum(1 for i in range(chunk.first_index, chunk.first_index + chunk.count)
                                  if not seen[i])
                if missing:
                    raise ProtocolError(f"RunSweep ended without {missing} of its {chunk.count} points",
                                        "RunSweep")
                return
            except grpc.RpcError as error:
                if failed.is_set():
                    return
                if error.code() != grpc.StatusCode.UNAVAILABLE or attempt >= max_attempts:
                    failure = from_rpc_error(error, "RunSweep")
                    if len(chunks) > 1:
                        last = chunk.first_index + chunk.count - 1
                        failure.message += f" [the call had sweep points {chunk.first_index}..{last}]"
                    raise failure from None
                time.sleep(min(0.2 * 2 ** (attempt - 1), 2.0))
            finally:
                with lock:
                    calls.discard(call)

    def stop_all() -> None:
        failed.set()
        with lock:
            for call in list(calls):
                call.cancel()

    try:
        with ThreadPoolExecutor(max_workers=min(parallel, len(chunks))) as pool:
            futures = [pool.submit(run_chunk, c) for c in chunks]
            try:
                done, _ = wait(futures, return_when=FIRST_EXCEPTION)
            except BaseException:  # KeyboardInterrupt: stop the server's work too
                stop_all()
                raise
            errors = [f.exception() for f in done if f.exception() is not None]
            if errors:
                stop_all()
                raise errors[0]
    finally:
        close()
    return SweepResult(points, model)


__all__ = ["Spacing", "linear", "log", "build_spec", "count_points", "split_sweep",
           "Chunk", "Point", "SweepResult", "run_sweep", "SwingplateError"]
