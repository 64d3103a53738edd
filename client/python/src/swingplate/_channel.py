"""Channels: a gRPC channel for any target ("host:port",
"ipv4:127.0.0.1:P1,127.0.0.1:P2", "dns:///name:port") with client-side
round-robin over every address the target resolves to, a retry policy for
UNAVAILABLE on the unary methods (all safe to repeat: SubmitJob is
idempotent on request_id), optional TLS, and no client-side message size
limit (the server enforces its own).

Thread safety: a grpc.Channel is thread-safe.
"""
from __future__ import annotations

import json
from typing import Optional, Sequence, Tuple

import grpc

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
        raise ValueError(f"load_balancing must be 'round_robin' or 'pick_first', not {load_balancing!r}")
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
