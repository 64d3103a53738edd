"""Fixtures: a real swingplate-server process on a free loopback port
(`LISTENING <port>` read from its stdout), torn down after the tests, and
clients connected to it. The binary comes from $SWINGPLATE_SERVER."""

import pytest

import swingplate
from server_fixtures import server, start_server  # noqa: F401 (fixture and helper for the tests)

PAPER = {"preset": "paper_reproduction"}
# docs/model.md item 3/4: c = 5e8, Dl = +0.1 mm, D = 0.1.
ITEM3 = {"preset": "paper_reproduction", "model": {"stiffness_n_per_m": 5e8, "delta_l_m": 1e-4, "damping_factor": 0.1}}


@pytest.fixture(scope="module")
def client(server):
    with swingplate.Client(server.target) as c:
        yield c


def without_timing(summary):
    """A Summary copy without the wall-clock field (everything else is deterministic)."""
    copy = type(summary)()
    copy.CopyFrom(summary)
    copy.stats.wall_seconds = 0
    return copy
