"""The layers as the folders show them (README, "Architecture"):
the solver speaks physics (C++ and Eigen; no protobuf, no gRPC, nothing from
the API layer above it), the API layer (server/convert) knows no gRPC and no
service, and the local tool swingplate-solve links no gRPC library. Fails on
the first include or link that runs back up.

Usage: layer_rules_test.py REPOSITORY_ROOT SWINGPLATE_SOLVE_BINARY
"""
import re
import subprocess
import sys
from pathlib import Path

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)
# Folder -> include prefixes its files must not use.
FORBIDDEN = {
    "server/solver": ("google/protobuf", "grpc", "grpcpp", "swingplate/v1", "convert/", "service/",
                      "reproduction/", "sqlite3"),
    "common/status": ("google/protobuf", "grpc", "grpcpp", "swingplate/v1", "solver/", "convert/",
                      "service/"),
    "server/convert": ("grpc", "grpcpp", "service/", "swingplate/v1/service.grpc.pb.h"),
}


def violations(root: Path):
    for folder, banned in FORBIDDEN.items():
        for path in sorted((root / folder).rglob("*")):
            if path.suffix not in {".h", ".cc"}:
                continue
            for target in INCLUDE.findall(path.read_text()):
                if target.startswith(banned):
                    yield f"{path.relative_to(root)} includes {target} ({folder} must not)"


def main() -> int:
    root, solve = Path(sys.argv[1]), sys.argv[2]
    problems = list(violations(root))
    libraries = subprocess.run(["ldd", solve], capture_output=True, text=True, check=True).stdout
    problems += [f"swingplate-solve links {line.split()[0]}" for line in libraries.splitlines()
                 if "libgrpc" in line]
    for p in problems:
        print(p, file=sys.stderr)
    checked = sum(1 for f in FORBIDDEN for p in (root / f).rglob("*") if p.suffix in {".h", ".cc"})
    print(f"{checked} files in {len(FORBIDDEN)} layers checked, {len(problems)} violations")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
