#!/usr/bin/env bash
# The main job: installs what is needed (apt-get), builds, and recomputes every
# figure the paper reports (both presets), writing reproduction/{reproduction.md,
# reproduction.json,figure4.csv,figure4.png}.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
"${BUILD_DIR:-build}/server/tools/reproduce/swingplate-reproduce" --out reproduction "$@"
