"""Time histories as numpy arrays.

A SampleBatch holds `count` samples of every selected channel as columnar
little-endian doubles (channel-major), so a batch becomes a (channels, count)
array with one numpy.frombuffer call and no Python loop per sample; a whole
history is one np.concatenate of its batches.

Thread safety: pure functions; Batch and SimulationResult are plain values.
"""
from __future__ import annotations

from typing import Dict, List, Optional, Sequence

import numpy as np

from swingplate import frames
from swingplate.errors import ProtocolError
from swingplate.scenarios import to_dict
from swingplate.v1 import scenario_pb2, service_pb2


def batch_array(batch: service_pb2.SampleBatch, channel_count: int) -> np.ndarray:
    """The batch as a read-only (channels, count) float64 array (no copy of
    the bytes); a batch in HistoryOptions.layout SAMPLE_LAYOUT_COLUMNS (one
    list per channel) as a new array."""
    if batch.columns:
        if len(batch.columns) != channel_count or any(len(c.values) != batch.count for c in batch.columns):
            raise ProtocolError(f"sample batch {batch.sequence} has {len(batch.columns)} channel lists, "
                                f"expected {channel_count} of {batch.count} values")
        return np.array([c.values for c in batch.columns], dtype=float).reshape(channel_count, batch.count)
    data = batch.data
    if len(data) != 8 * batch.count * channel_count:
        raise ProtocolError(
            f"sample batch {batch.sequence} has {len(data)} bytes, expected "
            f"{8 * batch.count * channel_count} ({batch.count} samples x {channel_count} channels)")
    return np.frombuffer(data, dtype="<f8").reshape(channel_count, batch.count)


def columns(matrix: np.ndarray, names: Sequence[str]) -> Dict[str, np.ndarray]:
    """{channel name: row view} of a (channels, samples) array."""
    return {name: matrix[i] for i, name in enumerate(names)}


class Batch:
    """Samples [first_sample, first_sample + count) of a stream."""

    __slots__ = ("sequence", "first_sample", "count", "data", "channels")

    def __init__(self, sequence: int, first_sample: int, data: np.ndarray, channels: Sequence[str]):
        self.sequence = sequence
        self.first_sample = first_sample
        self.count = data.shape[1]
        self.data = data                 # (channels, count)
        self.channels = list(channels)

    def __getitem__(self, name: str) -> np.ndarray:
        """The batch's samples of one channel."""
        return self.data[self.channels.index(name)]

    @property
    def columns(self) -> Dict[str, np.ndarray]:
        """{channel: the batch's samples of it}."""
        return columns(self.data, self.channels)

    def __repr__(self) -> str:
        return f"Batch(sequence={self.sequence}, first_sample={self.first_sample}, count={self.count})"


class SimulationResult:
    """A finished Simulate call.

    history: {channel name: 1-D float64 array} (views into `matrix`, shape
    (channels, samples)); units: {channel name: unit}; header: the
    StreamHeader (resolved scenario, initial state, decimation); summary: the
    Summary; events: the Event messages (if requested)."""

    def __init__(self, header: service_pb2.StreamHeader, summary: scenario_pb2.Summary,
                 matrix: np.ndarray, events: List[service_pb2.Event], resumes: int = 0):
        self.header = header
        self.summary = summary
        self.matrix = matrix
        self.channels = [c.name for c in header.channels]
        self.units = {c.name: c.unit for c in header.channels}
        self.history = columns(matrix, self.channels)
        self.events = events
        self.resumes = resumes

    @property
    def samples(self) -> int:
        """The number of samples (of every channel)."""
        return self.matrix.shape[1]

    def to_dataframe(self):
        """The history as a pandas DataFrame: one column per channel in the
        server's order (the names of StreamHeader.channels), one row per
        sample (index: the sample number); df.attrs["units"] = {channel: unit}
        and df.attrs["summary"] = to_dict(summary). Needs pandas (ImportError
        says how to install it)."""
        pd = frames.pandas()
        df = pd.DataFrame({name: self.matrix[i] for i, name in enumerate(self.channels)},
                          columns=self.channels)
        df.index.name = "sample"
        df.attrs.update({"units": dict(self.units), "summary": to_dict(self.summary)})
        return df

    def to_dict(self) -> dict:
        """{"header", "summary", "events" (to_dict of each), "history": {channel: list}}."""
        return {"header": to_dict(self.header), "summary": to_dict(self.summary),
                "events": [to_dict(e) for e in self.events],
                "history": {name: column.tolist() for name, column in self.history.items()}}

    def __repr__(self) -> str:
        status = scenario_pb2.RunStatus.Name(self.summary.status)
        return (f"SimulationResult({status}, tau={self.summary.tau_s:.6f} s, "
                f"delta_phi1={self.summary.delta_phi1_percent:.4f} %, "
                f"{self.samples} samples x {len(self.channels)} channels)")


def join(batches: List[np.ndarray], channel_count: int) -> np.ndarray:
    """One (channels, samples) array from batch arrays."""
    if not batches:
        return np.empty((channel_count, 0))
    return np.concatenate(batches, axis=1)


def point_history(history: Optional[service_pb2.History]) -> Optional[Dict[str, np.ndarray]]:
    """A sweep point's attached history as {channel: array}, or None."""
    if history is None or not history.channels:
        return None
    names = [c.name for c in history.channels]
    return columns(batch_array(history.samples, len(names)), names)
