"""The examples in client/python/examples run as they are (headless, Agg)
against the fixture's server and produce what they promise."""
import os
import re
import subprocess
import sys
from pathlib import Path

import matplotlib.image

EXAMPLES = Path(__file__).resolve().parents[2] / "client" / "python" / "examples"


def run(example, server, *args):
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    return subprocess.run([sys.executable, str(EXAMPLES / example), "--target", server.target, *args],
                          check=True, capture_output=True, text=True, env=env, timeout=120)


def test_figure4_writes_the_plot(server, tmp_path):
    png = tmp_path / "figure4.png"
    out = run("figure4.py", server, "--points", "13", "--output", str(png)).stdout
    image = matplotlib.image.imread(png)
    assert image.shape[0] > 300 and image.shape[1] > 500
    curve5 = re.search(r"curve 5: .*Delta phi1 = +([\d.]+) % .. +([\d.]+) %", out)
    assert curve5 and float(curve5.group(1)) < 22.0 < 60.0 < float(curve5.group(2))


def test_optimise_finds_the_constrained_optimum(server):
    out = run("optimise.py", server, "--min-delta-phi1", "30").stdout
    c = float(re.search(r"c = ([\d.e+]+) N/m, D = ([\d.]+)", out.split("SLSQP")[1]).group(1))
    delta = float(re.search(r"Delta phi1 = ([\d.]+) %", out).group(1))
    assert 2.4e8 < c < 2.7e8      # the smallest stiffness that reaches 30 % at D = 0.3
    assert abs(delta - 30.0) < 0.05  # the bound is active


def test_live_plot_headless(server, tmp_path):
    png = tmp_path / "live.png"
    out = run("live_plot.py", server, "--output", str(png), "--frames", "4", "--batch-size", "128").stdout
    assert re.search(r"1017 samples in 8 batches", out), out
    assert matplotlib.image.imread(png).shape[0] > 300
    assert len(list(tmp_path.glob("live_*.png"))) == 2
