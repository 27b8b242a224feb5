#!/usr/bin/env bash
# Regenerates the viewer's documentation screenshots (docs/images/viewer-*.png) from scripted
# sessions under xvfb-run: the scene panel on the CT angiography with its mask surfaces (needs
# ../shared/data), the clipping section with the crop box's handles on the torso phantom, and
# the reconstruction and conditions section on the air-pocket phantom.
# Usage: scripts/viewer-screenshots.sh [build dir, default build/release]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
easel="${1:-$root/build/release}/app/easel"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export LP_NUM_THREADS="${LP_NUM_THREADS:-2}" EASEL_CONFIG_DIR="$work/config"

shot() {  # shot INPUT IMAGE EVENTS...
  local input="$1" image="$2"
  shift 2
  printf '[%s]\n' "$(IFS=,; echo "$*")" > "$work/events.json"
  xvfb-run -a -s '-screen 0 1024x768x24' "$easel" view "$input" --size 900x700 \
    --script "$work/events.json" --exit
  echo "wrote $image"
}

shot "$root/scenes/cta-aorta-masks-hybrid.json" "$root/docs/images/viewer-scene-panel.png" \
  '{"type": "panel", "open": "scene"}' \
  '{"type": "mesh", "index": 0, "color": [0.9, 0.3, 0.25, 0.55]}' \
  '{"type": "idle"}' \
  "{\"type\": \"window_screenshot\", \"file\": \"$root/docs/images/viewer-scene-panel.png\"}"

shot phantom:torso "$root/docs/images/viewer-clipping.png" \
  '{"type": "panel", "open": "clipping"}' \
  '{"type": "crop_box", "min": [-60, -60, -56], "max": [20, 60, 56]}' \
  '{"type": "clip_plane", "point": [0, 0, 30], "normal": [0, 0.3, -1]}' \
  '{"type": "drag", "from": [620, 350], "to": [660, 330], "steps": 4}' \
  '{"type": "idle"}' \
  "{\"type\": \"window_screenshot\", \"file\": \"$root/docs/images/viewer-clipping.png\"}"

shot "$root/scenes/air-pockets.json" "$root/docs/images/viewer-conditions.png" \
  '{"type": "panel", "open": "reconstruction"}' \
  '{"type": "conditions", "rules": ["air near blood > 0.1"], "context_opacity": 0.0}' \
  '{"type": "idle"}' \
  "{\"type\": \"window_screenshot\", \"file\": \"$root/docs/images/viewer-conditions.png\"}"
