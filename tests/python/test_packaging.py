"""The built package installs into a venv made with --system-site-packages
(Debian's grpcio, protobuf and numpy underneath) with
`pip install --no-build-isolation --no-index`, and works from there."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = os.environ.get("SWINGPLATE_PACKAGE_DIR")


@pytest.mark.skipif(not PACKAGE, reason="needs SWINGPLATE_PACKAGE_DIR (the build's package folder)")
def test_pip_install_into_a_venv(tmp_path, server):
    # Build from a copy: pip and setuptools write build/ and *.egg-info next to the sources.
    source = tmp_path / "source"
    shutil.copytree(PACKAGE, source, ignore=shutil.ignore_patterns("build", "*.egg-info", "__pycache__"))
    venv = tmp_path / "venv"
    subprocess.run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", str(venv)], check=True)
    python = venv / "bin" / "python"
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONDONTWRITEBYTECODE")}
    subprocess.run([str(python), "-m", "pip", "install", "--quiet", "--no-build-isolation", "--no-index",
                    str(source)], check=True, env=env, cwd=tmp_path)
    check = (
        "import sys, swingplate, swingplate.v1.service_pb2_grpc as g, swingplate._rpc.error_details_pb2 as e\n"
        "import google.protobuf, grpc\n"
        "print(swingplate.__file__)\n"
        "c = swingplate.Client(sys.argv[1])\n"
        "print(c.health(), round(c.evaluate({'preset': 'paper_reproduction'}).summary.delta_phi1_percent, 2))\n"
    )
    out = subprocess.run([str(python), "-c", check, server.target], check=True, capture_output=True, text=True,
                         env=env, cwd=tmp_path).stdout.split("\n")
    installed = Path(out[0])
    assert str(installed).startswith(str(venv)) and installed.name == "__init__.py"
    assert out[1] == "SERVING 21.92"
    package = installed.parent
    for stub in ("v1/scenario_pb2.py", "v1/scenario_pb2.pyi", "v1/service_pb2.pyi", "v1/service_pb2_grpc.py",
                 "_rpc/status_pb2.py", "_rpc/error_details_pb2.pyi", "py.typed"):
        assert (package / stub).is_file(), stub
    # No top-level google/ or grpc/ of ours that could shadow the real packages.
    site = package.parent
    assert not (site / "google" / "rpc").exists() and not (site / "grpc" / "health").exists()
    assert sys.version_info >= (3, 9)
    # Outside the repository, with neither $SWINGPLATE_SERVER nor the server on PATH, an
    # example starts the server of the build the package came from.
    examples = tmp_path / "examples"
    shutil.copytree(Path(__file__).resolve().parents[2] / "client" / "python" / "examples", examples)
    bare = {k: v for k, v in env.items() if k != "SWINGPLATE_SERVER"}
    bare["PATH"] = "/usr/bin:/bin"
    png = tmp_path / "live.png"
    done = subprocess.run([str(python), str(examples / "live_plot.py"), "--output", str(png), "--frames", "2",
                           "--batch-size", "128"], capture_output=True, text=True, env=bare, cwd=tmp_path,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    assert png.is_file() and "started " in done.stderr
