"""Fixtures of the deployment tests: the repository, the parsed Dockerfile,
and the built binaries ($SWINGPLATE_SERVER, $SWINGPLATE_CLI, $SWINGPLATE_DASHBOARD, set by
tests/deploy/CMakeLists.txt); tests that need a binary are skipped, with the
reason, when it was not built."""
import os
from pathlib import Path

import pytest

from dockerfile_model import parse_stages

REPO = Path(os.environ.get("SWINGPLATE_SOURCE_DIR", Path(__file__).resolve().parents[2]))
DOCKER = REPO / "docker"


def built_binary(variable: str, name: str) -> str:
    path = os.environ.get(variable, "")
    if not path or not os.access(path, os.X_OK):
        pytest.skip(f"{name} is not built (${variable}={path!r}); build the target `{name}` to run this check")
    return path


@pytest.fixture(scope="session")
def stages():
    return {s.name or "runtime": s for s in parse_stages(DOCKER / "Dockerfile")}


@pytest.fixture(scope="session")
def build_stage(stages):
    return stages["build"]


@pytest.fixture(scope="session")
def runtime_stage():
    return parse_stages(DOCKER / "Dockerfile")[-1]


@pytest.fixture(scope="session")
def server_binary():
    return built_binary("SWINGPLATE_SERVER", "swingplate-server")


@pytest.fixture(scope="session")
def cli_binary():
    return built_binary("SWINGPLATE_CLI", "swingplate")


@pytest.fixture(scope="session")
def dashboard_binary():
    return built_binary("SWINGPLATE_DASHBOARD", "swingplate-dashboard")
