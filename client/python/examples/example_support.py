"""Shared by the examples: find the swingplate package (installed, or the
build tree's client/python/package/src) and connect to --target or, without
one, to a swingplate-server started for the example on a free local port."""
import argparse
import contextlib
import importlib
import os
import sys
from pathlib import Path


def import_swingplate():
    try:
        return importlib.import_module("swingplate")  # installed, or on PYTHONPATH
    except ImportError:
        repository = Path(__file__).resolve().parents[3]
        for src in sorted(repository.glob("build*/client/python/package/src")):
            sys.path.insert(0, str(src))
            break
        return importlib.import_module("swingplate")


def parser(description: str) -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--target", default=os.environ.get("SWINGPLATE_TARGET"),
                   help="server address, e.g. 127.0.0.1:50051 or ipv4:HOST:P1,HOST:P2 "
                        "(default: $SWINGPLATE_TARGET, else start a local swingplate-server)")
    p.add_argument("--server", help="swingplate-server binary for the local server (default: found automatically)")
    return p


@contextlib.contextmanager
def connect(args):
    swingplate = import_swingplate()
    if args.target:
        with swingplate.Client(args.target) as client:
            yield client
    else:
        with swingplate.LocalServer(args.server) as server, swingplate.Client(server.target) as client:
            print(f"started {server.binary} on {server.target}", file=sys.stderr)
            yield client
