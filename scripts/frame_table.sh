#!/usr/bin/env bash
# Where a frame's time goes, window against headless: runs the viewer in a real window under
# Xvfb (CesiumMan playing, 1280x800, SINEW_LOG_FRAMES=1) and `sinew bench skin --ui` headless at
# the same size (and without --ui: the bare frame), each at 1x and 4x MSAA, and prints a
# Markdown table of the per-stage medians.
# Stages: acquire (surface texture), pose (sampling), egui_run (the panels' layout),
# palettes (joint palettes and draw items), upload (buffers), encode_3d, egui_paint (tessellate,
# upload, record), submit, present (window) or gpu_wait (headless), draw (all of them),
# interval (frame to frame), gpu_3d / gpu_egui (timestamp queries: the scene pass with its MSAA
# resolve, and the egui pass).
#
# usage: scripts/frame_table.sh [SINEW_BINARY] [MODEL] [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=$(realpath "${1:-target/release/sinew}")
model=$(realpath "${2:-../shared/samples/gltf/CesiumMan.glb}")
secs=${3:-25}
for tool in xvfb-run; do
  command -v "$tool" >/dev/null || { echo "frame_table: $tool is missing" >&2; exit 3; }
done
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
tmp=$(mktemp -d)
declare -A W H B
adapter=""
for msaa in 1 4; do
  SINEW_CONFIG_DIR="$tmp/config" xvfb-run -a -s "-screen 0 1280x800x24" bash -c \
    "SINEW_LOG_FRAMES=1 timeout $secs '$bin' --reset-settings --msaa $msaa '$model' >'$tmp/window-$msaa.log' 2>&1 || true"
  line=$(grep "sinew: stages " "$tmp/window-$msaa.log" | tail -1 || true)
  [ -n "$line" ] || { echo "frame_table: the window logged no stages:"; cat "$tmp/window-$msaa.log"; exit 1; }
  adapter=$(sed -n 's/.*window open on \(.*\) ([0-9]*x[0-9]*, .*/\1/p' "$tmp/window-$msaa.log" | head -1)
  view=$(echo "$line" | awk '{print $5}')
  W[view]=$view
  for kv in $(echo "$line" | sed 's/.* ms //'); do W[$msaa,${kv%%=*}]=${kv#*=}; done
  "$bin" bench skin --model "$model" --size 1280x800 --msaa "$msaa" --ui --frames 40 >"$tmp/headless-$msaa.txt"
  for kv in $(grep "LBS stages" "$tmp/headless-$msaa.txt" | sed 's/.*(ms): //'); do H[$msaa,${kv%%=*}]=${kv#*=}; done
  # The bare frame (no panels), as `sinew bench skin` measured it before.
  "$bin" bench skin --model "$model" --size 1280x800 --msaa "$msaa" --frames 40 >"$tmp/bare-$msaa.txt"
  for kv in $(grep "LBS stages" "$tmp/bare-$msaa.txt" | sed 's/.*(ms): //'); do B[$msaa,${kv%%=*}]=${kv#*=}; done
done
echo "Adapter: $adapter; window 1280x800 under Xvfb (3D view ${W[view]}), headless 1280x800 with the same panels (--ui); $(basename "$model") playing; medians in ms"
echo
echo "| stage | window 1x | window 4x | headless 1x | headless 4x | headless 1x, no panels | headless 4x, no panels |"
echo "|---|---|---|---|---|---|---|"
for s in acquire pose egui_run palettes upload encode_3d egui_paint submit present gpu_wait draw frame interval gpu_3d gpu_egui; do
  a=${W[1,$s]:-}; b=${W[4,$s]:-}; c=${H[1,$s]:-}; d=${H[4,$s]:-}; e=${B[1,$s]:-}; f=${B[4,$s]:-}
  [ -z "$a$b$c$d$e$f" ] && continue
  echo "| $s | ${a:--} | ${b:--} | ${c:--} | ${d:--} | ${e:--} | ${f:--} |"
done
rm -rf "$tmp"
