"""The image's runtime contract, run for real without a container engine:
the Dockerfile's ENTRYPOINT/CMD with its ENV (the binaries and scripts put on
PATH where the image puts them), its HEALTHCHECK command through /bin/sh, the
SIGTERM drain (NOT_SERVING first, then exit 0), the compose file's
Figure 4 client script against that server (the paper's values), and
authentication: the default 0.0.0.0 refused without a token file, the token
file of SWINGPLATE_TOKEN_FILE enforced.
"""
import csv
import io
import json
import os
import signal
import socket
import subprocess
from pathlib import Path

import pytest
import yaml

from conftest import DOCKER

# The compose project's client service that runs Figure 4.
FIGURE4_SERVICE = "figure4"


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def image_path(tmp_path_factory, server_binary, cli_binary, runtime_stage):
    """A folder with what the image has in /usr/local/bin, from the build tree and docker/."""
    bin_dir = tmp_path_factory.mktemp("usr-local-bin")
    sources = {"/usr/local/bin/swingplate-server": server_binary, "/usr/local/bin/swingplate": cli_binary}
    for c in runtime_stage.all("COPY"):
        if "from" not in c.flags:
            source, destination = c.words()
            sources[destination] = str(DOCKER.parent / source)
    for destination, source in sources.items():
        assert destination.startswith("/usr/local/bin/"), destination
        (bin_dir / Path(destination).name).symlink_to(source)
    return f"{bin_dir}:/usr/bin:/bin"


@pytest.fixture(scope="module")
def image_env(image_path, runtime_stage, tmp_path_factory):
    env = {"PATH": image_path, "HOME": "/nonexistent", **runtime_stage.env()}
    data = tmp_path_factory.mktemp("var-lib-swingplate")
    env.update({"SWINGPLATE_DB": str(data / "jobs.sqlite"), "SWINGPLATE_PORT": str(free_port()),
                "SWINGPLATE_LISTEN_HOST": "127.0.0.1",  # not every interface of this machine
                "SWINGPLATE_THREADS": "1", "SWINGPLATE_DRAIN_DELAY_S": "3"})
    return env


@pytest.fixture(scope="module")
def container(runtime_stage, image_env, tmp_path_factory):
    """The process `docker run IMAGE --max-sweep-points 5000` would start."""
    command = runtime_stage.one("ENTRYPOINT").exec_form() + runtime_stage.one("CMD").exec_form()
    log = tmp_path_factory.mktemp("log") / "server.log"
    with open(log, "wb") as stderr:
        process = subprocess.Popen(command + ["--max-sweep-points", "5000"], env=image_env,
                                   stdout=subprocess.PIPE, stderr=stderr,
                                   cwd=str(Path(image_env["SWINGPLATE_DB"]).parent))
    process.log = log
    try:
        line = process.stdout.readline().decode()
        assert line == f"LISTENING {image_env['SWINGPLATE_PORT']}\n", f"{line!r}; log: {log.read_text()}"
        yield process
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()


def healthcheck(runtime_stage, env):
    """Docker runs a shell-form HEALTHCHECK as /bin/sh -c '...'."""
    command = runtime_stage.one("HEALTHCHECK").rest
    return subprocess.run(["/bin/sh", "-c", command[len("CMD "):]], env=env, capture_output=True,
                          text=True, timeout=30).returncode


def cli(env, *args):
    return subprocess.run(["swingplate", "--target", f"127.0.0.1:{env['SWINGPLATE_PORT']}", *args],
                          env=env, capture_output=True, text=True, timeout=60)


def test_entrypoint_execs_the_server_with_the_image_settings(container, image_env, server_binary):
    # exec, not a child of sh: the server is the process that gets SIGTERM.
    assert os.path.realpath(f"/proc/{container.pid}/exe") == os.path.realpath(server_binary)
    info = cli(image_env, "info", "--json")
    assert info.returncode == 0, info.stderr
    assert int(json.loads(info.stdout)["limits"]["max_sweep_points"]) == 5000, "extra flags reach the server"
    listening = next(line for line in container.log.read_text().splitlines() if "msg=listening" in line)
    assert "threads=1" in listening and f"db={image_env['SWINGPLATE_DB']}" in listening, listening
    assert Path(image_env["SWINGPLATE_DB"]).exists()


def test_healthcheck_reports_healthy(container, runtime_stage, image_env):
    assert healthcheck(runtime_stage, image_env) == 0


def test_entrypoint_runs_other_commands_as_given(image_env, runtime_stage):
    entrypoint = runtime_stage.one("ENTRYPOINT").exec_form()
    done = subprocess.run(entrypoint + ["swingplate", "sweep", "--axis", "stiffness=1e8,2e8", "--dry-run"],
                          env=image_env, capture_output=True, text=True, timeout=30)
    assert done.returncode == 0 and "2 points" in done.stderr, done.stderr


def test_compose_figure4_client_reproduces_figure4(container, image_env):
    compose = yaml.safe_load((DOCKER / "compose.yaml").read_text())
    service = compose["services"][FIGURE4_SERVICE]
    env = {**image_env, **{k: str(v) for k, v in service["environment"].items()},
           "SWINGPLATE_TARGET": f"ipv4:127.0.0.1:{image_env['SWINGPLATE_PORT']}"}
    done = subprocess.run(service["command"], env=env, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    reader = csv.DictReader(io.StringIO(done.stdout))
    assert "delta_phi1_percent [%]" in reader.fieldnames  # CSV headers carry units (README)
    rows = [{k.split(" [")[0]: v for k, v in r.items()} for r in reader]
    points = int(env["FIGURE4_POINTS"])
    assert len(rows) == 5 * points
    curves = {n: [r for r in rows if r["curve"] == str(n)] for n in range(1, 6)}
    assert all(len(c) == points and all(r["status"] == "OK" for r in c) for c in curves.values())
    # docs/model.md item 2: curve 1 flat at 21.92 %, curves 2-5 rise with c,
    # curve 5 at c = 5e8 N/m: 51.4 %.
    assert all(abs(float(r["delta_phi1_percent"]) - 21.92) < 0.01 for r in curves[1])
    for n in range(2, 6):
        assert float(curves[n][-1]["delta_phi1_percent"]) > float(curves[n][0]["delta_phi1_percent"]) + 5
    (at_5e8,) = [r for r in curves[5] if float(r["model.stiffness_n_per_m"]) == 5e8]
    assert abs(float(at_5e8["delta_phi1_percent"]) - 51.4) < 0.1


def test_sigterm_drains_not_serving_first_then_exits_cleanly(container, image_env, runtime_stage):
    container.send_signal(signal.SIGTERM)
    # Within the drain delay the server still answers, as NOT_SERVING, so
    # probes and balancers move new work elsewhere.
    health = cli(image_env, "health")
    assert (health.returncode, health.stdout.strip()) == (1, "NOT_SERVING"), health
    assert healthcheck(runtime_stage, image_env) == 1
    assert container.wait(timeout=60) == 0, container.log.read_text()
    log = container.log.read_text()
    assert "msg=draining" in log and "msg=stopped" in log


def test_entrypoint_refuses_every_interface_without_authentication(image_env, runtime_stage):
    command = runtime_stage.one("ENTRYPOINT").exec_form() + runtime_stage.one("CMD").exec_form()
    env = {k: v for k, v in image_env.items() if k != "SWINGPLATE_LISTEN_HOST"}  # the image's 0.0.0.0
    done = subprocess.run(command, env=env, capture_output=True, text=True, timeout=60)
    assert done.returncode == 1, done.stderr
    assert "--allow-unauthenticated" in done.stderr and "--token-file" in done.stderr


def test_entrypoint_passes_the_token_file(image_env, runtime_stage, tmp_path):
    token = "entrypoint-token-0123456789"
    (tmp_path / "tokens").write_text(f"{token} tester\n")
    env = {**image_env, "SWINGPLATE_PORT": str(free_port()), "SWINGPLATE_DB": str(tmp_path / "jobs.sqlite"),
           "SWINGPLATE_TOKEN_FILE": str(tmp_path / "tokens")}
    command = runtime_stage.one("ENTRYPOINT").exec_form() + runtime_stage.one("CMD").exec_form()
    process = subprocess.Popen(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    try:
        assert process.stdout.readline().decode() == f"LISTENING {env['SWINGPLATE_PORT']}\n"
        refused = cli(env, "--attempts", "1", "info")
        assert refused.returncode == 6 and "--token-file" in refused.stderr, refused.stderr
        assert cli({**env, "SWINGPLATE_TOKEN": token}, "info").returncode == 0
        assert healthcheck(runtime_stage, env) == 0, "the HEALTHCHECK needs no token"
    finally:
        process.send_signal(signal.SIGTERM)
        process.wait(timeout=60)
