#!/usr/bin/python3
"""Live plot of N2 and phi1 while the Simulate stream arrives: the lines grow
batch by batch. On a display it draws in a window; headless (no $DISPLAY, or
--output given) it uses matplotlib's Agg backend and writes the final figure,
and with --frames N also every N-th intermediate frame, as PNG files.

    /usr/bin/python3 live_plot.py [--target HOST:PORT] [--damping 0.01] [--output live.png]
"""
import os
import sys

import matplotlib
import numpy as np

HEADLESS = not os.environ.get("DISPLAY") or "--output" in sys.argv
if HEADLESS:
    matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from example_support import connect, parser  # noqa: E402


def main() -> int:
    p = parser(__doc__.splitlines()[0])
    p.add_argument("--preset", default="paper_reproduction")
    p.add_argument("--stiffness", type=float, default=5e8, help="c [N/m]")
    p.add_argument("--dl", type=float, default=1e-4, help="Dl [m]")
    p.add_argument("--damping", type=float, default=0.01, help="damping factor D (0.01: N2 oscillates)")
    p.add_argument("--semicycles", type=int, default=1)
    p.add_argument("--batch-size", type=int, default=64, help="samples per streamed message")
    p.add_argument("--output", default="live_plot.png", help="PNG file (headless)")
    p.add_argument("--frames", type=int, default=0, help="headless: also save every N-th frame")
    args = p.parse_args()
    scenario = {"preset": args.preset,
                "model": {"stiffness_n_per_m": args.stiffness, "delta_l_m": args.dl, "damping_factor": args.damping},
                "stop": {"kind": "STOP_SEMICYCLES", "semicycles": args.semicycles}}

    fig, (ax_phi, ax_n2) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    (phi_line,) = ax_phi.plot([], [], lw=1)
    (n2_line,) = ax_n2.plot([], [], lw=0.6, color="tab:red")
    ax_phi.set_ylabel("phi1 [deg]")
    ax_n2.set_ylabel("N2 [N]")
    ax_n2.set_xlabel("t [s]")
    for ax in (ax_phi, ax_n2):
        ax.grid(True, alpha=0.3)
    if not HEADLESS:
        plt.ion()
        plt.show()

    t, phi, n2 = [], [], []
    frames = 0
    with connect(args) as client:
        stream = client.stream(scenario, channels=["t", "phi1", "N2"], batch_size=args.batch_size)
        for i, batch in enumerate(stream):
            t.append(batch["t"])
            phi.append(np.degrees(batch["phi1"]))
            n2.append(batch["N2"])
            tt, pp, nn = np.concatenate(t), np.concatenate(phi), np.concatenate(n2)
            phi_line.set_data(tt, pp)
            n2_line.set_data(tt, nn)
            for ax in (ax_phi, ax_n2):
                ax.relim()
                ax.autoscale_view()
            fig.suptitle(f"streaming: t = {tt[-1]:.3f} s, {len(tt)} samples")
            if HEADLESS:
                if args.frames and i % args.frames == 0:
                    fig.canvas.draw()
                    fig.savefig(f"{os.path.splitext(args.output)[0]}_{frames:03d}.png", dpi=80)
                    frames += 1
            else:
                plt.pause(0.001)
        s = stream.summary
    fig.suptitle(f"D = {args.damping}: tau = {s.tau_s:.4f} s, phi1(tau) = {s.phi1_tau_deg:.4f} deg, "
                 f"Delta phi1 = {s.delta_phi1_percent:.2f} %")
    fig.savefig(args.output, dpi=120)
    print(f"{len(np.concatenate(t))} samples in {len(t)} batches; wrote {args.output}"
          + (f" and {frames} frames" if frames else ""))
    if not HEADLESS:
        plt.ioff()
        plt.show()
    return 0


if __name__ == "__main__":
    sys.exit(main())
