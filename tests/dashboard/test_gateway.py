"""swingplate-dashboard's HTTP API over real sockets, in front of a real
swingplate-server: the Server-Sent Events framing, the decimation rule
(client/dashboard/decimator.h) against the server's full-resolution stream,
a slow browser (the gateway's memory stays bounded while the server is held
back by gRPC flow control), a closed connection cancelling the server's call,
bad requests answered 400 naming the field, the bearer token forwarded as
gRPC metadata, the stream cap, and job results as CSV."""
import concurrent.futures
import csv
import io
import json
import os
import time

import grpc
import pytest

import swingplate
from dashboard_support import (GatewayProcess, RawResponse, call_lines, parse_events, request,
                               stream_events, wait_for)

SEMICYCLE = {"preset": "paper_reproduction", "model": {"delta_l_m": 1e-4}}
# A run the server needs seconds for (1e6 steps), so it is still running when cancelled.
# Without friction the plate never sticks, so the run lasts its whole final time.
FRICTIONLESS_200_S = {"preset": "as_printed", "model": {"friction_radius_m": 0},
                      "stop": {"kind": "STOP_FINAL_TIME", "final_time_s": 200}}
LONG_RUN = {"preset": "as_printed", "model": {"friction_radius_m": 0}, "solver": {"step_s": 1e-4},
            "stop": {"kind": "STOP_FINAL_TIME", "final_time_s": 100}}


def test_sse_framing(gateway):
    status, headers, events, chunks = stream_events(
        gateway.port, "/api/simulate?points=50",
        {"scenario": SEMICYCLE, "history": {"channels": ["t", "phi1", "N2"]}, "include_events": True})
    assert status == 200
    assert headers["content-type"] == "text/event-stream"
    assert headers["cache-control"] == "no-store"
    # Every chunk holds whole events: a browser's reader never waits for the rest of one.
    for chunk in chunks:
        assert chunk.endswith(b"\n\n") and not chunk.startswith(b"\n"), chunk[:80]
        for block in chunk.decode().split("\n\n")[:-1]:
            lines = block.split("\n")
            assert any(line.startswith("event: ") for line in lines) and any(line.startswith("data: ") for line in lines)
    names = [name for name, _, _ in events]
    assert names[0] == "header" and names[-2:] == ["summary", "end"], names
    assert set(names) == {"header", "samples", "event", "summary", "end"}
    assert names.index("summary") > max(i for i, n in enumerate(names) if n == "samples")
    header = events[0][1]
    assert [c["name"] for c in header["header"]["channels"]] == ["t", "phi1", "N2"]
    assert header["max_points"] == 50
    assert events[-1][1] == {"code": "OK"}


def test_sse_parser_follows_the_rules():
    # The helper that checks the gateway is itself checked on the spec's cases.
    text = "id: 7\nevent: a\ndata: {\"x\":\ndata: 1}\n\n: comment\n\nevent: b\r\ndata:2\r\n\r\n"
    # (the last event id persists until another id line: the spec's "last event ID buffer")
    assert parse_events(text) == [("a", "{\"x\":\n1}", "7"), ("b", "2", "7")]


def expected_selection(total, max_points):
    """Indices the rule sends: multiples of the final stride k, plus the last sample."""
    k = 1
    while (total - 1) // k + 1 > max_points:
        k *= 2
    kept = list(range(0, total, k))
    if kept[-1] != total - 1:
        kept.append(total - 1)
    return k, kept


def page_view(events):
    """What the page holds after the stream: applies the stride announcements (run.js)."""
    index, columns = [], None
    for name, data, _ in events:
        if name != "samples":
            continue
        columns = columns or [[] for _ in data["columns"]]
        if data["stride_changed"]:
            keep = [i % data["stride"] == 0 for i in index]
            index = [i for i, k in zip(index, keep) if k]
            columns = [[v for v, k in zip(col, keep) if k] for col in columns]
        index += data["i"]
        for col, new in zip(columns, data["columns"]):
            col += new
    return index, columns


# batch_size 0: the whole semicycle in one server batch (doublings within it);
# 1 and 64: doublings across batches too.
@pytest.mark.parametrize("max_points,batch_size", [(7, 0), (100, 0), (1000, 0), (7, 1), (100, 64), (1000, 64)])
def test_decimation_keeps_exact_samples_by_the_stated_rule(gateway, client, max_points, batch_size):
    channels = ["t", "phi1", "N2"]
    full = client.simulate(SEMICYCLE, channels=channels)
    total = len(full.history["t"])
    status, _, events, _ = stream_events(gateway.port, f"/api/simulate?points={max_points}",
                                         {"scenario": SEMICYCLE, "history": {"channels": channels},
                                          "batch_size": batch_size})
    assert status == 200
    index, columns = page_view(events)
    k, kept = expected_selection(total, max_points)
    assert index == kept, (k, index[:10], kept[:10])
    assert len(index) <= max_points + 1
    assert events[-3][1]["stride"] == k  # the last samples event carries the final stride
    for name, col in zip(channels, columns):
        assert col == [float(full.history[name][i]) for i in kept], name  # bit-identical values
    # The chart ends where the run ended.
    assert index[-1] == total - 1


def test_points_zero_sends_every_sample(gateway, client):
    full = client.simulate(SEMICYCLE, channels=["t", "phi1"])
    _, _, events, _ = stream_events(gateway.port, "/api/simulate?points=0",
                                    {"scenario": SEMICYCLE, "history": {"channels": ["t", "phi1"]}})
    index, columns = page_view(events)
    assert index == list(range(len(full.history["t"])))
    assert columns[1] == [float(v) for v in full.history["phi1"]]


def test_a_slow_browser_holds_the_server_back_with_bounded_gateway_memory(server):
    gateway = GatewayProcess(server.target)
    try:
        # 200 s at full resolution, every channel: 200001 samples x 39 doubles, 62 MB on the
        # wire and ~150 MB of JSON: far more than the bound below.
        body = {"scenario": FRICTIONLESS_200_S, "history": {}}
        before = gateway.rss_kib()
        r = RawResponse(gateway.port, "POST", "/api/simulate?points=0", body)
        assert r.status == 200
        r.sock.setsockopt(__import__("socket").SOL_SOCKET, __import__("socket").SO_RCVBUF, 65536)
        chunks = r.chunks()
        received = len(next(chunks))
        peak, gauges = 0, []
        deadline = time.monotonic() + 3.0
        while time.monotonic() < deadline:  # a browser that reads 64 KiB every 0.1 s
            received += len(next(chunks))
            time.sleep(0.1)
            peak = max(peak, gateway.rss_kib())
            gauges.append(gateway.gauges())
        # Held back, not buffered: the server's call is still running (no call record yet) ...
        assert not [c for c in call_lines(server, "Simulate") if c.get("scenarios") == "1"
                    and float(c["duration_ms"]) > 2500], "the server finished: the gateway buffered the stream"
        # ... the gateway keeps at most its 4-message queue per stream ...
        assert max(g["queued_messages"] for g in gauges) <= 4
        # ... and its memory grew by far less than the stream (150 MB of JSON).
        print(f"gateway RSS {before} KiB before, {peak} KiB peak while stalled, queue {max(g['queued_messages'] for g in gauges)}")
        assert peak - before < 32 * 1024, (before, peak)
        # Nothing is lost once the browser reads again: every sample arrives, in order
        # (only the index lists are decoded: 150 MB of JSON would take a while).
        expected_next = None
        for chunk in chunks:
            if not chunk.startswith(b"event: samples"):
                continue
            index = json.loads(b"[" + chunk.split(b'"i":[', 1)[1].split(b"]", 1)[0] + b"]")
            if expected_next is None:
                expected_next = index[0]
            assert index == list(range(expected_next, expected_next + len(index)))
            expected_next += len(index)
        r.close()
        assert expected_next == 200001
    finally:
        gateway.stop()


def test_a_closed_connection_cancels_the_server_call_at_once(gateway, server):
    before = len(call_lines(server, "Simulate"))
    cancelled_before = gateway.gauges()["cancelled_calls"]
    r = RawResponse(gateway.port, "POST", "/api/simulate",
                    {"scenario": LONG_RUN, "history": {"channels": ["t", "phi1"], "decimation": 100}})
    assert r.status == 200
    first = next(r.chunks())
    assert first.startswith(b"event: header")
    closed = time.monotonic()
    r.close()
    records = wait_for(lambda: call_lines(server, "Simulate")[before:], 5, "the server's call record")
    seen = time.monotonic() - closed
    assert records[0]["status"] == "CANCELLED", records
    assert seen < 1.0, f"the server saw the cancel {seen:.2f} s after the browser left"
    assert gateway.gauges()["cancelled_calls"] == cancelled_before + 1
    wait_for(lambda: gateway.gauges()["active_calls"] == 0, 5, "the gateway to drop the call")


def error_of(status, body):
    return status, json.loads(body)["error"]


@pytest.mark.parametrize("path,body,headers,http,field", [
    ("/api/simulate", {"scenario": {"model": {"stiffness_n_per_m": -5}}}, None, 400,
     "scenario.model.stiffness_n_per_m"),
    ("/api/simulate", {"scenario": {"modl": {}}}, None, 400, "scenario.modl"),
    ("/api/simulate", b"{not json", None, 400, "body"),
    ("/api/simulate?points=many", {"scenario": {}}, None, 400, "points"),
    ("/api/simulate?points=99999999999", {"scenario": {}}, None, 400, "points"),
    ("/api/simulate", {"scenario": {}}, {"Authorization": "Basic abc"}, 400, "Authorization"),
    ("/api/simulate", {"scenario": {}}, {"Content-Type": "text/plain"}, 415, "Content-Type"),
    ("/api/simulate", {"scenario": {}}, {"Host": "evil.example:80"}, 403, "Host"),
    ("/api/simulate", {"scenario": {}}, {"Origin": "http://evil.example"}, 403, "Origin"),
    ("/api/sweep", {"sweep": {"axes": [{"field": "no_such_field", "list": {"values": [1]}}]}}, None, 400,
     "sweep.axes[0].field"),
    ("/api/jobs", {"label": "x"}, None, 400, "request_id"),
])
def test_bad_requests_are_answered_with_the_field_named(gateway, path, body, headers, http, field):
    status, _, text = request(gateway.port, "POST", path, body, headers)
    status, error = error_of(status, text)
    assert status == http, text
    fields = [v["field"] for v in error["field_violations"]]
    assert field in fields, text


def test_oversized_bodies_and_unknown_paths(gateway):
    status, _, _ = request(gateway.port, "POST", "/api/simulate", b"{" + b" " * (300 * 1024) + b"}")
    assert status == 413
    for path in ["/../../etc/passwd", "/api/jobs/..%2f..%2fetc/watch", "/app.js/../index.html", "/index.html"]:
        status, _, text = request(gateway.port, "GET", path)
        assert status == 404, (path, text[:200])
    status, _, text = request(gateway.port, "GET", "/api/jobs/job-0000000000000000")
    assert status == 404 and json.loads(text)["error"]["code"] == "NOT_FOUND"


def test_the_stream_cap_answers_503(server):
    gateway = GatewayProcess(server.target, ["--max-streams", "1"])
    try:
        r = RawResponse(gateway.port, "POST", "/api/simulate",
                        {"scenario": LONG_RUN, "history": {"channels": ["t"], "decimation": 100}})
        assert r.status == 200
        status, _, text = request(gateway.port, "POST", "/api/simulate", {"scenario": SEMICYCLE})
        assert status == 503 and json.loads(text)["error"]["field_violations"][0]["field"] == "streams"
        r.close()
        wait_for(lambda: gateway.gauges()["open_streams"] == 0, 5, "the slot to be released")
        status, _, _, _ = stream_events(gateway.port, "/api/simulate", {"scenario": SEMICYCLE,
                                                                         "history": {"channels": ["t"]}})
        assert status == 200
    finally:
        gateway.stop()


class MetadataRecorder:
    """A gRPC endpoint (not swingplate: the real server has no authentication yet)
    that records each GetModelInfo call's metadata and answers an empty ModelInfo."""

    def __init__(self):
        self.seen = []
        self.server = grpc.server(concurrent.futures.ThreadPoolExecutor(max_workers=2))
        handler = grpc.unary_unary_rpc_method_handler(self._info)
        self.server.add_generic_rpc_handlers(
            (grpc.method_handlers_generic_handler("swingplate.v1.SimulationService", {"GetModelInfo": handler}),))
        self.port = self.server.add_insecure_port("127.0.0.1:0")
        self.server.start()

    def _info(self, request, context):
        self.seen.append(dict(context.invocation_metadata()).get("authorization"))
        return b""


def test_bearer_tokens_are_forwarded_as_metadata(tmp_path):
    recorder = MetadataRecorder()
    token_file = tmp_path / "token"
    token_file.write_text("gateway-token-1\n")
    gateway = GatewayProcess(f"127.0.0.1:{recorder.port}", ["--token-file", str(token_file)])
    try:
        assert request(gateway.port, "GET", "/api/model-info")[0] == 200
        assert request(gateway.port, "GET", "/api/model-info", headers={"Authorization": "Bearer page-token-2"})[0] == 200
        assert recorder.seen == ["Bearer gateway-token-1", "Bearer page-token-2"]
    finally:
        gateway.stop()
        recorder.server.stop(0)


def test_tokens_reach_a_server_with_a_token_file(tmp_path):
    """docs/security.md: the gateway's own token and a page's token are the
    principals the server sees; no token is 401, another's job 404."""
    alice, bob = "alice-token-0123456789", "bob-token-0123456789"
    (tmp_path / "tokens").write_text(f"{alice} alice\n{bob} bob\n")
    (tmp_path / "gateway-token").write_text(alice + "\n")
    server = swingplate.LocalServer(os.environ.get("SWINGPLATE_SERVER"), db=str(tmp_path / "jobs.db"),
                                    args=["--token-file", str(tmp_path / "tokens")]).start()
    gateways = []
    try:
        anonymous = GatewayProcess(server.target)
        gateways.append(anonymous)
        as_alice = GatewayProcess(server.target, ["--token-file", str(tmp_path / "gateway-token")])
        gateways.append(as_alice)
        assert request(anonymous.port, "GET", "/api/model-info")[0] == 401
        assert request(anonymous.port, "GET", "/api/model-info", headers={"Authorization": f"Bearer {bob}"})[0] == 200
        status, _, text = request(as_alice.port, "POST", "/api/jobs", {"request_id": "dash-auth", "scenario": SEMICYCLE})
        assert status == 200, text
        job_id = json.loads(text)["job_id"]
        assert request(as_alice.port, "GET", f"/api/jobs/{job_id}")[0] == 200
        assert job_id in request(as_alice.port, "GET", "/api/jobs")[2]
        as_bob = {"Authorization": f"Bearer {bob}"}  # the page's token wins over the gateway's
        assert request(as_alice.port, "GET", f"/api/jobs/{job_id}", headers=as_bob)[0] == 404
        assert job_id not in request(as_alice.port, "GET", "/api/jobs", headers=as_bob)[2]
    finally:
        for g in gateways:
            g.stop()
        server.close()


def test_job_results_download_as_csv(gateway, client):
    spec = {"base": SEMICYCLE, "axes": [{"field": "stiffness", "list": {"values": [2e8, 5e8, 6e8]}},
                                        {"field": "db", "list": {"values": [0, 0.5]}}]}
    status, _, text = request(gateway.port, "POST", "/api/jobs",
                              {"request_id": "csv-test", "label": "csv", "sweep": spec})
    assert status == 200, text
    job = json.loads(text)
    wait_for(lambda: json.loads(request(gateway.port, "GET", f"/api/jobs/{job['job_id']}")[2])["state"]
             == "JOB_STATE_SUCCEEDED", 30, "the job")
    status, headers, text = request(gateway.port, "GET", f"/api/jobs/{job['job_id']}/results.csv")
    assert status == 200 and headers["content-type"].startswith("text/csv")
    rows = list(csv.DictReader(io.StringIO(text)))
    assert [int(r["index"]) for r in rows] == list(range(6))
    expected = client.sweep(spec)
    by_index = {int(p.index): p for p in expected}
    for row in rows:
        point = by_index[int(row["index"])]
        assert float(row["model.stiffness_n_per_m"]) == point.parameters["model.stiffness_n_per_m"]
        assert float(row["model.delta_b_m"]) == point.parameters["model.delta_b_m"]
        assert row["status"] == "RUN_STATUS_OK"
        assert float(row["delta_phi1_percent"]) == point.summary.delta_phi1_percent  # shortest round trip
    listed = json.loads(request(gateway.port, "GET", "/api/jobs")[2])
    assert job["job_id"] in [j["job_id"] for j in listed["jobs"]]


def test_the_target_is_balanced_over_every_replica_like_the_cli(server, tmp_path):
    import swingplate
    with swingplate.LocalServer(os.environ.get("SWINGPLATE_SERVER"), db=str(tmp_path / "second.db"),
                                args=["--log-level", "info"]) as second:
        gateway = GatewayProcess(f"ipv4:{server.target},{second.target}")
        try:
            before = [len(call_lines(s, "GetModelInfo")) for s in (server, second)]
            for _ in range(20):
                assert request(gateway.port, "GET", "/api/model-info")[0] == 200
            served = [len(call_lines(s, "GetModelInfo")) - b for s, b in zip((server, second), before)]
            assert sum(served) == 20 and min(served) >= 5, served  # round robin, not pick-first
        finally:
            gateway.stop()


def test_tls_to_the_server_as_the_cli(tmp_path):
    import shutil
    import subprocess
    import swingplate
    if not shutil.which("openssl"):
        pytest.skip("needs openssl")
    name = "swingplate.test"
    cert, key = tmp_path / "cert.pem", tmp_path / "key.pem"
    subprocess.run(["openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", str(key), "-out", str(cert),
                    "-days", "2", "-subj", f"/CN={name}", "-addext", f"subjectAltName=DNS:{name}"],
                   check=True, capture_output=True)
    with swingplate.LocalServer(os.environ.get("SWINGPLATE_SERVER"), db=str(tmp_path / "tls.db"),
                                args=["--tls-cert", str(cert), "--tls-key", str(key)]) as tls_server:
        verified = GatewayProcess(tls_server.target, ["--ca-cert", str(cert), "--tls-server-name", name])
        plain = GatewayProcess(tls_server.target, ["--attempts", "1"])
        try:
            status, _, events, _ = stream_events(verified.port, "/api/simulate",
                                                 {"scenario": SEMICYCLE, "history": {"channels": ["t"]}})
            assert status == 200 and events[-1][0] == "end"
            status, _, text = request(plain.port, "GET", "/api/model-info")
            assert status == 503 and json.loads(text)["error"]["code"] == "UNAVAILABLE"
        finally:
            verified.stop()
            plain.stop()
