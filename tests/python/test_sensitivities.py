"""Sensitivities that explain themselves (issue 11.6): each derivative has a
status, a message when a perturbed run fails (never a silent NaN) and the
step it used."""
import math

import swingplate
from conftest import ITEM3, PAPER

OK = swingplate.scenario_pb2.RUN_STATUS_OK
LOCKING = swingplate.scenario_pb2.RUN_STATUS_FRICTION_LOCKING


def test_a_derivative_reports_ok_and_its_step(client):
    e = client.evaluate(ITEM3, sensitivity={"parameters": ["c"], "outputs": ["delta_phi1_percent"],
                                            "relative_step": 1e-3})
    report = e.report("delta_phi1_percent", "stiffness")
    assert report.status == OK and report.message == ""
    assert report.step == 2 * 1e-3 * 5e8 and math.isfinite(report.derivative)
    assert report.derivative == e.derivative("delta_phi1_percent", "c")


def test_a_locking_perturbed_run_gives_a_status_and_a_message(client):
    locking = {"preset": "paper_reproduction", "model": {"friction_torque_nm": 1e7}}
    e = client.evaluate(locking, sensitivity={"parameters": ["stiffness", "dl"], "outputs": ["delta_phi1_percent"]})
    assert e.summary.status == LOCKING
    for parameter in ("stiffness", "dl"):
        report = e.report("delta_phi1_percent", parameter)
        status = swingplate.scenario_pb2.RunStatus.Name(report.status)
        assert math.isnan(report.derivative) and report.status != OK, report
        assert f"the run with {parameter} = " in report.message and f"ended {status}" in report.message
    assert e.report("delta_phi1_percent", "c").status == LOCKING
    as_dict = e.to_dict()["sensitivities"]
    assert "RUN_STATUS_OK" not in {s["status"] for s in as_dict} and all(s["message"] for s in as_dict)


def test_an_output_a_run_does_not_report_is_named(client):
    e = client.evaluate(PAPER, sensitivity={"parameters": ["c"], "outputs": ["members.N2.maximum_n"]})
    report = e.report("members.N2.maximum_n", "c")
    assert report.status == OK and math.isfinite(report.derivative)


def test_the_default_step_at_zero_is_relative_to_the_parameters_scale(client):
    scales = {p.field: p.typical_scale for p in client.info().parameters}
    assert scales["model.delta_l_m"] == 1e-4 and scales["model.stiffness_n_per_m"] == 5e8
    sensitivity = {"parameters": ["dl"], "outputs": ["delta_phi1_percent"]}
    default = client.evaluate(PAPER, sensitivity=sensitivity).report("delta_phi1_percent", "dl")
    assert default.status == OK and default.step == 2 * 1e-4 * scales["model.delta_l_m"]  # not 2e-4 m
    # A step 100 times larger (still far inside the design range) gives the same slope; the old
    # absolute 1e-4 m spanned the whole range (issue 11: 69675 instead of 1.87).
    wider = client.evaluate(PAPER, sensitivity=dict(sensitivity, relative_step=1e-2)).report("delta_phi1_percent", "dl")
    assert abs(default.derivative - wider.derivative) < 1e-3 * abs(wider.derivative)
    coarse = client.evaluate(PAPER, sensitivity=dict(sensitivity, relative_step=0.5)).report("delta_phi1_percent", "dl")
    assert abs(coarse.derivative) > 100 * abs(default.derivative)
