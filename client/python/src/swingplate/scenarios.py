"""Scenarios as plain dicts or messages, and values by field path.

A scenario is a swingplate.v1.Scenario message, a dict in its proto JSON
mapping ({"preset": "paper_reproduction", "model": {"stiffness_n_per_m": 5e8}};
snake_case or lowerCamelCase; unknown fields raise ValueError) or that JSON as
a string. Field paths are dot-separated field names ("model.link2.length_m");
the documented aliases (stiffness, damping, viscosity, dl, db, r, m0, phi1)
stand for their paths, as on the server.

Thread safety: pure functions; the messages they return are new objects.
"""
from __future__ import annotations

import json
from typing import Any, Mapping, Union

from google.protobuf import json_format
from google.protobuf.message import Message

from swingplate.errors import excerpt
from swingplate.v1 import scenario_pb2

ScenarioLike = Union[scenario_pb2.Scenario, Mapping[str, Any], str]

# The aliases documented in service.proto (Axis.field).
ALIASES = {
    "stiffness": "model.stiffness_n_per_m",
    "damping": "model.damping_factor",
    "viscosity": "model.viscosity_n_s_per_m",
    "dl": "model.delta_l_m",
    "db": "model.delta_b_m",
    "r": "model.friction_radius_m",
    "m0": "model.friction_torque_nm",
    "phi1": "initial.equilibrium.phi1_deg",
}


def canonical_path(path_or_alias: str) -> str:
    return ALIASES.get(path_or_alias, path_or_alias)


def to_message(value: Any, message_type: type) -> Message:
    """A new `message_type` from a message of that type, a dict or a JSON string."""
    if isinstance(value, message_type):
        copy = message_type()
        copy.CopyFrom(value)
        return copy
    if isinstance(value, str):
        value = json.loads(value)
    if isinstance(value, Mapping):
        try:
            return json_format.ParseDict(dict(value), message_type())
        except json_format.ParseError as error:
            raise ValueError(f"not a valid {message_type.DESCRIPTOR.full_name}: {error}") from None
    raise TypeError(f"expected a {message_type.__name__}, a dict or a JSON string, not {type(value).__name__}")


def to_scenario(scenario: ScenarioLike, **values: float) -> scenario_pb2.Scenario:
    """A Scenario message; keyword values set fields by alias or path with
    "__" for dots (to_scenario(base, stiffness=4e8, model__link2__length_m=1.0))."""
    message = to_message(scenario, scenario_pb2.Scenario)
    for key, value in values.items():
        set_field(message, key.replace("__", "."), value)
    return message


def set_field(message: Message, path_or_alias: str, value: Any) -> None:
    """Sets a scalar field by path (creating parents; a oneof member selects it)."""
    path = canonical_path(path_or_alias)
    *parents, name = path.split(".")
    target = message
    for part in parents:
        if part not in target.DESCRIPTOR.fields_by_name:
            raise ValueError(f"{excerpt(path)}: {target.DESCRIPTOR.full_name} has no field {excerpt(part)}")
        target = getattr(target, part)
    field = target.DESCRIPTOR.fields_by_name.get(name)
    if field is None:
        raise ValueError(f"{excerpt(path)}: {target.DESCRIPTOR.full_name} has no field {excerpt(name)}")
    if field.type in (field.TYPE_UINT32, field.TYPE_UINT64, field.TYPE_INT32, field.TYPE_INT64):
        if float(value) != int(value):
            raise ValueError(f"{path}: must be a whole number, not {excerpt(value)}")
        value = int(value)
    elif field.type in (field.TYPE_DOUBLE, field.TYPE_FLOAT):
        value = float(value)
    setattr(target, name, value)


def get_field(message: Message, path: str) -> Any:
    """A field by path; in repeated messages that have a `channel` field the
    next part picks the entry: "members.N2.maximum_n", "forces.M1.max"."""
    value: Any = message
    parts = iter(path.split("."))
    for part in parts:
        if not isinstance(value, Message) or part not in value.DESCRIPTOR.fields_by_name:
            raise KeyError(f"{excerpt(path)}: no field {excerpt(part)}")
        field = value.DESCRIPTOR.fields_by_name[part]
        value = getattr(value, part)
        if field.label == field.LABEL_REPEATED and field.message_type is not None:
            key = next(parts, None)
            matches = [item for item in value if getattr(item, "channel", None) == key]
            if not matches:
                raise KeyError(f"{excerpt(path)}: no {part} entry for channel {excerpt(key)}")
            value = matches[0]
    return value


def summary_value(summary: Message, path: str) -> float:
    """A numeric Summary value by path: "delta_phi1_percent", "tau_s",
    "members.N2.maximum_n", "forces.N2.min", "stats.steps"."""
    return float(get_field(summary, path))


def to_dict(message: Message) -> dict:
    """The proto JSON mapping as a dict (field names as in the .proto)."""
    return json_format.MessageToDict(message, preserving_proto_field_name=True)
