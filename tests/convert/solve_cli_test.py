"""swingplate-solve end to end: the real binary on small scenarios.

usage: solve_cli_test.py SOLVE_BINARY MODE WORK_DIR
MODE: summary | flags_override | history | invalid | run_status | friction_rest
Exits non-zero (with the failed check on stderr) when a check fails.
"""
import csv
import json
import math
import os
import subprocess
import sys


def run(binary, *args):
    return subprocess.run([binary, *args], capture_output=True, text=True, timeout=50)


def check(condition, what):
    if not condition:
        sys.exit("FAILED: " + what)


def write(path, text):
    with open(path, "w") as f:
        f.write(text)
    return path


def test_summary(binary, work):
    # Paper item 1 (docs/model.md): D = 0.1, r = 0.025, Dl = Db = 0 gives
    # Delta phi1 = 21.92 % and tau = 1.016 s for every stiffness.
    scenario = write(os.path.join(work, "small.json"),
                     '{"label": "cli", "model": {"stiffness_n_per_m": 1e8}}')
    r = run(binary, "--scenario", scenario)
    check(r.returncode == 0, f"exit code {r.returncode}, stderr {r.stderr}")
    summary = json.loads(r.stdout)
    check(summary["status"] == "RUN_STATUS_OK", f"status {summary['status']}")
    check(summary["label"] == "cli", "label echoed")
    check(summary["semicycle_complete"] is True, "semicycle complete")
    check(abs(summary["delta_phi1_percent"] - 21.92) < 0.01, f"delta_phi1 {summary['delta_phi1_percent']}")
    check(abs(summary["tau_last_step_s"] - 1.016) <= 0.0015, f"tau {summary['tau_last_step_s']}")
    check(abs(summary["initial"]["phi1_deg"] + 30.0) < 1e-12, "phi1(0) in degrees")
    check([f["channel"] for f in summary["forces"]][:3] == ["N1", "N2", "N3"], "force channels")
    check(int(summary["stats"]["steps"]) > 900, "steps counted")
    # --compact prints the same document on one line.
    c = run(binary, "--scenario", scenario, "--compact")
    check(c.returncode == 0 and c.stdout.count("\n") == 1, "compact output is one line")
    check(json.loads(c.stdout)["delta_phi1_percent"] == summary["delta_phi1_percent"], "same run, same result")


def test_flags_override(binary, work):
    scenario = write(os.path.join(work, "base.json"),
                     '{"preset": "paper_reproduction", "model": {"stiffness_n_per_m": 1e8, "damping_factor": 0.2}}')
    r = run(binary, "--scenario", scenario, "--stiffness", "3e8", "--viscosity", "5e4", "--dl", "1e-4",
            "--set", "model.link3.mass_kg=6", "--set", "phi1=-25", "--method", "newton",
            "--integrator", "dp45", "--step", "5e-4", "--stop", "semicycles:2", "--print-resolved", "--compact")
    check(r.returncode == 0, f"exit code {r.returncode}, stderr {r.stderr}")
    resolved = json.loads(r.stdout)
    model = resolved["model"]
    check(resolved["preset"] == "paper_reproduction", "preset kept")
    check(model["link1"]["stiffness_n_per_m"] == 3e8, "flag overrides the file's stiffness")
    check(model["link2"]["viscosity_n_s_per_m"] == 5e4, "--viscosity replaces the file's damping factor")
    check(math.isclose(model["link2"]["length_m"], 1.0001, rel_tol=0, abs_tol=1e-15), "Dl applied to link 2")
    check(model["link3"]["mass_kg"] == 6, "--set path=value")
    check(abs(model["link1"]["inertia_kg_m2"] - 0.714) < 1e-9, "paper_reproduction inertia")
    eq = resolved["initial"]["equilibrium"]
    check(eq["phi1_deg"] == -25 and eq["l1_offset_m"] == -1e-4, f"initial {eq}")
    solver = resolved["solver"]
    check(solver["friction_method"] == "FRICTION_METHOD_NEWTON", "method")
    check(solver["integrator"] == "INTEGRATOR_DORMAND_PRINCE_45", "integrator")
    check(solver["step_s"] == 5e-4, "step")
    check(resolved["stop"]["kind"] == "STOP_SEMICYCLES" and resolved["stop"]["semicycles"] == 2, "stop")
    # The resolved scenario is itself a valid input that resolves to the same.
    again_file = write(os.path.join(work, "resolved.json"), r.stdout)
    again = run(binary, "--scenario", again_file, "--print-resolved", "--compact")
    check(again.returncode == 0 and json.loads(again.stdout) == resolved, "resolved scenario is a fixed point")


def test_history(binary, work):
    csv_path = os.path.join(work, "history.csv")
    r = run(binary, "--stiffness", "1e8", "--history", csv_path, "--channels", "t,phi1,N2", "--every", "10",
            "--compact")
    check(r.returncode == 0, f"exit code {r.returncode}, stderr {r.stderr}")
    steps = int(json.loads(r.stdout)["stats"]["steps"])
    with open(csv_path) as f:
        rows = list(csv.reader(f))
    check(rows[0] == ["t [s]", "phi1 [rad]", "N2 [N]"], f"header {rows[0]}")
    data = [[float(v) for v in row] for row in rows[1:]]
    check(len(data) == steps // 10 + 1, f"{len(data)} rows for {steps} steps, every 10th of samples 0..steps")
    check(data[0][0] == 0.0 and abs(data[0][1] + math.pi / 6) < 1e-15, f"first row {data[0]}")
    check(all(abs(b[0] - a[0] - 0.01) < 1e-12 for a, b in zip(data, data[1:])), "t advances by 10 h")
    check(all(n > 0 for _, _, n in data), "member force N2 is a tension")
    # Full precision: 17 significant digits, so the text round-trips.
    check(any(len(v.replace("-", "").replace(".", "").split("e")[0]) >= 16 for v in rows[2]), f"precision {rows[2]}")
    # Without --channels every channel is written.
    all_path = os.path.join(work, "all.csv")
    r = run(binary, "--stop", "time:0.01", "--history", all_path)
    check(r.returncode == 0, f"exit code {r.returncode}, stderr {r.stderr}")
    with open(all_path) as f:
        rows = list(csv.reader(f))
    check(len(rows[0]) == 39 and rows[0][0] == "t [s]" and rows[0][-1] == "friction_iterations [1]",
          f"all channels {rows[0]}")
    check(len(rows) == 1 + 11, f"{len(rows) - 1} samples for t = 0..0.01 at h = 1e-3")
    bad = run(binary, "--history", all_path, "--channels", "t,N9")
    check(bad.returncode == 2 and "N9" in bad.stderr, f"unknown channel: {bad.returncode} {bad.stderr}")


def test_invalid(binary, work):
    cases = [
        ('{"model": {"link2": {"length_m": 0}}}', [], "model.link2.length_m"),
        ('{"model": {"bogus": 1}}', [], "model.bogus"),
        ('{"preset": "as_published"}', [], "preset"),
        ("{}", ["--set", "solver.step_s=0"], "solver.step_s"),
        ("{}", ["--set", "model.nothing=1"], "model.nothing"),
        ("{}", ["--stop", "semicycles:0"], "stop.semicycles"),
        ("{}", ["--stop", "sometime"], "--stop"),
        ("{}", ["--damping", "0.1", "--viscosity", "1e5"], "excludes"),
        ("{}", ["--method", "gauss"], "--method"),
    ]
    for i, (text, args, field) in enumerate(cases):
        path = write(os.path.join(work, f"invalid{i}.json"), text)
        r = run(binary, "--scenario", path, *args)
        check(r.returncode == 2, f"{text} {args}: exit code {r.returncode}")
        check(field in r.stderr, f"{text} {args}: stderr does not name {field}: {r.stderr}")
        check(r.stdout == "", f"{text} {args}: nothing on stdout")
    missing = run(binary, "--scenario", os.path.join(work, "does-not-exist.json"))
    check(missing.returncode == 2, f"missing file: exit code {missing.returncode}")
    # An endless file is refused after its first 4 MiB (it was read forever).
    endless = run(binary, "--scenario", "/dev/zero")
    check(endless.returncode == 2, f"/dev/zero: exit code {endless.returncode}")
    check("--scenario" in endless.stderr and "MiB" in endless.stderr, f"/dev/zero: {endless.stderr}")
    # Every problem of the scenario is named, not only the first.
    path = write(os.path.join(work, "three.json"),
                 '{"model": {"plate": {"mass_kg": -1}, "link2": {"length_m": 0}}, "solver": {"step_s": 1}}')
    r = run(binary, "--scenario", path)
    check(r.returncode == 2 and "(and 2 more)" in r.stderr, f"three problems: {r.stderr}")
    for field in ("model.plate.mass_kg", "model.link2.length_m", "solver.step_s"):
        check(f"\n  {field}: " in r.stderr, f"three problems: {field} not listed: {r.stderr}")


def test_run_status(binary, work):
    # docs/model.md reading 5: r = 0.05 m, Dl != 0 and high stiffness lock the plate.
    r = run(binary, "--preset", "paper_reproduction", "--r", "0.05", "--dl", "1e-4", "--stiffness", "6.5e8",
            "--compact")
    check(r.returncode == 3, f"exit code {r.returncode}, stderr {r.stderr}")
    summary = json.loads(r.stdout)
    check(summary["status"] == "RUN_STATUS_FRICTION_LOCKING", f"status {summary['status']}")
    check(summary["message"] != "", "a message says why")


def test_friction_rest(binary, work):
    # docs/model.md "Stick-slip" through the API: the parallelogram with r = 0,
    # M0 = 100 N m and mu_s / mu_d = 1.2 runs to rest; it sticks where
    # g K sin(phi) < 6 rho M0 (K = 3007.5 kg m) and the summary lists its decay.
    scenario = write(os.path.join(work, "rest.json"), json.dumps({
        "model": {"friction_radius_m": 0, "friction_torque_nm": 100,
                  "friction_law": {"kind": "FRICTION_LAW_STICK_SLIP", "static_ratio": 1.2}},
        "stop": {"kind": "STOP_AT_REST", "max_time_s": 60}}))
    r = run(binary, "--scenario", scenario, "--compact")
    check(r.returncode == 0, f"exit code {r.returncode}, stderr {r.stderr}")
    summary = json.loads(r.stdout)
    check(summary["status"] == "RUN_STATUS_OK", f"status {summary['status']}")
    rest = summary["rest"]
    check(rest["at_rest"] is True, f"at rest: {rest}")
    gk = 9.81 * (3000 * 1.0 + 3 * 5 * 0.5)
    check(gk * math.sin(math.radians(abs(rest["phi1_deg"]))) < 6 * 1.2 * 100, f"held angle {rest}")
    check(rest["holding_margin_nm"] > 0, f"margin {rest}")
    amplitudes = [abs(c["end_phi1_deg"]) for c in summary["semicycles"]]
    check(len(amplitudes) >= 5 and int(summary["semicycle_count"]) == len(amplitudes),
          f"semicycles {len(amplitudes)} count {summary['semicycle_count']}")
    check(all(b < a for a, b in zip(amplitudes, amplitudes[1:])), f"decay {amplitudes}")
    check(all(c["friction_work_j"] > 0 for c in summary["semicycles"]), "friction work per semicycle")
    # The paper's law cannot rest: refused, naming the field.
    plain = write(os.path.join(work, "plain.json"), '{"stop": {"kind": "STOP_AT_REST"}}')
    p = run(binary, "--scenario", plain)
    check(p.returncode == 2 and "stop.kind" in p.stderr, f"paper's law to rest: {p.returncode} {p.stderr}")


def main():
    binary, mode, work = sys.argv[1], sys.argv[2], sys.argv[3]
    os.makedirs(work, exist_ok=True)
    tests = {"summary": test_summary, "flags_override": test_flags_override, "history": test_history,
             "invalid": test_invalid, "run_status": test_run_status, "friction_rest": test_friction_rest}
    tests[mode](binary, work)
    print(f"{mode}: ok")


if __name__ == "__main__":
    main()
