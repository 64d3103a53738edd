#!/usr/bin/env bash
# Installs every build and test dependency with apt-get (Debian 12), and the
# dashboard's front-end library (uPlot, pinned in client/dashboard/package-lock.json)
# with npm into client/dashboard/node_modules, and the buf CLI (tools/buf/package-lock.json)
# into tools/buf/node_modules. Idempotent and quick when
# everything is already installed.
set -euo pipefail
cd "$(dirname "$0")/.."
PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config git
  clang-14 libclang-rt-14-dev
  libeigen3-dev libcli11-dev libsqlite3-dev sqlite3
  postgresql-15 libpq-dev
  libgrpc++-dev protobuf-compiler-grpc protobuf-compiler libprotobuf-dev grpc-proto
  libcpp-httplib-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  openssl
  python3 python3-venv python3-pip python3-setuptools python3-wheel
  python3-grpcio python3-protobuf python3-numpy python3-pytest python3-pytest-timeout
  python3-matplotlib python3-scipy python3-tqdm python3-yaml python3-pandas python3-xarray
  chromium chromium-driver python3-selenium
)
# npm: the machine's own Node.js when it has one, else Debian's.
if ! command -v npm >/dev/null 2>&1; then PACKAGES+=(npm); fi
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages already installed"
else
  echo "setup: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The dashboard's npm packages, exactly as locked (skipped when already there).
DASH=client/dashboard
if [ -f "$DASH/package-lock.json" ]; then
  locked=$(sed -n '/"node_modules\/uplot"/,/}/s/.*"version": "\([^"]*\)".*/\1/p' "$DASH/package-lock.json")
  have=$( (sed -n 's/.*"version": "\([^"]*\)".*/\1/p' "$DASH/node_modules/uplot/package.json" 2>/dev/null || true) | head -n 1)
  if [ -n "$locked" ] && [ "$locked" = "$have" ]; then
    echo "setup: npm packages of $DASH already installed (uplot $have)"
  else
    echo "setup: npm ci in $DASH (uplot $locked)"
    (cd "$DASH" && npm ci --ignore-scripts --no-audit --no-fund)
  fi
fi

# The buf CLI (buf lint / buf breaking of proto/, tests/proto), exactly as locked.
BUF_DIR=tools/buf
locked=$(sed -n '/"node_modules\/@bufbuild\/buf"/,/}/s/.*"version": "\([^"]*\)".*/\1/p' "$BUF_DIR/package-lock.json")
have=$("$BUF_DIR/node_modules/.bin/buf" --version 2>/dev/null || true)
if [ -n "$locked" ] && [ "$locked" = "$have" ]; then
  echo "setup: buf $have already installed in $BUF_DIR"
else
  echo "setup: npm ci in $BUF_DIR (buf $locked)"
  (cd "$BUF_DIR" && npm ci --ignore-scripts --no-audit --no-fund)
fi
