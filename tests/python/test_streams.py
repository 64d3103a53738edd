"""Streaming: batches as they arrive, resuming from a sample index (nothing
lost or repeated), and the client's automatic resume after the server dies
and comes back."""
import numpy as np

import swingplate
from conftest import ITEM3, PAPER, start_server


def test_stream_yields_contiguous_batches_equal_to_simulate(client):
    full = client.simulate(ITEM3)
    stream = client.stream(ITEM3, batch_size=128, max_batch_latency_s=3600)  # only full batches
    batches = list(stream)
    assert stream.header is not None and stream.channels == full.channels
    assert [b.first_sample for b in batches] == list(range(0, full.samples, 128))
    assert [b.sequence for b in batches] == list(range(len(batches)))
    assert all(b.count == 128 for b in batches[:-1]) and 0 < batches[-1].count <= 128
    joined = np.concatenate([b.data for b in batches], axis=1)
    np.testing.assert_array_equal(joined, full.matrix)
    np.testing.assert_array_equal(batches[3]["N2"], full.history["N2"][384:512])
    assert stream.summary.delta_phi1_percent == full.summary.delta_phi1_percent


def test_resume_from_sample_sends_exactly_the_rest(client):
    full = client.simulate(PAPER, channels=["t", "phi1", "N2"])
    stream = client.stream(PAPER, channels=["t", "phi1", "N2"], resume_from_sample=700, batch_size=100)
    batches = list(stream)
    assert batches[0].first_sample == 700
    tail = np.concatenate([b.data for b in batches], axis=1)
    np.testing.assert_array_equal(tail, full.matrix[:, 700:])
    assert stream.summary.tau_s == full.summary.tau_s


def test_broken_off_stream_continues_where_it_stopped(client):
    full = client.simulate(ITEM3, channels=["t", "N2"])
    first = client.stream(ITEM3, channels=["t", "N2"], batch_size=64)
    received = []
    for batch in first:
        received.append(batch.data)
        if len(received) == 3:
            break  # the client goes away (the call is cancelled)
    assert first.summary is None
    got = sum(r.shape[1] for r in received)  # 3 x 64 unless the flush interval sent one early
    second = client.stream(ITEM3, channels=["t", "N2"], batch_size=64, resume_from_sample=got)
    received += [b.data for b in second]
    np.testing.assert_array_equal(np.concatenate(received, axis=1), full.matrix)


def test_stream_survives_a_server_restart(tmp_path):
    """kill -9 the server mid-stream and start it again on the same port: the
    client reconnects and asks for the rest (resume_from_sample). 100 s without
    friction at full resolution is 100001 samples x 39 channels (31 MB), far
    more than the flow-control windows and socket buffers hold (a few MB each;
    with 20 s, 6 MB, a loaded machine once delivered the whole stream before
    the kill landed), so the kill does cut the stream."""
    server = start_server(tmp_path)
    try:
        scenario = {"preset": "paper_reproduction", "model": {"friction_radius_m": 0.0},
                    "stop": {"kind": "STOP_FINAL_TIME", "final_time_s": 100.0}}
        with swingplate.Client(server.target) as client:
            reference = client.simulate(scenario, batch_size=256)
            assert reference.samples == 100001
            stream = client.stream(scenario, batch_size=256)
            parts = []
            for batch in stream:
                parts.append(batch.data)
                if len(parts) == 1:
                    server.kill()
                    server.start()  # same port and database
            assert stream.resumes >= 1
            np.testing.assert_array_equal(np.concatenate(parts, axis=1), reference.matrix)
            assert stream.summary.stats.final_time_s == reference.summary.stats.final_time_s == 100.0
    finally:
        server.close()
