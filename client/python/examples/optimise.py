#!/usr/bin/python3
"""Design optimisation through Evaluate: choose the member stiffness c and
the damping factor D that minimise the peak member force (the largest
|N2|, |N4|, |N6| over the semicycle) while the hinge friction still takes at
least --min-delta-phi1 percent of the swing amplitude (Delta phi1 >= bound),
for the Dl = +0.1 mm design (docs/model.md item 3). A coarse grid in one batched
Evaluate call gives the start; scipy.optimize (SLSQP) refines it with the
gradients the server computes by central differences (Evaluate sensitivities).

    /usr/bin/python3 optimise.py [--target HOST:PORT] [--min-delta-phi1 30]
"""
import sys

import numpy as np
from scipy.optimize import minimize

from example_support import connect, import_swingplate, parser

MEMBERS = ("N2", "N4", "N6")
C_SCALE = 1e8  # optimise c / 1e8, so both variables are O(1)
BOUNDS = [(0.5, 6.5), (0.005, 0.3)]  # the paper's ranges of c / 1e8 and D


def peak_force(summary):
    """(value, output path, sign) of the largest member force magnitude."""
    best = (-1.0, "", 1.0)
    for f in summary.forces:
        if f.channel in MEMBERS:
            for value, path, sign in ((f.max, f"forces.{f.channel}.max", 1.0),
                                      (-f.min, f"forces.{f.channel}.min", -1.0)):
                if value > best[0]:
                    best = (value, path, sign)
    return best


def main() -> int:
    p = parser(__doc__.splitlines()[0])
    p.add_argument("--preset", default="paper_reproduction")
    p.add_argument("--dl", type=float, default=1e-4, help="Dl [m]")
    p.add_argument("--min-delta-phi1", type=float, default=30.0, help="lower bound on Delta phi1 [%%]")
    args = p.parse_args()
    swingplate = import_swingplate()
    base = {"preset": args.preset, "model": {"delta_l_m": args.dl}}
    outputs = ["delta_phi1_percent"] + [f"forces.{m}.{e}" for m in MEMBERS for e in ("min", "max")]

    with connect(args) as client:
        def scenario(x):
            return client.scenario(base, stiffness=x[0] * C_SCALE, damping=x[1])

        cache = {}

        def evaluate(x):
            key = (round(float(x[0]), 12), round(float(x[1]), 12))
            if key not in cache:
                cache[key] = client.evaluate(scenario(x), sensitivity={
                    "parameters": ["stiffness", "damping"], "outputs": outputs, "relative_step": 1e-4})
            return cache[key]

        def objective(x):
            return peak_force(evaluate(x).summary)[0] / 1e3  # kN

        def objective_gradient(x):
            e = evaluate(x)
            _, path, sign = peak_force(e.summary)
            return np.array([sign * e.derivative(path, "stiffness") * C_SCALE,
                             sign * e.derivative(path, "damping")]) / 1e3

        def margin(x):  # >= 0 when Delta phi1 meets the bound
            return evaluate(x).summary.delta_phi1_percent - args.min_delta_phi1

        def margin_gradient(x):
            e = evaluate(x)
            return np.array([e.derivative("delta_phi1_percent", "stiffness") * C_SCALE,
                             e.derivative("delta_phi1_percent", "damping")])

        # A coarse grid in one Evaluate call (the server runs it in parallel).
        grid = [(c, d) for c in np.linspace(*BOUNDS[0], 7) for d in np.linspace(*BOUNDS[1], 5)]
        coarse = client.evaluate([scenario(x) for x in grid])
        feasible = [(peak_force(e.summary)[0], x) for e, x in zip(coarse, grid)
                    if e.summary.delta_phi1_percent >= args.min_delta_phi1]
        if not feasible:
            print(f"no grid point reaches Delta phi1 >= {args.min_delta_phi1} %", file=sys.stderr)
            return 1
        start = np.array(min(feasible)[1])
        print(f"grid ({len(grid)} scenarios, 1 call): best c = {start[0] * C_SCALE:.4g} N/m, D = {start[1]:.3g}, "
              f"peak {min(feasible)[0]:.1f} N")

        result = minimize(objective, start, jac=objective_gradient, method="SLSQP", bounds=BOUNDS,
                          constraints=[{"type": "ineq", "fun": margin, "jac": margin_gradient}],
                          options={"ftol": 1e-6, "maxiter": 50})
        best = evaluate(result.x).summary
        value, path, _ = peak_force(best)
        print(f"SLSQP: {result.message} ({result.nit} iterations, {len(cache)} Evaluate calls)")
        print(f"  c = {result.x[0] * C_SCALE:.6g} N/m, D = {result.x[1]:.4g}")
        print(f"  peak member force {value:.2f} N ({path}), Delta phi1 = {best.delta_phi1_percent:.3f} % "
              f"(bound {args.min_delta_phi1} %)")
        return 0 if result.success and margin(result.x) >= -1e-3 else 1


if __name__ == "__main__":
    sys.exit(main())
