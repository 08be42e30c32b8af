#!/usr/bin/env bash
# Opens the real viewer window under Xvfb, waits for frames, takes a screenshot, drags with
# the mouse (arcball), takes another. Writes shot-before.png, shot-after.png and viewer.log
# into OUT_DIR. tests/window.rs calls this and checks the pictures.
#
# usage: scripts/window_test.sh SINEW_BINARY OUT_DIR
set -euo pipefail
bin=$(realpath "$1")
out=$(mkdir -p "$2" && realpath "$2")
for tool in xvfb-run import xdotool; do
  command -v "$tool" >/dev/null || { echo "window_test: $tool is missing (apt-get install xvfb imagemagick xdotool)" >&2; exit 3; }
done
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
rm -f "$out"/shot-*.png "$out/viewer.log"

xvfb-run -a -s "-screen 0 1280x800x24" bash -s "$bin" "$out" <<'INNER'
set -euo pipefail
bin=$1; out=$2
"$bin" >"$out/viewer.log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
for _ in $(seq 1 120); do
  grep -q "first frame presented" "$out/viewer.log" 2>/dev/null && break
  kill -0 $pid 2>/dev/null || { echo "viewer exited early:"; cat "$out/viewer.log"; exit 1; }
  sleep 0.5
done
grep -q "first frame presented" "$out/viewer.log" || { echo "no frame within 60 s:"; cat "$out/viewer.log"; exit 1; }
sleep 2
import -window root "$out/shot-before.png"
# No input for a moment: the default model is animated, so the picture changes by itself.
sleep 0.7
import -window root "$out/shot-moving.png"
# Left-drag across the 3D view (the panel is on the left): the arcball turns the model.
xdotool mousemove 760 420 mousedown 1
for x in 800 840 880 920 960 1000; do xdotool mousemove $x 440; sleep 0.05; done
xdotool mouseup 1
sleep 1.5
import -window root "$out/shot-after.png"
kill -0 $pid || { echo "viewer died during the test:"; cat "$out/viewer.log"; exit 1; }
# Keyboard: focus the window and press 3 (Split: LBS left, DQS right).
wid=$(xdotool search --name "sinew" | head -1)
xdotool windowfocus "$wid" || true
xdotool key 3
sleep 1.5
import -window root "$out/shot-split.png"
# Space pauses: two screenshots a moment apart show the same 3D view.
xdotool key space
sleep 0.8
import -window root "$out/shot-paused-a.png"
sleep 0.8
import -window root "$out/shot-paused-b.png"
# Resizing must not crash the viewer.
xdotool windowsize "$wid" 700 480
sleep 1.5
xdotool windowsize "$wid" 1280 800
sleep 1.5
kill -0 $pid || { echo "viewer died after a resize:"; cat "$out/viewer.log"; exit 1; }
INNER
echo "window_test: screenshots in $out"
