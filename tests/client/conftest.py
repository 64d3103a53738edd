"""Fixtures for the CLI tests: a real swingplate-server on a free loopback
port, and `cli(...)`, which runs the swingplate binary ($SWINGPLATE_CLI)
against it and returns the CompletedProcess (stdout, stderr, returncode)."""
import os
import subprocess

import pytest

import swingplate
from server_fixtures import server, start_server  # noqa: F401 (fixture and helper for the tests)

CLI = os.environ.get("SWINGPLATE_CLI", "swingplate")


def run_cli(*args, target=None, check=None, timeout=120):
    command = [CLI] + (["--target", target] if target else []) + [str(a) for a in args]
    done = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    if check is not None:
        assert done.returncode == check, f"{command}: exit {done.returncode}\n{done.stdout}\n{done.stderr}"
    return done


@pytest.fixture()
def cli(server):
    def run(*args, check=0, **kwargs):
        return run_cli(*args, target=server.target, check=check, **kwargs)
    return run
