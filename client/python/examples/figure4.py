#!/usr/bin/python3
"""Figure 4 of the paper through the server: Delta phi1 against the member
stiffness c1 = c2 = c3 for the five design variants (D = 0.1, r = 0.025 m,
M0 = 0), as one sweep per curve, plotted with matplotlib into a PNG.

    /usr/bin/python3 figure4.py [--target HOST:PORT] [--preset as_printed] [--output figure4.png]
"""
import sys

import matplotlib

matplotlib.use("Agg")  # a file, no display needed
import matplotlib.pyplot as plt  # noqa: E402

from example_support import connect, import_swingplate, parser  # noqa: E402

CURVES = [  # (label, Dl [m], Db [m]), the paper's numbering
    ("1: Dl = 0 (Db = 0)", 0.0, 0.0),
    ("2: Dl = -0.1 mm, Db = 0", -1e-4, 0.0),
    ("3: Dl = -0.1 mm, Db = 0.5 m", -1e-4, 0.5),
    ("4: Dl = +0.1 mm, Db = 0.5 m", 1e-4, 0.5),
    ("5: Dl = +0.1 mm, Db = 0", 1e-4, 0.0),
]


def main() -> int:
    p = parser(__doc__.splitlines()[0])
    p.add_argument("--preset", default="paper_reproduction", help="as_printed or paper_reproduction")
    p.add_argument("--points", type=int, default=25, help="stiffness values per curve")
    p.add_argument("--r", type=float, default=0.025, help="friction radius [m]")
    p.add_argument("--m0", type=float, default=0.0, help="friction torque M0 [N m]")
    p.add_argument("--output", default="figure4.png", help="PNG file")
    p.add_argument("--progress", action="store_true", help="tqdm progress bars")
    args = p.parse_args()
    swingplate = import_swingplate()
    stiffness = swingplate.linear(5e7, 6.5e8, args.points)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    with connect(args) as client:
        for label, dl, db in CURVES:
            base = {"preset": args.preset,
                    "model": {"delta_l_m": dl, "delta_b_m": db, "damping_factor": 0.1,
                              "friction_radius_m": args.r, "friction_torque_nm": args.m0}}
            result = client.sweep(base=base, axes={"stiffness": stiffness}, progress=args.progress)
            c = result.parameter("stiffness")
            delta = result.column("delta_phi1_percent")
            ok = [s == "RUN_STATUS_OK" for s in result.status]
            ax.plot(c[ok], delta[ok], marker="o", markersize=3, label=label)
            locked = [not x for x in ok]
            if any(locked):
                ax.plot(c[locked], delta[locked], "x", color="k")
            print(f"curve {label:32s} Delta phi1 = {delta[0]:7.3f} % .. {delta[-1]:7.3f} %"
                  f"{'' if all(ok) else f'  ({sum(locked)} points not OK)'}")
    ax.set_xlabel("member stiffness c1 = c2 = c3 [N/m]")
    ax.set_ylabel("Delta phi1 [%]")
    ax.set_title(f"Figure 4 ({args.preset}, D = 0.1, r = {args.r} m, M0 = {args.m0} N m)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
