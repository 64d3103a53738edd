"""Shared pytest helpers for the suites that run against a real
swingplate-server process (tests/client, tests/python): `start_server`
launches one on a free loopback port (the binary from $SWINGPLATE_SERVER, the
job database in the test's temporary folder), and the module-scoped `server`
fixture provides one for a whole test file and stops it afterwards."""
import os

import pytest

import swingplate


def start_server(tmp_path, name="server", args=()):
    return swingplate.LocalServer(os.environ.get("SWINGPLATE_SERVER"), db=str(tmp_path / f"{name}.db"),
                                  args=args).start()


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    s = start_server(tmp_path_factory.mktemp("server"))
    yield s
    s.close()
