"""Every unary call of the Python client against the real server: health,
model info, simulate (summary and numpy history), evaluate (with
sensitivities), with scenarios as dicts and as messages."""
import math

import numpy as np
import pytest

import swingplate
from conftest import ITEM3, PAPER, without_timing


def test_health_is_serving(client):
    assert client.health() == "SERVING"


def test_info_lists_presets_channels_aliases_limits(client):
    info = client.info()
    assert {p.name for p in info.presets} == {"as_printed", "paper_reproduction"}
    names = [c.name for c in info.channels]
    assert names[:2] == ["t", "phi1"] and "N2" in names and "M6" in names
    units = {c.name: c.unit for c in info.channels}
    assert units["t"] == "s" and units["N2"] == "N"
    aliases = {a.alias: a.field for a in info.aliases}
    assert dict(client.model.aliases) == aliases and aliases["c"] == aliases["stiffness"] == "model.stiffness_n_per_m"
    assert info.limits.max_scenarios_per_evaluate > 0 and info.limits.max_sweep_points > 0
    stiffness = next(p for p in info.parameters if p.field == "model.stiffness_n_per_m")
    assert stiffness.unit == "N/m" and stiffness.default_value == 5e8


def test_simulate_reproduces_paper_item1(client):
    result = client.simulate(PAPER)
    s = result.summary
    assert s.status == swingplate.scenario_pb2.RUN_STATUS_OK
    assert abs(s.tau_last_step_s - 1.016) <= 1e-3 + 1e-12
    assert abs(s.phi1_tau_deg - 23.4249) < 0.002
    assert abs(s.delta_phi1_percent - 21.92) < 0.01


def test_simulate_history_is_numpy_by_channel(client):
    result = client.simulate(PAPER)
    info_channels = [c.name for c in client.info().channels]
    assert result.channels == info_channels
    assert set(result.history) == set(info_channels)
    n = result.samples
    assert n > 1000
    for name, column in result.history.items():
        assert isinstance(column, np.ndarray) and column.dtype == np.float64 and column.shape == (n,)
    assert result.matrix.shape == (len(info_channels), n)
    t = result.history["t"]
    assert t[0] == 0.0 and np.allclose(np.diff(t), 1e-3)
    assert result.history["phi1"][0] == pytest.approx(math.radians(-30.0), abs=1e-15)
    # The last sample is at the end of the semicycle: phi1 at its maximum, phi1_dot ~ 0.
    phi1_deg = np.degrees(result.history["phi1"])
    assert phi1_deg.max() == pytest.approx(result.summary.phi1_tau_deg, abs=2e-3)
    # N2 statistics of the summary are those of the streamed samples over (0, tau].
    n2 = result.history["N2"][1:]
    forces = {f.channel: f for f in result.summary.forces}
    assert n2.max() == pytest.approx(forces["N2"].max, rel=1e-12)
    assert result.units["N2"] == "N"


def test_simulate_selects_channels_and_decimates(client):
    full = client.simulate(PAPER)
    part = client.simulate(PAPER, channels=["t", "N2"], decimation=10)
    assert part.channels == ["t", "N2"] and part.header.decimation == 10
    assert np.allclose(np.diff(part.history["t"]), 0.01)
    # Every 10th sample of the full history, bit for bit.
    np.testing.assert_array_equal(part.history["N2"], full.history["N2"][::10][:part.samples])
    limited = client.simulate(PAPER, channels=["phi1"], max_samples=50)
    assert limited.samples <= 50 and limited.header.decimation > 1


def test_dict_and_message_scenarios_are_the_same(client):
    message = swingplate.to_scenario(ITEM3)
    assert message.model.delta_l_m == 1e-4
    a = client.evaluate(ITEM3).summary
    b = client.evaluate(message).summary
    c = client.evaluate('{"preset": "paper_reproduction", "model": {"stiffnessNPerM": 5e8, "deltaLM": 1e-4}}').summary
    assert without_timing(a) == without_timing(b) == without_timing(c)
    assert client.scenario(PAPER, dl=1e-4, stiffness=5e8).model.delta_l_m == 1e-4


def test_evaluate_matches_simulate(client):
    streamed = client.simulate(ITEM3, max_samples=10).summary
    evaluated = client.evaluate(ITEM3).summary
    assert without_timing(streamed) == without_timing(evaluated)
    # docs/model.md item 3 (D = 0.1): phi1(tau) = 14.5712 deg, max phi1dot = 1.2068 rad/s.
    assert evaluated.phi1_tau_deg == pytest.approx(14.5712, abs=0.002)
    assert evaluated.max_phi1_dot_rad_s == pytest.approx(1.2068, abs=1e-4)


def test_evaluate_list_keeps_order(client):
    scenarios = [client.scenario(ITEM3, damping=d) for d in (0.3, 0.2, 0.1, 0.01, 0.005)]
    results = client.evaluate(scenarios)
    assert [round(r.summary.phi1_tau_deg, 3) for r in results] == pytest.approx(
        [14.5702, 14.5705, 14.5712, 14.5666, 14.5513], abs=2e-3)
    # Split into several parallel calls: the same results in the same order.
    split = client.evaluate(scenarios, batch_size=2)
    assert [without_timing(r.summary) for r in split] == [without_timing(r.summary) for r in results]


def test_evaluate_sensitivity_matches_central_difference(client):
    step = 1e-3
    e = client.evaluate(ITEM3, sensitivity={"parameters": ["stiffness"], "outputs": ["delta_phi1_percent"],
                                            "relative_step": step})
    derivative = e.derivative("delta_phi1_percent", "model.stiffness_n_per_m")
    assert derivative == e.derivative("delta_phi1_percent", "stiffness")
    c = 5e8
    up, down = client.evaluate([client.scenario(ITEM3, stiffness=c * (1 + step)),
                                client.scenario(ITEM3, stiffness=c * (1 - step))])
    central = (up.summary.delta_phi1_percent - down.summary.delta_phi1_percent) / (2 * c * step)
    assert derivative > 0  # Dl = +0.1 mm: Delta phi1 grows with c (Figure 4, curve 5)
    assert derivative == pytest.approx(central, rel=1e-6)


def test_summary_value_paths(client):
    s = client.evaluate(ITEM3).summary
    assert swingplate.summary_value(s, "delta_phi1_percent") == s.delta_phi1_percent
    n2 = next(m for m in s.members if m.channel == "N2")
    assert swingplate.summary_value(s, "members.N2.maximum_n") == n2.maximum_n
    assert n2.maximum_n == pytest.approx(30184.20, abs=1.0)
    with pytest.raises(KeyError):
        swingplate.summary_value(s, "members.N9.maximum_n")
