"""TLS: a server with a certificate (made here with openssl), reached by the
command line (--ca-cert, --tls-server-name) and by the Python client
(root_certificates, server_name); plain-text or unverified connections fail
with the unreachable exit code and a message that says why."""
import shutil
import subprocess

import pytest

import swingplate
from conftest import run_cli, start_server

NAME = "swingplate.test"


@pytest.fixture(scope="module")
def tls_server(tmp_path_factory):
    if not shutil.which("openssl"):
        pytest.skip("needs openssl")
    folder = tmp_path_factory.mktemp("tls")
    cert, key = folder / "cert.pem", folder / "key.pem"
    subprocess.run(["openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", str(key), "-out", str(cert),
                    "-days", "2", "-subj", f"/CN={NAME}", "-addext", f"subjectAltName=DNS:{NAME}"],
                   check=True, capture_output=True)
    server = start_server(folder, args=["--tls-cert", str(cert), "--tls-key", str(key)])
    yield server, cert
    server.close()


def test_cli_over_tls(tls_server, tmp_path):
    server, cert = tls_server
    tls = ["--ca-cert", cert, "--tls-server-name", NAME]
    assert run_cli(*tls, "health", target=server.target, check=0).stdout.strip() == "SERVING"
    out = run_cli(*tls, "sweep", "--axis", "dl=0,1e-4", "--stiffness", "5e8", "-q", target=server.target, check=0)
    assert len(out.stdout.splitlines()) == 3


def test_cli_refuses_unverified_or_plain_connections(tls_server):
    server, cert = tls_server
    plain = run_cli("--attempts", "1", "health", target=server.target, check=4)
    assert "cannot reach the server" in plain.stderr and "--tls" in plain.stderr
    wrong_name = run_cli("--attempts", "1", "--ca-cert", cert, "health", target=server.target, check=4)
    assert "not in peer certificate" in wrong_name.stderr
    missing = run_cli("--ca-cert", "/no/such.pem", "health", target=server.target, check=2)
    assert "cannot read the CA certificate file" in missing.stderr


def test_cli_names_a_tls_file_that_holds_no_pem(tls_server, tmp_path):
    server, cert = tls_server
    garbage = tmp_path / "garbage.pem"
    garbage.write_text("not a certificate\n")
    bad_ca = run_cli("--ca-cert", garbage, "health", target=server.target, check=2)
    assert f"the CA certificate file '{garbage}' holds no PEM CERTIFICATE" in bad_ca.stderr
    bad_key = run_cli("--ca-cert", cert, "--cert", cert, "--key", garbage, "health", target=server.target, check=2)
    assert f"the client key file '{garbage}' holds no PEM PRIVATE KEY" in bad_key.stderr


def test_python_client_over_tls(tls_server):
    server, cert = tls_server
    with swingplate.Client(server.target, root_certificates=cert.read_bytes(), server_name=NAME) as client:
        assert client.health() == "SERVING"
        assert client.evaluate({"preset": "paper_reproduction"}).summary.delta_phi1_percent == pytest.approx(21.92, abs=0.01)
    with swingplate.Client(server.target, max_attempts=1) as plain:
        with pytest.raises(swingplate.UnavailableError):
            plain.health()
