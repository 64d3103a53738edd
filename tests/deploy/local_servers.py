"""Local stand-ins for server replicas, for the deployment tests and the
scale-out benchmark: N `swingplate-server` processes on loopback (port 0,
each with its own job database and its own log file), the client's
round-robin target listing them, and the servers' structured per-call log
lines (logfmt: `msg=call method=RunSweep scenarios=2 ... status=OK`), from
which the tests learn which replica did which part of a sweep.

Thread safety: none; use from one thread.
"""
from __future__ import annotations

import os
import re
import select
import signal
import subprocess
import time
from pathlib import Path
from typing import Dict, List, Optional, Sequence

_LOGFMT = re.compile(r'([A-Za-z_][\w.]*)=("(?:[^"\\]|\\.)*"|\S*)')


def parse_logfmt(line: str) -> Dict[str, str]:
    return {k: (v[1:-1] if v.startswith('"') else v) for k, v in _LOGFMT.findall(line)}


class Replica:
    """One swingplate-server process on 127.0.0.1:<free port>."""

    def __init__(self, binary: str, workdir: Path, name: str, threads: int = 1,
                 args: Sequence[str] = ()):
        self.binary, self.name = binary, name
        self.db = workdir / f"{name}.sqlite"
        self.log_path = workdir / f"{name}.log"
        self.threads, self.args = threads, list(args)
        self.process: Optional[subprocess.Popen] = None
        self.port = 0

    @property
    def address(self) -> str:
        return f"127.0.0.1:{self.port}"

    def start(self, timeout_s: float = 30.0) -> "Replica":
        with open(self.log_path, "ab") as log:
            self.process = subprocess.Popen(
                [self.binary, "--listen", "127.0.0.1:0", "--threads", str(self.threads),
                 "--db", str(self.db), "--log-level", "info", *self.args],
                stdout=subprocess.PIPE, stderr=log)
        deadline = time.monotonic() + timeout_s
        line = b""
        while not line.endswith(b"\n"):
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([self.process.stdout], [], [], left)[0]:
                self.kill()
                raise RuntimeError(f"{self.name}: no LISTENING line within {timeout_s} s")
            chunk = os.read(self.process.stdout.fileno(), 256)
            if not chunk:
                raise RuntimeError(f"{self.name} exited: {self.log_path.read_text()}")
            line += chunk
        words = line.decode().split()
        if len(words) != 2 or words[0] != "LISTENING":
            raise RuntimeError(f"{self.name}: unexpected first line {line!r}")
        self.port = int(words[1])
        return self

    def log_offset(self) -> int:
        return self.log_path.stat().st_size

    def records(self, since: int = 0) -> List[Dict[str, str]]:
        with open(self.log_path, "rb") as f:
            f.seek(since)
            text = f.read().decode(errors="replace")
        # A record is one fwrite; a last line without its newline is still being written.
        lines = text.split("\n")[:-1]
        return [parse_logfmt(line) for line in lines if line]

    def sweep_calls(self, since: int = 0) -> List[Dict[str, str]]:
        """The RunSweep calls this replica finished (any status) since `since`."""
        return [r for r in self.records(since) if r.get("msg") == "call" and r.get("method") == "RunSweep"]

    def ok_sweep_points(self, since: int = 0) -> int:
        return sum(int(r["scenarios"]) for r in self.sweep_calls(since) if r.get("status") == "OK")

    def peak_rss_kib(self) -> int:
        for line in Path(f"/proc/{self.process.pid}/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1])
        return 0

    def cpu_seconds(self) -> float:
        """User + system CPU time of the process so far."""
        fields = Path(f"/proc/{self.process.pid}/stat").read_text().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")

    def send(self, sig: int) -> None:
        if self.process and self.process.poll() is None:
            os.kill(self.process.pid, sig)

    def kill(self) -> None:
        self.send(signal.SIGKILL)
        if self.process:
            self.process.wait()

    def stop(self, timeout_s: float = 15.0) -> int:
        """SIGTERM (graceful drain); returns the exit code."""
        if not self.process:
            return 0
        self.send(signal.SIGCONT)  # a stopped process cannot act on SIGTERM
        self.send(signal.SIGTERM)
        try:
            return self.process.wait(timeout_s)
        except subprocess.TimeoutExpired:
            self.kill()
            raise


def round_robin_target(replicas: Sequence[Replica]) -> str:
    """The gRPC target listing every replica: ipv4:127.0.0.1:P1,127.0.0.1:P2,..."""
    return "ipv4:" + ",".join(r.address for r in replicas)


def start_replicas(binary: str, workdir: Path, count: int, threads: int = 1) -> List[Replica]:
    replicas: List[Replica] = []
    try:
        for i in range(count):
            replicas.append(Replica(binary, workdir, f"replica-{i + 1}", threads).start())
    except Exception:
        for r in replicas:
            r.kill()
        raise
    return replicas
