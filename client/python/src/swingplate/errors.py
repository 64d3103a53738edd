"""Exceptions: every failed call raises a SwingplateError subclass chosen by
the gRPC status code, carrying the server's message and the details it sent
in the `grpc-status-details-bin` trailer (a google.rpc.Status):
google.rpc.BadRequest field violations (InvalidArgumentError.field_violations)
and google.rpc.QuotaFailure violations (ResourceExhaustedError.quota_violations).

Thread safety: exceptions are plain values.
"""
from __future__ import annotations

from typing import List, NamedTuple, Optional

import grpc

from swingplate._rpc import error_details_pb2, status_pb2

_DETAILS_KEY = "grpc-status-details-bin"
EXCERPT_BYTES = 64


def excerpt(text: object, max_bytes: int = EXCERPT_BYTES) -> str:
    """How caller-supplied text appears in an error message (as the server's
    Excerpt does): quoted, bytes outside printable ASCII as \\xNN, cut after
    max_bytes bytes with the cut marked ('"abc"... (1048576 bytes)')."""
    data = text if isinstance(text, bytes) else str(text).encode("utf-8", "surrogateescape")
    shown = "".join(chr(b) if 0x20 <= b < 0x7F and b not in (0x22, 0x5C) else
                    ("\\" + chr(b) if b in (0x22, 0x5C) else f"\\x{b:02x}") for b in data[:max_bytes])
    cut = f"... ({len(data)} bytes)" if len(data) > max_bytes else ""
    return f'"{shown}"{cut}'


class FieldViolation(NamedTuple):
    field: str        # request field path, e.g. "scenarios[0].model.stiffness_n_per_m"
    description: str  # the rule, e.g. "must be > 0"


class QuotaViolation(NamedTuple):
    subject: str      # the limit, e.g. "max_samples_per_call"
    description: str


class SwingplateError(Exception):
    """A call failed. `code` is the grpc.StatusCode, `message` the server's text."""

    def __init__(self, code: grpc.StatusCode, message: str, *,
                 field_violations: Optional[List[FieldViolation]] = None,
                 quota_violations: Optional[List[QuotaViolation]] = None,
                 method: str = ""):
        self.code = code
        self.message = message
        self.method = method
        self.field_violations: List[FieldViolation] = list(field_violations or [])
        self.quota_violations: List[QuotaViolation] = list(quota_violations or [])
        super().__init__(message)

    def __str__(self) -> str:
        name = self.code.name if isinstance(self.code, grpc.StatusCode) else str(self.code)
        text = f"{self.method + ': ' if self.method else ''}{name}: {self.message}"
        # The server's message already states its first problem: each is shown once.
        lines = [f"{v.field}: {v.description}" for v in self.field_violations]
        lines += [f"limit {v.subject}: {v.description}" for v in self.quota_violations]
        for line in lines:
            if line not in self.message and line.replace("limit ", "", 1) not in self.message:
                text += f"\n  {line}"
        return text


class InvalidArgumentError(SwingplateError, ValueError):
    """The server rejected the request (INVALID_ARGUMENT); see field_violations."""


class ResourceExhaustedError(SwingplateError):
    """A server limit was exceeded (RESOURCE_EXHAUSTED); see quota_violations."""


class UnavailableError(SwingplateError, ConnectionError):
    """The server cannot be reached, or went away (UNAVAILABLE)."""


class DeadlineExceededError(SwingplateError, TimeoutError):
    """No answer within the deadline."""


class NotFoundError(SwingplateError, LookupError):
    """An unknown job id (NOT_FOUND)."""


class UnauthenticatedError(SwingplateError, PermissionError):
    """No bearer token, or one the server does not know (UNAUTHENTICATED):
    pass token= / token_file= or set $SWINGPLATE_TOKEN (docs/security.md)."""


class CancelledError(SwingplateError):
    """The call was cancelled."""


class ProtocolError(SwingplateError):
    """The server's answer broke the API's contract (e.g. a gap in a stream)."""

    def __init__(self, message: str, method: str = ""):
        super().__init__(grpc.StatusCode.INTERNAL, message, method=method)


_BY_CODE = {
    grpc.StatusCode.INVALID_ARGUMENT: InvalidArgumentError,
    grpc.StatusCode.RESOURCE_EXHAUSTED: ResourceExhaustedError,
    grpc.StatusCode.UNAVAILABLE: UnavailableError,
    grpc.StatusCode.DEADLINE_EXCEEDED: DeadlineExceededError,
    grpc.StatusCode.NOT_FOUND: NotFoundError,
    grpc.StatusCode.CANCELLED: CancelledError,
    grpc.StatusCode.UNAUTHENTICATED: UnauthenticatedError,
}


def decode_details(trailing_metadata) -> tuple:
    """(field_violations, quota_violations) from a call's trailing metadata."""
    fields: List[FieldViolation] = []
    quotas: List[QuotaViolation] = []
    for key, value in trailing_metadata or ():
        if key != _DETAILS_KEY:
            continue
        status = status_pb2.Status.FromString(value)
        for any_message in status.details:
            type_name = any_message.type_url.rsplit("/", 1)[-1]
            if type_name == "google.rpc.BadRequest":
                bad = error_details_pb2.BadRequest.FromString(any_message.value)
                fields += [FieldViolation(v.field, v.description) for v in bad.field_violations]
            elif type_name == "google.rpc.QuotaFailure":
                quota = error_details_pb2.QuotaFailure.FromString(any_message.value)
                quotas += [QuotaViolation(v.subject, v.description) for v in quota.violations]
    return fields, quotas


def from_rpc_error(error: grpc.RpcError, method: str = "") -> SwingplateError:
    """The SwingplateError for a grpc.RpcError (a grpc.Call)."""
    code = error.code() if hasattr(error, "code") else grpc.StatusCode.UNKNOWN
    message = error.details() if hasattr(error, "details") else str(error)
    metadata = error.trailing_metadata() if hasattr(error, "trailing_metadata") else None
    fields, quotas = decode_details(metadata)
    cls = _BY_CODE.get(code, SwingplateError)
    return cls(code, message or "", field_violations=fields, quota_violations=quotas, method=method)
