"""Scenarios as plain dicts or messages, and values by field path.

A scenario is a swingplate.v1.Scenario message, a dict in its proto JSON
mapping ({"preset": "paper_reproduction", "model": {"stiffness_n_per_m": 5e8}};
snake_case or lowerCamelCase; unknown fields raise ValueError) or that JSON as
a string. Field paths are dot-separated field names ("model.link2.length_m").
Aliases ("c", "stiffness", "D", ...) are the server's (ModelInfo.aliases, read
by Client.model): functions here take them as an `aliases` mapping, and the
Client passes its server's.

Thread safety: pure functions; the messages they return are new objects.
"""
from __future__ import annotations

import base64
import json
import math
from typing import Any, Mapping, Optional, Union

from google.protobuf import json_format
from google.protobuf.message import Message

from swingplate.errors import excerpt
from swingplate.v1 import scenario_pb2

ScenarioLike = Union[scenario_pb2.Scenario, Mapping[str, Any], str]

def canonical_path(path_or_alias: str, aliases: Optional[Mapping[str, str]] = None) -> str:
    """The field path of an alias under `aliases` (e.g. Client.model.aliases); a path is returned as is."""
    return (aliases or {}).get(path_or_alias, path_or_alias)


def _check_names(value: Any, descriptor, path: str) -> None:
    """Raises ValueError naming an unknown key of a dict for `descriptor`
    with its snake_case path and the snake_case field names (protobuf's own
    ParseError lists lowerCamelCase names)."""
    if not isinstance(value, Mapping):
        return
    for key, item in value.items():
        field = descriptor.fields_by_name.get(key) or descriptor.fields_by_camelcase_name.get(key)
        where = f"{path}.{key}" if path else str(key)
        if field is None:
            if descriptor.full_name.startswith("google.protobuf."):
                return  # well-known types have their own JSON forms
            names = ", ".join(descriptor.fields_by_name)
            raise ValueError(f"{excerpt(where)}: {descriptor.full_name} has no field {excerpt(key)} "
                             f"(fields: {names})")
        if field.message_type is None:
            continue
        where = f"{path}.{field.name}" if path else field.name
        if field.label == field.LABEL_REPEATED and isinstance(item, (list, tuple)):
            for i, element in enumerate(item):
                _check_names(element, field.message_type, f"{where}[{i}]")
        else:
            _check_names(item, field.message_type, where)


def to_message(value: Any, message_type: type) -> Message:
    """A new `message_type` from a message of that type, a dict or a JSON string."""
    if isinstance(value, message_type):
        copy = message_type()
        copy.CopyFrom(value)
        return copy
    if isinstance(value, str):
        value = json.loads(value)
    if isinstance(value, Mapping):
        _check_names(value, message_type.DESCRIPTOR, "")
        try:
            return json_format.ParseDict(dict(value), message_type())
        except json_format.ParseError as error:
            raise ValueError(f"not a valid {message_type.DESCRIPTOR.full_name}: {error}") from None
    raise TypeError(f"expected a {message_type.__name__}, a dict or a JSON string, not {type(value).__name__}")


def to_scenario(scenario: ScenarioLike, *, aliases: Optional[Mapping[str, str]] = None,
                **values: float) -> scenario_pb2.Scenario:
    """A Scenario message; keyword values set fields by path with "__" for
    dots (to_scenario(base, model__stiffness_n_per_m=4e8)), or by the
    server's aliases when given them (to_scenario(base, aliases=client.model.aliases,
    c=4e8); Client.scenario does that)."""
    message = to_message(scenario, scenario_pb2.Scenario)
    for key, value in values.items():
        set_field(message, key.replace("__", "."), value, aliases)
    return message


def set_field(message: Message, path_or_alias: str, value: Any,
              aliases: Optional[Mapping[str, str]] = None) -> None:
    """Sets a scalar field by path or alias (under `aliases`), creating
    parents; a oneof member selects it."""
    path = canonical_path(path_or_alias, aliases)
    *parents, name = path.split(".")
    target = message
    for part in parents:
        if part not in target.DESCRIPTOR.fields_by_name:
            raise ValueError(f"{excerpt(path)}: {target.DESCRIPTOR.full_name} has no field {excerpt(part)}")
        target = getattr(target, part)
    field = target.DESCRIPTOR.fields_by_name.get(name)
    if field is None:
        hint = "" if parents or aliases else " (an alias? Client.scenario knows the server's)"
        raise ValueError(f"{excerpt(path)}: {target.DESCRIPTOR.full_name} has no field {excerpt(name)}{hint}")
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


def _plain(field, value: Any) -> Any:
    if field.message_type is not None:
        return to_dict(value)
    if field.type == field.TYPE_ENUM:
        item = field.enum_type.values_by_number.get(value)
        return item.name if item is not None else value
    if field.type == field.TYPE_BYTES:
        return base64.b64encode(value).decode("ascii")
    return value


def to_dict(message: Message) -> dict:
    """The message as a dict with stable keys: every field under its .proto
    name, also when it holds its default (0, "", false, []); an unset
    message field is None; of a oneof only the member that is set appears.
    Numbers stay numbers (uint64 as int, not as the proto JSON's string),
    enums are their names and bytes are base64 text. ParseDict (and
    to_message) read it back."""
    result: dict = {}
    for field in message.DESCRIPTOR.fields:
        value = getattr(message, field.name)
        oneof = field.containing_oneof
        if oneof is not None and message.WhichOneof(oneof.name) != field.name:
            continue
        if field.label == field.LABEL_REPEATED:
            result[field.name] = [_plain(field, v) for v in value]
        elif field.message_type is not None and oneof is None and not message.HasField(field.name):
            result[field.name] = None
        else:
            result[field.name] = _plain(field, value)
    return result


def _finite(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return "NaN" if math.isnan(value) else ("Infinity" if value > 0 else "-Infinity")
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_finite(v) for v in value]
    return value


def to_json(message: Message, indent: Optional[int] = None) -> str:
    """to_dict as standard JSON text: non-finite doubles as the proto JSON
    strings "NaN", "Infinity", "-Infinity" (JSON has no such numbers)."""
    return json.dumps(_finite(to_dict(message)), indent=indent, allow_nan=False)
