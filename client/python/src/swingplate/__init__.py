"""swingplate: Python client of a swingplate simulation server (gRPC API
swingplate.v1; the swinging plate with hinge friction).

    import swingplate
    client = swingplate.Client("127.0.0.1:50051")
    result = client.simulate({"preset": "paper_reproduction"})
    result.summary.delta_phi1_percent, result.history["phi1"]

See Client for every call (Client.model: the server's aliases, units and
channels); swingplate.v1 holds the generated messages.
"""
from swingplate.client import DEFAULT_TARGET, Client, Evaluation
from swingplate.errors import (CancelledError, DeadlineExceededError, FieldViolation, InvalidArgumentError,
                               NotFoundError, ProtocolError, QuotaViolation, ResourceExhaustedError,
                               SwingplateError, UnauthenticatedError, UnavailableError)
from swingplate.history import Batch, SimulationResult
from swingplate.jobs import JobUpdate
from swingplate.local_server import LocalServer
from swingplate.model import ModelCatalog
from swingplate.scenarios import set_field, summary_value, to_dict, to_json, to_scenario
from swingplate.streaming import SimulationStream
from swingplate.sweeps import Point, SweepResult, linear, log
from swingplate.v1 import scenario_pb2, service_pb2

__version__ = "0.1.0"

__all__ = [
    "Client", "Evaluation", "DEFAULT_TARGET", "SwingplateError", "InvalidArgumentError",
    "ResourceExhaustedError", "UnavailableError", "DeadlineExceededError", "NotFoundError", "CancelledError",
    "UnauthenticatedError",
    "ProtocolError", "FieldViolation", "QuotaViolation", "Batch", "SimulationResult", "SimulationStream",
    "JobUpdate", "LocalServer", "ModelCatalog", "set_field", "summary_value", "to_dict", "to_json", "to_scenario",
    "Point",
    "SweepResult", "linear", "log", "scenario_pb2", "service_pb2",
]
