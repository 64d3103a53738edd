"""LocalServer: starts a swingplate-server process on a free loopback port,
for tests, examples and notebooks. It runs `swingplate-server --listen
127.0.0.1:0 --db FILE` and reads `LISTENING <port>` from its stdout.

The binary is `binary`, else $SWINGPLATE_SERVER, else swingplate-server on
PATH, else build*/server/tools/server/swingplate-server under the current
directory or the repository this file was installed from, else the server of
the build the package was made by (swingplate/_build.py, written by CMake).

On Linux the server gets SIGTERM when the process (strictly: the thread)
that started it dies, so a killed test run leaves no servers behind; start it
from a thread that lives as long as you need the server. That is done with
util-linux's `setpriv --pdeathsig`, not with a Python preexec_fn: a preexec_fn
forces a real fork(), which runs gRPC's fork handlers in this process, and
with gRPC threads busy they abort it (grpc 1.51: "assertion failed:
state_ == FAILED" in thd.h, seen under load). Without one, subprocess starts
the child with vfork, which runs no fork handlers.

Thread safety: one LocalServer per thread; stop()/kill() are idempotent.
"""
from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import List, Optional, Sequence

_BINARY = "swingplate-server"


def _die_with_parent_prefix() -> List[str]:
    """A command prefix that has the server SIGTERMed when its parent dies,
    or [] where there is no setpriv (not Linux: the caller has to stop() it)."""
    if not sys.platform.startswith("linux"):
        return []
    setpriv = shutil.which("setpriv")
    return [setpriv, "--pdeathsig", "TERM", "--"] if setpriv else []


def find_server_binary(binary: Optional[str] = None) -> str:
    """The swingplate-server executable to start (the order is in the module docstring)."""
    candidates: List[Path] = []
    if binary:
        candidates.append(Path(binary))
    if os.environ.get("SWINGPLATE_SERVER"):
        candidates.append(Path(os.environ["SWINGPLATE_SERVER"]))
    on_path = shutil.which(_BINARY)
    if on_path:
        candidates.append(Path(on_path))
    for root in [Path.cwd(), *Path(__file__).resolve().parents]:
        candidates += sorted(root.glob(f"build*/server/tools/server/{_BINARY}"))
    try:  # the build this package came from (installed outside the repository)
        from swingplate._build import SERVER_BINARY
        candidates.append(Path(SERVER_BINARY))
    except ImportError:
        pass
    for c in candidates:
        if c.is_file() and os.access(c, os.X_OK):
            return str(c)
    raise FileNotFoundError(f"{_BINARY} not found: pass binary=, set SWINGPLATE_SERVER or put it on PATH")


class LocalServer:
    """A swingplate-server process on a free loopback port (see the module
    docstring): `with LocalServer() as server: Client(server.target)`.
    binary: the executable (found as find_server_binary does); db: the job
    database file (default: in a temporary directory); args: more server
    flags; env: its environment."""

    def __init__(self, binary: Optional[str] = None, *, db: Optional[str] = None, port: int = 0,
                 args: Sequence[str] = (), startup_timeout: float = 30.0, env: Optional[dict] = None):
        self.binary = find_server_binary(binary)
        self._tmp = None
        if db is None:
            self._tmp = tempfile.TemporaryDirectory(prefix="swingplate-server-")
            db = os.path.join(self._tmp.name, "jobs.db")
        self.db = db
        self.args = list(args)
        self.startup_timeout = startup_timeout
        self.env = env
        self.requested_port = port
        self.port: Optional[int] = None
        self.process: Optional[subprocess.Popen] = None
        self.log_path = os.path.join(tempfile.gettempdir(), f"swingplate-server-{os.getpid()}-{id(self)}.log")

    @property
    def target(self) -> str:
        """The address to give Client ("127.0.0.1:PORT")."""
        return f"127.0.0.1:{self.port}"

    def start(self) -> "LocalServer":
        """Starts the process (again, after stop/kill: same db and, once known, same port)."""
        port = self.port if self.port is not None else self.requested_port
        log = open(self.log_path, "ab")
        self.process = subprocess.Popen(
            [*_die_with_parent_prefix(), self.binary, "--listen", f"127.0.0.1:{port}", "--db", self.db,
             *self.args],
            stdout=subprocess.PIPE, stderr=log, env=self.env)
        log.close()
        found: List[int] = []
        ready = threading.Event()

        def read_stdout(stream) -> None:
            for line in stream:  # keep draining so the server never blocks on stdout
                text = line.decode(errors="replace").strip()
                if text.startswith("LISTENING ") and not found:
                    found.append(int(text.split()[1]))
                    ready.set()
            ready.set()

        threading.Thread(target=read_stdout, args=(self.process.stdout,), daemon=True).start()
        if not ready.wait(self.startup_timeout) or not found:
            self.kill()
            raise RuntimeError(f"{self.binary} did not print LISTENING within {self.startup_timeout} s; "
                               f"log: {self.log_path}\n{self.log()[-2000:]}")
        self.port = found[0]
        return self

    def log(self) -> str:
        """The server's stderr so far (its log), "" if unreadable."""
        try:
            return Path(self.log_path).read_text(errors="replace")
        except OSError:
            return ""

    def stop(self, timeout: float = 10.0) -> Optional[int]:
        """SIGTERM (graceful drain), then SIGKILL after `timeout`; returns the exit code."""
        if self.process is None or self.process.poll() is not None:
            return self.process.returncode if self.process else None
        self.process.send_signal(signal.SIGTERM)
        try:
            return self.process.wait(timeout)
        except subprocess.TimeoutExpired:
            return self.kill()

    def kill(self) -> Optional[int]:
        """SIGKILL (a crash)."""
        if self.process is None:
            return None
        if self.process.poll() is None:
            self.process.kill()
        return self.process.wait()

    def close(self) -> None:
        """Stops the server and removes its temporary directory and log."""
        self.stop()
        if self._tmp is not None:
            self._tmp.cleanup()
            self._tmp = None
        try:
            os.unlink(self.log_path)
        except OSError:
            pass

    def __enter__(self) -> "LocalServer":
        return self.start() if self.process is None else self

    def __exit__(self, *exc) -> None:
        self.close()

    def wait_exit(self, timeout: float) -> Optional[int]:
        """Waits up to `timeout` s for the process to end by itself; its exit code, or None."""
        deadline = time.monotonic() + timeout
        while self.process is not None and self.process.poll() is None and time.monotonic() < deadline:
            time.sleep(0.02)
        return self.process.poll() if self.process else None
