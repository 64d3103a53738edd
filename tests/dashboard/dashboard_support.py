"""Helpers for the dashboard suites: a swingplate-dashboard process in front of
a real swingplate-server, a raw HTTP/1.1 client that shows the chunked framing
of an event stream (http.client hides it), an SSE parser following the WHATWG
rules, and the gateway's memory (VmRSS) from /proc."""
import json
import os
import signal
import socket
import subprocess
import threading
import time
from pathlib import Path

DASHBOARD = os.environ.get("SWINGPLATE_DASHBOARD", "")


class GatewayProcess:
    """swingplate-dashboard on a free loopback port, stopped with SIGTERM."""

    def __init__(self, target, args=(), env=None):
        self.process = subprocess.Popen([DASHBOARD, "--listen", "127.0.0.1:0", "--target", target, *args],
                                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
        line = self.process.stdout.readline().decode()
        if not line.startswith("LISTENING "):
            self.process.kill()
            raise RuntimeError(f"swingplate-dashboard did not start: {line!r} "
                               f"{self.process.stderr.read().decode()[-2000:]}")
        self.port = int(line.split()[1])
        self.url = f"http://127.0.0.1:{self.port}"
        threading.Thread(target=self.process.stderr.read, daemon=True).start()

    def rss_kib(self):
        for line in Path(f"/proc/{self.process.pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
        raise RuntimeError("no VmRSS")

    def gauges(self):
        status, _, body = request(self.port, "GET", "/api/gateway")
        assert status == 200, body
        return json.loads(body)

    def stop(self):
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            try:
                self.process.wait(10)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        return self.process.returncode


class RawResponse:
    """One HTTP/1.1 request on its own socket; the response's chunks as sent."""

    def __init__(self, port, method, path, body=None, headers=None, timeout=30):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=timeout)
        data = json.dumps(body).encode() if isinstance(body, (dict, list)) else (body or b"")
        head = {"Host": f"127.0.0.1:{port}", "Connection": "close"}
        if method == "POST":
            head["Content-Type"] = "application/json"
        head.update(headers or {})
        head["Content-Length"] = str(len(data))
        text = f"{method} {path} HTTP/1.1\r\n" + "".join(f"{k}: {v}\r\n" for k, v in head.items()) + "\r\n"
        self.sock.sendall(text.encode() + data)
        self.buffer = b""
        status_line = self._line()
        self.status = int(status_line.split()[1])
        self.headers = {}
        while True:
            line = self._line()
            if not line:
                break
            key, _, value = line.partition(":")
            self.headers[key.strip().lower()] = value.strip()

    def _fill(self):
        more = self.sock.recv(65536)
        if not more:
            raise EOFError("connection closed")
        self.buffer += more

    def _line(self):
        while b"\r\n" not in self.buffer:
            self._fill()
        line, _, self.buffer = self.buffer.partition(b"\r\n")
        return line.decode("latin-1")

    def _exactly(self, n):
        while len(self.buffer) < n:
            self._fill()
        out, self.buffer = self.buffer[:n], self.buffer[n:]
        return out

    def chunks(self):
        """Yields each chunk's payload (chunked transfer coding), until the last chunk."""
        assert self.headers.get("transfer-encoding") == "chunked", self.headers
        while True:
            size = int(self._line().split(";")[0], 16)
            if size == 0:
                self._line()
                return
            payload = self._exactly(size)
            assert self._exactly(2) == b"\r\n"
            yield payload

    def body(self):
        if self.headers.get("transfer-encoding") == "chunked":
            return b"".join(self.chunks())
        return self._exactly(int(self.headers.get("content-length", "0")))

    def close(self):
        self.sock.close()


def request(port, method, path, body=None, headers=None):
    r = RawResponse(port, method, path, body, headers)
    try:
        return r.status, r.headers, r.body().decode()
    finally:
        r.close()


def parse_events(text):
    """Server-Sent Events per the WHATWG rules: [(event, data, id)]; a blank line ends an event."""
    events, data, name, event_id = [], [], "message", None
    for line in text.replace("\r\n", "\n").replace("\r", "\n").split("\n"):
        if line == "":
            if data:
                events.append((name, "\n".join(data), event_id))
            data, name = [], "message"
            continue
        if line.startswith(":"):
            continue
        field, _, value = line.partition(":")
        value = value[1:] if value.startswith(" ") else value
        if field == "event":
            name = value
        elif field == "data":
            data.append(value)
        elif field == "id":
            event_id = value
    return events


def stream_events(port, path, body, headers=None):
    """(status, headers, [(event, parsed data, id)], [chunk payloads]) of one event stream."""
    r = RawResponse(port, "POST" if body is not None else "GET", path, body, headers)
    try:
        if r.headers.get("transfer-encoding") != "chunked":
            return r.status, r.headers, r.body().decode(), []
        chunks = list(r.chunks())
    finally:
        r.close()
    events = [(n, json.loads(d), i) for n, d, i in parse_events(b"".join(chunks).decode())]
    return r.status, r.headers, events, chunks


def wait_for(predicate, timeout, what):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(0.02)
    raise AssertionError(f"timed out after {timeout} s waiting for {what}")


def call_lines(server, method):
    """The server's logfmt call records for `method` (server/service/call_log.h)."""
    out = []
    for line in server.log().splitlines():
        if "msg=call" in line and f"method={method} " in line:
            out.append(dict(kv.split("=", 1) for kv in line.split() if "=" in kv))
    return out
