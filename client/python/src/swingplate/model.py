"""ModelCatalog: the names and units the server states in its ModelInfo.

The server is the one source of truth for the field aliases ("c", "D",
"stiffness", ... for scenario field paths), the units of the parameters and
the history channels: the client reads them from GetModelInfo (once per
Client, see Client.model) and keeps no table of its own.

Thread safety: a ModelCatalog is an immutable value once built.
"""
from __future__ import annotations

from types import MappingProxyType
from typing import List, Mapping

from swingplate.v1 import service_pb2


class ModelCatalog:
    """Aliases, parameter units and channels of one server's ModelInfo.

    aliases: {alias: scenario field path}; parameter_units: {field path:
    unit}; channels: the channel names in the server's order; channel_units:
    {channel: unit}; info: the ModelInfo message itself."""

    def __init__(self, info: service_pb2.ModelInfo):
        self.info = info
        self.aliases: Mapping[str, str] = MappingProxyType({a.alias: a.field for a in info.aliases})
        self.parameter_units: Mapping[str, str] = MappingProxyType({p.field: p.unit for p in info.parameters})
        self.channels: List[str] = [c.name for c in info.channels]
        self.channel_units: Mapping[str, str] = MappingProxyType({c.name: c.unit for c in info.channels})

    def path(self, path_or_alias: str) -> str:
        """The scenario field path of an alias ("c" -> "model.stiffness_n_per_m"); a path is returned as is."""
        return self.aliases.get(path_or_alias, path_or_alias)

    def unit(self, path_or_alias: str) -> str:
        """The unit of a parameter (path or alias) or of a channel; "" when the server states none."""
        path = self.path(path_or_alias)
        return self.parameter_units.get(path, self.channel_units.get(path_or_alias, ""))

    def __repr__(self) -> str:
        return (f"ModelCatalog(version={self.info.version!r}, {len(self.aliases)} aliases, "
                f"{len(self.parameter_units)} parameters, {len(self.channels)} channels)")


__all__ = ["ModelCatalog"]
