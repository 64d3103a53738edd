"""Sweeps: axes (lists, linear and log spacing), Cartesian and zip order,
explicit scenario lists, chunking into concurrent calls (same results as one
call), per-point histories, progress."""
import itertools
from fractions import Fraction

import numpy as np
import pytest

import swingplate
from swingplate.sweeps import build_spec, count_points, split_sweep
from conftest import ITEM3, PAPER, without_timing

STIFFNESS = swingplate.linear(5e7, 6.5e8, 4)
DL = [-1e-4, 0.0, 1e-4]


def test_cartesian_sweep_points_parameters_and_order(client):
    result = client.sweep(base=PAPER, axes={"stiffness": STIFFNESS, "dl": DL})
    assert len(result) == 12 and [p.index for p in result] == list(range(12))
    assert result.fields == ["model.stiffness_n_per_m", "model.delta_l_m"]
    expected = list(itertools.product([5e7, 2.5e8, 4.5e8, 6.5e8], DL))  # last axis fastest
    got = list(zip(result.parameter("stiffness"), result.parameter("model.delta_l_m")))
    assert got == pytest.approx(expected, rel=1e-15)
    # Each point is the scenario it names: compare with Evaluate of the same scenarios.
    scenarios = [client.scenario(PAPER, stiffness=c, dl=dl) for c, dl in got]
    evaluated = client.evaluate(scenarios)
    assert [without_timing(p.summary) for p in result] == [without_timing(e.summary) for e in evaluated]
    # Figure 4: Dl = 0 flat near 21.92 %, Dl = +0.1 mm rising with c.
    flat = result.column("delta_phi1_percent")[1::3]
    rising = result.column("delta_phi1_percent")[2::3]
    assert np.all(np.abs(flat - 21.92) < 0.01) and np.all(np.diff(rising) > 1.0)


def test_chunked_sweep_equals_single_call(client):
    spec = build_spec(base=PAPER, axes=[("stiffness", STIFFNESS), ("dl", DL), ("db", [0.0, 0.5])])
    assert count_points(spec) == 24
    one = client.sweep(spec, chunk_size=1000, parallel=1)
    many = client.sweep(spec, chunk_size=5, parallel=3)
    singles = client.sweep(spec, chunk_size=1, parallel=4)
    for other in (many, singles):
        assert [p.parameters for p in other] == [p.parameters for p in one]
        assert [without_timing(p.summary) for p in other] == [without_timing(p.summary) for p in one]


def test_split_sweep_covers_every_index_once():
    spec = build_spec(base=PAPER, axes={"stiffness": swingplate.linear(1e8, 5e8, 5), "dl": DL, "r": [0.025, 0.05]})
    for size in (1, 2, 5, 6, 7, 29, 30, 31):
        chunks = split_sweep(spec, size)
        covered = [i for c in chunks for i in range(c.first_index, c.first_index + c.count)]
        assert covered == list(range(30)) and all(1 <= c.count <= size for c in chunks)


def test_zip_and_log_spacing(client):
    axes = {"stiffness": swingplate.log(1e8, 8e8, 4), "damping": [0.3, 0.2, 0.1, 0.05]}
    chunked = client.sweep(base=ITEM3, axes=axes, zip=True, chunk_size=1)
    assert len(chunked) == 4
    assert chunked.parameter("stiffness") == pytest.approx([1e8, 2e8, 4e8, 8e8], rel=1e-14)
    assert list(chunked.parameter("damping")) == [0.3, 0.2, 0.1, 0.05]
    # Chunks send the spacing's values as lists, computed as the server does: bit for bit the same.
    whole = client.sweep(base=ITEM3, axes=axes, zip=True, chunk_size=100)
    assert list(whole.parameter("stiffness")) == list(chunked.parameter("stiffness"))
    linear = {"stiffness": swingplate.linear(5e7, 6.5e8, 20)}  # 1.447e8: rounded once, as the server does
    assert (list(client.sweep(base=PAPER, axes=linear, chunk_size=100).parameter("stiffness"))
            == list(client.sweep(base=PAPER, axes=linear, chunk_size=3).parameter("stiffness")))


def test_explicit_scenarios(client):
    scenarios = [client.scenario(ITEM3, damping=d) for d in (0.3, 0.2, 0.1, 0.01, 0.005)]
    result = client.sweep(scenarios=scenarios, chunk_size=2)
    assert result.column("phi1_tau_deg") == pytest.approx([14.5702, 14.5705, 14.5712, 14.5666, 14.5513], abs=2e-3)
    assert result.fields == []


def test_points_carry_histories(client):
    result = client.sweep(base=ITEM3, axes={"dl": DL}, history={"channels": ["t", "N2"], "max_samples": 60})
    reference = client.simulate(client.scenario(ITEM3, dl=1e-4), channels=["t", "N2"], max_samples=60)
    last = result[2].history
    assert set(last) == {"t", "N2"} and len(last["t"]) <= 60
    np.testing.assert_array_equal(last["N2"], reference.history["N2"])


def test_progress_callback_counts_to_the_total(client):
    counts = []
    client.sweep(base=PAPER, axes={"stiffness": swingplate.linear(5e7, 6.5e8, 9)}, chunk_size=2,
                 progress=lambda done, total: counts.append((done, total)))
    assert counts[-1] == (9, 9) and [d for d, _ in counts] == list(range(1, 10))


def test_progress_bar_with_tqdm(client, capsys):
    result = client.sweep(base=PAPER, axes={"stiffness": [1e8, 2e8]}, progress=True)
    assert len(result) == 2
    assert "2/2" in capsys.readouterr().err


def exact_linear(start, stop, count):
    """The documented rule (service.proto, Spacing): point j of linear(start,
    stop, count) is the double nearest to the exact rational start + j (stop -
    start) / (count - 1) (ties to even), computed here with fractions."""
    a, b = Fraction(start), Fraction(stop)
    return [float(a + j * (b - a) / (count - 1)) for j in range(count)]


def test_linear_spacing_is_the_correctly_rounded_exact_value(client):
    # linear(0.01, 0.2, 100): 28 of its values differ between one rounding of
    # the fused f * (stop - start) + start and two (issue 11); the rule is neither.
    base = {"preset": "paper_reproduction", "stop": {"kind": "STOP_FINAL_TIME", "final_time_s": 0.002}}
    axes = {"damping": swingplate.linear(0.01, 0.2, 300), "stiffness": swingplate.linear(5e7, 6.5e8, 300),
            "dl": swingplate.linear(-1e-4, 1e-4, 300)}
    whole = client.sweep(base=base, axes=axes, zip=True, chunk_size=1000, parallel=1)
    chunked = client.sweep(base=base, axes=axes, zip=True, chunk_size=7, parallel=3)
    for field, spacing in axes.items():
        expected = exact_linear(spacing.start, spacing.stop, spacing.count)
        assert list(whole.parameter(field)) == expected, field
        assert list(chunked.parameter(field)) == expected, field
    small = client.sweep(base=base, axes={"damping": swingplate.linear(0.01, 0.2, 100)}, chunk_size=1000)
    assert list(small.parameter("damping")) == exact_linear(0.01, 0.2, 100)
