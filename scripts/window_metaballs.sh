#!/usr/bin/env bash
# The Metaballs panel in a real window under Xvfb, driven by real mouse events: opens
# `sinew --scene metaballs`, pauses the blobs with the panel's checkbox, then drags the
# "blobs" and "resolution" sliders, taking a screenshot after each step. The viewer prints
# where its controls are (SINEW_LOG_WIDGETS=1), so nothing here depends on the layout.
# Writes mb-*.png and viewer.log into OUT_DIR; tests/window.rs checks the pictures.
#
# usage: scripts/window_metaballs.sh SINEW_BINARY OUT_DIR
set -euo pipefail
bin=$(realpath "$1")
out=$(mkdir -p "$2" && realpath "$2")
for tool in xvfb-run import xdotool; do
  command -v "$tool" >/dev/null || { echo "window_metaballs: $tool is missing (apt-get install xvfb imagemagick xdotool)" >&2; exit 3; }
done
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
rm -f "$out"/mb-*.png "$out/viewer.log"

xvfb-run -a -s "-screen 0 1280x800x24" bash -s "$bin" "$out" <<'INNER'
set -euo pipefail
bin=$1; out=$2
SINEW_LOG_WIDGETS=1 "$bin" --scene metaballs >"$out/viewer.log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
for _ in $(seq 1 120); do
  grep -q "first frame presented" "$out/viewer.log" 2>/dev/null && grep -q "widget gpu" "$out/viewer.log" && break
  kill -0 $pid 2>/dev/null || { echo "viewer exited early:"; cat "$out/viewer.log"; exit 1; }
  sleep 0.5
done
grep -q "widget gpu" "$out/viewer.log" || { echo "no widget positions within 60 s:"; cat "$out/viewer.log"; exit 1; }
# "sinew: widget NAME X Y W H" -> the centre of a control, or a point on a slider's rail
# (egui's rail is the first 100 points of the slider's rectangle).
widget() { grep "widget $1 " "$out/viewer.log" | head -1 | awk '{print $4, $5, $6, $7}'; }
read -r px py pw ph <<<"$(widget pause)"
read -r bx by bw bh <<<"$(widget blobs)"
read -r rx ry rw rh <<<"$(widget resolution)"
sleep 1.5
import -window root "$out/mb-moving-a.png"
sleep 0.8
import -window root "$out/mb-moving-b.png"
# Pause the blobs with the checkbox.
xdotool mousemove $((px + 8)) $((py + ph / 2)) click 1
sleep 1.0
import -window root "$out/mb-paused-a.png"
sleep 0.8
import -window root "$out/mb-paused-b.png"
# Drag the blobs slider to its left end (1 blob).
xdotool mousemove $((bx + 30)) $((by + bh / 2)) mousedown 1
for x in 24 16 8 2; do xdotool mousemove $((bx + x)) $((by + bh / 2)); sleep 0.05; done
xdotool mouseup 1
sleep 1.5
import -window root "$out/mb-one-blob.png"
# Drag the resolution slider down to its left end (16 points per axis: visibly faceted).
xdotool mousemove $((rx + 30)) $((ry + rh / 2)) mousedown 1
for x in 20 10 4 1; do xdotool mousemove $((rx + x)) $((ry + rh / 2)); sleep 0.05; done
xdotool mouseup 1
sleep 1.5
import -window root "$out/mb-coarse.png"
# Switch the same field to the GPU path (compute passes, drawn indirectly).
read -r gx gy gw gh <<<"$(widget gpu)"
xdotool mousemove $((gx + gw / 2)) $((gy + gh / 2)) click 1
sleep 1.5
import -window root "$out/mb-gpu.png"
# The slice view: marching squares on a z-slice, drawn in the panel below the checkbox. First
# the blobs slider back to its right end, so slices cut many blobs wherever they were paused.
xdotool mousemove $((bx + 2)) $((by + bh / 2)) mousedown 1
for x in 30 60 90 99; do xdotool mousemove $((bx + x)) $((by + bh / 2)); sleep 0.05; done
xdotool mouseup 1
sleep 1.0
read -r sx sy sw sh <<<"$(widget slice)"
xdotool mousemove $((sx + 8)) $((sy + sh / 2)) click 1
sleep 1.5
import -window root "$out/mb-slice.png"
echo "slice $sx $sy $sw $sh" > "$out/slice-rect.txt"
# Where the paused blob sits depends on when it was paused, so sweep the slice's z slider (the
# row under the checkbox; its rail is the first 100 px) and shoot each: one of them cuts the blob.
zy=$((sy + sh + 14)); zx=$((sx + 50))
for k in 1 2 3 4 5; do
  to=$((sx + 8 + (k - 1) * 21))
  xdotool mousemove "$zx" "$zy" mousedown 1
  for step in 1 2 3; do xdotool mousemove $((zx + (to - zx) * step / 3)) "$zy"; sleep 0.05; done
  xdotool mouseup 1
  zx=$to
  sleep 1.0
  import -window root "$out/mb-slice-$k.png"
done
kill -0 $pid || { echo "viewer died during the test:"; cat "$out/viewer.log"; exit 1; }
INNER
echo "window_metaballs: screenshots in $out"
