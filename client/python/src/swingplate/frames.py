"""pandas DataFrames of runs, sweeps and job results (pandas is optional).

A summary becomes one flat row whose column names are the field paths that
summary_value / Point.value take: "delta_phi1_percent", "initial.phi1_deg",
"stats.steps", "forces.M1.max", "members.N2.maximum_n"; "status" is the
RunStatus name. Every scalar field is a column, also when it holds its
default, so the columns do not depend on which fields a row happens to set;
the channel-keyed entries (forces, members) are the union over the rows (NaN
where a row has none, e.g. a point that failed before its statistics), and
repeated doubles (semicycle_end_times_s) are one column holding a tuple.

Thread safety: pure functions.
"""
from __future__ import annotations

import itertools
from typing import Any, Dict, Iterable, List, Mapping, Sequence

from google.protobuf.message import Message

_PANDAS_MISSING = ("to_dataframe() needs pandas, which is not installed: on Debian `apt-get install "
                   "python3-pandas` (in a venv made with --system-site-packages), else `pip install pandas`")


def pandas():
    """The pandas module, or ImportError saying how to install it."""
    try:
        import pandas as module
    except ImportError as error:
        raise ImportError(_PANDAS_MISSING) from error
    return module


def _scalar(field, value: Any) -> Any:
    if field.type == field.TYPE_ENUM:
        item = field.enum_type.values_by_number.get(value)
        return item.name if item is not None else value
    return value


def xarray():
    """The xarray module, or ImportError saying how to install it."""
    try:
        import xarray as module
    except ImportError as error:
        raise ImportError("to_xarray() needs xarray, which is not installed: on Debian `apt-get install "
                          "python3-xarray`, else `pip install xarray`") from error
    return module


def grid_dataset(df, axes: Sequence[str], attrs: Mapping[str, Any] = None):
    """An xarray.Dataset of a DataFrame whose rows are a full Cartesian grid
    of `axes` in sweep order (last axis fastest): one dimension per axis,
    its coordinate the axis values; every other scalar column a variable.
    ValueError when the rows are no such grid."""
    xr = xarray()
    if not axes:
        raise ValueError("a sweep over a list of scenarios has no grid (no axes)")
    coords = {a: list(dict.fromkeys(df[a].tolist())) for a in axes}
    shape = tuple(len(v) for v in coords.values())
    grid = list(itertools.product(*coords.values()))
    rows = [tuple(r) for r in df[list(axes)].itertuples(index=False)]
    if rows != grid:
        raise ValueError(f"the points are not a full Cartesian grid of {list(axes)} in sweep order "
                         f"(a zipped sweep or a point range): use to_dataframe()")
    variables = {}
    for column in df.columns:
        if column in axes or any(isinstance(v, tuple) for v in df[column]):
            continue
        variables[column] = (list(axes), df[column].to_numpy().reshape(shape))
    return xr.Dataset(variables, coords=coords, attrs=dict(attrs or {}))


def flatten(message: Message, prefix: str = "", row: Dict[str, Any] = None) -> Dict[str, Any]:
    """{field path: value} of every scalar of `message`, nested messages
    included; repeated messages with a `channel` field keyed by channel."""
    row = {} if row is None else row
    for field in message.DESCRIPTOR.fields:
        name = prefix + field.name
        value = getattr(message, field.name)
        if field.message_type is None:
            row[name] = tuple(value) if field.label == field.LABEL_REPEATED else _scalar(field, value)
        elif field.label != field.LABEL_REPEATED:
            flatten(value, name + ".", row)
        elif "channel" in field.message_type.fields_by_name:
            for item in value:
                entry = {k: v for k, v in flatten(item).items() if k != "channel"}
                for key, v in entry.items():
                    row[f"{name}.{item.channel}.{key}"] = v
        else:
            row[name] = tuple(value)
    return row


def union_columns(rows: Sequence[Mapping[str, Any]], first: Iterable[str] = ()) -> List[str]:
    """The columns of all rows in order of first appearance, `first` leading."""
    columns: Dict[str, None] = dict.fromkeys(first)
    for row in rows:
        columns.update(dict.fromkeys(row))
    return list(columns)


def frame(rows: Sequence[Mapping[str, Any]], columns: Sequence[str], index: Sequence[int] = None,
          index_name: str = "index", attrs: Mapping[str, Any] = None):
    """A DataFrame of `rows` with exactly `columns` (NaN where a row lacks one)."""
    pd = pandas()
    df = pd.DataFrame.from_records([{c: row.get(c, float("nan")) for c in columns} for row in rows],
                                   columns=list(columns))
    if index is not None:
        df.index = pd.Index(list(index), name=index_name)
    if attrs:
        df.attrs.update(attrs)
    return df


__all__ = ["flatten", "frame", "grid_dataset", "pandas", "union_columns", "xarray"]
