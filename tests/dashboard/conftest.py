"""Fixtures of the dashboard suites: a real swingplate-server (LocalServer, its
call log in server.log()) and a swingplate-dashboard gateway in front of it,
both on free loopback ports; the suites skip when the gateway is not built."""
import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(__file__))

import swingplate  # noqa: E402
from dashboard_support import DASHBOARD, GatewayProcess  # noqa: E402


def pytest_collection_modifyitems(config, items):
    if not DASHBOARD or not os.path.exists(DASHBOARD):
        skip = pytest.mark.skip(reason="swingplate-dashboard is not built ($SWINGPLATE_DASHBOARD)")
        for item in items:
            item.add_marker(skip)


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    s = swingplate.LocalServer(os.environ.get("SWINGPLATE_SERVER"),
                               db=str(tmp_path_factory.mktemp("server") / "jobs.db"),
                               args=["--log-level", "info"]).start()
    yield s
    s.close()


@pytest.fixture(scope="module")
def gateway(server):
    g = GatewayProcess(server.target)
    yield g
    assert g.stop() == 0, "SIGTERM stops the gateway cleanly"


@pytest.fixture(scope="module")
def client(server):
    with swingplate.Client(server.target) as c:
        yield c
