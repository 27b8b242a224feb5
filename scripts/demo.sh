#!/usr/bin/env bash
# Installs dependencies, builds the release preset and shows the built-in torso phantom:
# in a window when a display is available, else rendered headlessly to easel-demo.png.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target easel
easel=build/release/app/easel
if [ -n "${DISPLAY:-}" ] && [ -z "${EASEL_DEMO_HEADLESS:-}" ]; then
  exec "$easel" view scenes/phantom-torso.json
fi
"$easel" render scenes/phantom-torso.json -o easel-demo.png
echo "demo: wrote $root/easel-demo.png"
