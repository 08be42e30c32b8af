#!/usr/bin/env bash
# Keyboard focus without a window manager: opens the viewer under bare Xvfb and presses H with
# xdotool WITHOUT focusing or clicking the window first. The viewer must have taken the focus
# itself (X11 SetInputFocus) for the key to arrive. Writes focus-before.png, focus-help.png and
# viewer.log into OUT_DIR; tests/window.rs checks that the help overlay showed.
#
# usage: scripts/window_focus.sh SINEW_BINARY OUT_DIR MODEL
set -euo pipefail
bin=$(realpath "$1")
out=$(mkdir -p "$2" && realpath "$2")
model=$(realpath "$3")
for tool in xvfb-run import xdotool; do
  command -v "$tool" >/dev/null || { echo "window_focus: $tool is missing" >&2; exit 3; }
done
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
rm -f "$out"/focus-*.png "$out/viewer.log"

xvfb-run -a -s "-screen 0 1280x800x24" bash -s "$bin" "$out" "$model" <<'INNER'
set -euo pipefail
bin=$1; out=$2; model=$3
cd "$out"
SINEW_LOG_WIDGETS=1 "$bin" "$model" >"$out/viewer.log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
for _ in $(seq 1 120); do
  grep -q "first frame presented" "$out/viewer.log" 2>/dev/null && break
  kill -0 $pid 2>/dev/null || { echo "viewer died:"; cat "$out/viewer.log"; exit 1; }
  sleep 0.5
done
sleep 1.5
# Pause, so the two pictures differ only by the overlay. No windowfocus, no click: the keys go
# to whatever window holds the X input focus.
xdotool key space
sleep 1.2
import -window root "$out/focus-before.png"
xdotool key h
sleep 1.2
import -window root "$out/focus-help.png"
kill -0 $pid 2>/dev/null || { echo "viewer died:"; cat "$out/viewer.log"; exit 1; }
INNER
echo "window_focus: screenshots in $out"
