"""Shared pytest helpers for the suites that run against a real
swingplate-server process (tests/client, tests/python): `start_server`
launches one on a free loopback port (the binary from $SWINGPLATE_SERVER, the
job database in the test's temporary folder), and the module-scoped `server`
fixture provides one for a whole test file and stops it afterwards;
`token_server` is one with a token file (docs/security.md) for the principals
of TOKENS: alice, bob and the admin root."""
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


TOKENS = {"alice": "alice-token-0123456789", "bob": "bob-token-0123456789", "root": "root-token-0123456789"}


@pytest.fixture(scope="module")
def token_server(tmp_path_factory):
    folder = tmp_path_factory.mktemp("auth")
    tokens = folder / "tokens"
    tokens.write_text("# test principals: TOKEN PRINCIPAL [admin]\n" + "".join(
        f"{token} {name}{' admin' if name == 'root' else ''}\n" for name, token in TOKENS.items()))
    s = start_server(folder, args=["--token-file", str(tokens)])
    yield s
    s.close()
