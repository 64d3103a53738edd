"""Channels: a gRPC channel for any target ("host:port",
"ipv4:127.0.0.1:P1,127.0.0.1:P2", "dns:///name:port") with client-side
round-robin over every address the target resolves to, a retry policy for
UNAVAILABLE on the unary methods (all safe to repeat: SubmitJob is
idempotent on request_id), optional TLS, no client-side message size
limit (the server enforces its own), and an optional bearer token sent with
every call as `authorization: Bearer TOKEN` metadata (docs/security.md):
plain metadata through an interceptor, not gRPC call credentials, which
gRPC refuses on insecure channels (a loopback server may be plaintext).

Thread safety: a grpc.Channel is thread-safe.
"""
from __future__ import annotations

import collections
import json
import os
from typing import Optional, Sequence, Tuple

import grpc

from swingplate.errors import excerpt

# Streams are resumed by the client itself (resume_from_sample, from_index).
_UNARY_METHODS = (
    ("swingplate.v1.SimulationService", "Evaluate"),
    ("swingplate.v1.SimulationService", "GetModelInfo"),
    ("swingplate.v1.JobService", "SubmitJob"),
    ("swingplate.v1.JobService", "GetJob"),
    ("swingplate.v1.JobService", "CancelJob"),
    ("swingplate.v1.JobService", "ListJobs"),
    ("swingplate.v1.JobService", "GetJobResults"),
    ("grpc.health.v1.Health", "Check"),
)


def service_config(load_balancing: str = "round_robin", max_attempts: int = 4) -> str:
    """The service config JSON: load balancing policy and retry policy."""
    config: dict = {"loadBalancingConfig": [{load_balancing: {}}]}
    attempts = max(1, min(5, int(max_attempts)))  # gRPC caps maxAttempts at 5
    if attempts > 1:
        config["methodConfig"] = [{
            "name": [{"service": s, "method": m} for s, m in _UNARY_METHODS],
            "retryPolicy": {
                "maxAttempts": attempts,
                "initialBackoff": "0.2s",
                "maxBackoff": "2s",
                "backoffMultiplier": 2,
                "retryableStatusCodes": ["UNAVAILABLE"],
            },
        }]
    return json.dumps(config)


TOKEN_ENVIRONMENT = "SWINGPLATE_TOKEN"
MAX_TOKEN_BYTES = 4096


def resolve_token(token: Optional[str] = None, token_file: Optional[str] = None) -> Optional[str]:
    """The bearer token to send: `token`, else the first line of
    `token_file`, else $SWINGPLATE_TOKEN, else None (as the CLI's --token,
    --token-file). Raises ValueError for a token that cannot be sent; the
    message never contains the token."""
    source = "token"
    if token:
        value = token
    elif token_file:
        source = f"token_file {token_file}"
        with open(token_file, encoding="utf-8") as f:
            value = f.readline()
        if not value.rstrip(" \r\n"):
            raise ValueError(f"{source}: the first line holds no token")
    else:
        source = f"${TOKEN_ENVIRONMENT}"
        value = os.environ.get(TOKEN_ENVIRONMENT, "")
    value = value.rstrip(" \r\n")
    if not value:
        return None
    if len(value) > MAX_TOKEN_BYTES or any(not ("\x21" <= c <= "\x7e") for c in value):
        raise ValueError(f"the token of {source}: only 1 to {MAX_TOKEN_BYTES} printable ASCII "
                         "characters without spaces are allowed")
    return value


class _CallDetails(collections.namedtuple(
        "_CallDetails", ("method", "timeout", "metadata", "credentials", "wait_for_ready", "compression")),
        grpc.ClientCallDetails):
    pass


class _BearerInterceptor(grpc.UnaryUnaryClientInterceptor, grpc.UnaryStreamClientInterceptor,
                         grpc.StreamUnaryClientInterceptor, grpc.StreamStreamClientInterceptor):
    """Adds `authorization: Bearer TOKEN` to every call's metadata."""

    def __init__(self, token: str):
        self._header = ("authorization", "Bearer " + token)

    def _details(self, details):
        metadata = list(details.metadata or ()) + [self._header]
        return _CallDetails(details.method, details.timeout, metadata, details.credentials,
                            getattr(details, "wait_for_ready", None), getattr(details, "compression", None))

    def intercept_unary_unary(self, continuation, details, request):
        return continuation(self._details(details), request)

    def intercept_unary_stream(self, continuation, details, request):
        return continuation(self._details(details), request)

    def intercept_stream_unary(self, continuation, details, requests):
        return continuation(self._details(details), requests)

    def intercept_stream_stream(self, continuation, details, requests):
        return continuation(self._details(details), requests)


def with_token(channel: grpc.Channel, token: Optional[str]) -> grpc.Channel:
    """`channel` sending `token` with every call (unchanged for None)."""
    return grpc.intercept_channel(channel, _BearerInterceptor(token)) if token else channel


def make_channel(
    target: str,
    *,
    tls: bool = False,
    root_certificates: Optional[bytes] = None,
    private_key: Optional[bytes] = None,
    certificate_chain: Optional[bytes] = None,
    server_name: Optional[str] = None,
    load_balancing: str = "round_robin",
    max_attempts: int = 4,
    options: Sequence[Tuple[str, object]] = (),
) -> grpc.Channel:
    if load_balancing not in ("round_robin", "pick_first"):
        raise ValueError(f"load_balancing must be 'round_robin' or 'pick_first', not {excerpt(load_balancing)}")
    opts = [
        ("grpc.service_config", service_config(load_balancing, max_attempts)),
        ("grpc.enable_retries", 1),
        ("grpc.max_receive_message_length", -1),
        ("grpc.max_send_message_length", -1),
    ]
    if server_name:
        opts.append(("grpc.ssl_target_name_override", server_name))
    opts.extend(options)
    if tls or root_certificates or certificate_chain:
        credentials = grpc.ssl_channel_credentials(
            root_certificates=root_certificates,
            private_key=private_key,
            certificate_chain=certificate_chain,
        )
        return grpc.secure_channel(target, credentials, options=opts)
    return grpc.insecure_channel(target, options=opts)
