"""Bearer tokens from the command line (client/cpp/bearer_token.h) against a
real server with a token file: --token, --token-file and $SWINGPLATE_TOKEN
are sent as `authorization: Bearer ...`; none or an unknown one exits 6 with
a hint and without echoing the token; another principal's job is unknown to
the CLI of the first, the admin's CLI lists both."""
import os
import subprocess

from conftest import CLI
from server_fixtures import TOKENS, token_server  # noqa: F401 (fixture)

ALICE, BOB, ROOT = TOKENS["alice"], TOKENS["bob"], TOKENS["root"]


def run_with_env(server, *args, token_env=None, check=None):
    env = {k: v for k, v in os.environ.items() if k != "SWINGPLATE_TOKEN"}
    if token_env is not None:
        env["SWINGPLATE_TOKEN"] = token_env
    done = subprocess.run([CLI, "--target", server.target, "--attempts", "1", *args], capture_output=True,
                          text=True, timeout=120, env=env)
    if check is not None:
        assert done.returncode == check, f"{args}: exit {done.returncode}\n{done.stdout}\n{done.stderr}"
    return done


def test_token_from_flag_file_or_environment(token_server, tmp_path):
    token_file = tmp_path / "token"
    token_file.write_text(BOB + "\n")
    run_with_env(token_server, "--token", ALICE, "info", check=0)
    run_with_env(token_server, "--token-file", str(token_file), "info", check=0)
    run_with_env(token_server, "info", token_env=ROOT, check=0)
    # the flag wins over the environment
    run_with_env(token_server, "--token", ALICE, "info", token_env="wrong-token-0123456789", check=0)


def test_missing_or_unknown_token_is_refused_without_echo(token_server, tmp_path):
    missing = run_with_env(token_server, "info", check=6)
    assert "--token-file" in missing.stderr and "UNAUTHENTICATED" not in missing.stdout
    wrong = run_with_env(token_server, "--token", "guess-0123456789abcdef", "info", check=6)
    assert "unknown bearer token" in wrong.stderr
    assert "guess-0123456789abcdef" not in wrong.stderr + wrong.stdout
    bad = run_with_env(token_server, "--token", "has space", "info", check=2)
    assert "has space" not in bad.stderr
    empty = tmp_path / "empty"
    empty.write_text("\n")
    run_with_env(token_server, "--token-file", str(empty), "info", check=2)
    # health stays open for probes
    assert run_with_env(token_server, "health", check=0).stdout.strip() == "SERVING"


def test_jobs_of_one_principal_are_unknown_to_another(token_server):
    job_id = run_with_env(token_server, "--token", ALICE, "jobs", "submit", "--axis", "stiffness=1e8,2e8",
                          check=0).stdout.strip()
    run_with_env(token_server, "--token", ALICE, "jobs", "watch", job_id, check=0)
    unknown = run_with_env(token_server, "--token", BOB, "jobs", "status", job_id, check=6)
    assert "no job" in unknown.stderr
    run_with_env(token_server, "--token", BOB, "jobs", "cancel", job_id, check=6)
    run_with_env(token_server, "--token", BOB, "jobs", "results", job_id, check=6)
    assert job_id not in run_with_env(token_server, "--token", BOB, "jobs", "list", check=0).stdout
    assert job_id in run_with_env(token_server, "--token", ALICE, "jobs", "list", check=0).stdout
    assert job_id in run_with_env(token_server, "--token", ROOT, "jobs", "list", check=0).stdout
    assert "SUCCEEDED" in run_with_env(token_server, "--token", ALICE, "jobs", "status", job_id, check=0).stdout
