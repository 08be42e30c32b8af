#!/usr/bin/env bash
# Opens the real viewer window under Xvfb on MODEL and drives it with real mouse and keyboard
# events (xdotool), taking screenshots (ImageMagick's import) into OUT_DIR:
#   shot-before, shot-moving     animating, no input
#   shot-paused-a, shot-paused-b space pressed: two shots with no input in between
#   idle-cpu.txt                 the viewer's CPU time over 5 s paused and untouched
#   shot-yaw                     a horizontal drag right from the 3D view's centre
#   shot-reset                   R: back to the starting camera
#   shot-pitch                   R, then a vertical drag down from the centre
#   shot-dragging, shot-shift-yaw R, then a Shift-drag diagonally (mid-drag, then released)
#   shot-panel-drag              R, then a drag that starts on the left panel
#   shot-help-on, shot-help-off  H shows the help overlay, ? hides it
#   shot-after-p                 after P, which saves sinew-*.png (the 3D view) into OUT_DIR
#   shot-split                   key 3 (Split), then key 1
#   shot-resized-a, -b           after a resize and back, space again: frames still change
# plus viewer.log (SINEW_LOG_WIDGETS=1: view rectangle, paused time, camera after drags).
# tests/window.rs calls this and checks the pictures against headless renders.
#
# usage: scripts/window_test.sh SINEW_BINARY OUT_DIR MODEL
set -euo pipefail
bin=$(realpath "$1")
out=$(mkdir -p "$2" && realpath "$2")
model=$(realpath "$3")
for tool in xvfb-run import xdotool; do
  command -v "$tool" >/dev/null || { echo "window_test: $tool is missing (apt-get install xvfb imagemagick xdotool)" >&2; exit 3; }
done
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
rm -f "$out"/shot-*.png "$out"/sinew-*.png "$out/viewer.log"

xvfb-run -a -s "-screen 0 1280x800x24" bash -s "$bin" "$out" "$model" <<'INNER'
set -euo pipefail
bin=$1; out=$2; model=$3
cd "$out"
SINEW_LOG_WIDGETS=1 "$bin" "$model" >"$out/viewer.log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
alive() { kill -0 $pid 2>/dev/null || { echo "viewer died ($1):"; cat "$out/viewer.log"; exit 1; }; }
shot() { sleep "${2:-1.2}"; import -window root "$out/shot-$1.png"; }
for _ in $(seq 1 120); do
  grep -q "first frame presented" "$out/viewer.log" 2>/dev/null && break
  alive "before its first frame"
  sleep 0.5
done
grep -q "first frame presented" "$out/viewer.log" || { echo "no frame within 60 s:"; cat "$out/viewer.log"; exit 1; }
shot before 2
# No input for a moment: the model is animated, so the picture changes by itself.
shot moving 0.7
wid=$(xdotool search --name "sinew" | head -1)
xdotool windowfocus "$wid" || true
# Space pauses; from here on only input changes the picture.
xdotool key space
shot paused-a 1.5
shot paused-b 0.8
# Paused and untouched, the viewer should sleep: its CPU time over 5 s (utime + stime, in clock
# ticks) into idle-cpu.txt as "TICKS TICKS_PER_SECOND SECONDS".
t0=$(awk '{print $14 + $15}' /proc/$pid/stat)
sleep 5
t1=$(awk '{print $14 + $15}' /proc/$pid/stat)
echo "$((t1 - t0)) $(getconf CLK_TCK) 5" > "$out/idle-cpu.txt"
# The 3D view's rectangle, as the viewer logs it: drags start at its centre.
read -r vx vy vw vh < <(grep "sinew: view " "$out/viewer.log" | tail -1 | awk '{print $3, $4, $5, $6}')
cx=$(awk -v x="$vx" -v w="$vw" 'BEGIN { printf "%d", x + w / 2 }')
cy=$(awk -v y="$vy" -v h="$vh" 'BEGIN { printf "%d", y + h / 2 }')
drag() { # x0 y0 x1 y1: press, move in steps, release
  xdotool mousemove "$1" "$2" mousedown 1
  for k in 1 2 3 4 5 6; do
    xdotool mousemove $(( $1 + ($3 - $1) * k / 6 )) $(( $2 + ($4 - $2) * k / 6 )); sleep 0.05
  done
  xdotool mouseup 1
}
drag "$cx" "$cy" $((cx + 120)) "$cy"
shot yaw
alive "after a drag"
xdotool key r
shot reset
drag "$cx" "$cy" "$cx" $((cy + 100))
shot pitch
xdotool key r
# Shift-drag diagonally: the turn stays about the vertical axis. A shot mid-drag shows the
# arcball circle and the drag arc.
xdotool keydown shift mousemove "$cx" "$cy" mousedown 1
for k in 1 2 3 4 5 6; do xdotool mousemove $((cx + 120 * k / 6)) $((cy + 45 * k / 6)); sleep 0.05; done
shot dragging 1.0
xdotool mouseup 1 keyup shift
shot shift-yaw
xdotool key r
# From an empty part of the left panel (below its controls) into the 3D view.
drag 40 $((vy + vh - 40)) $((cx + 120)) "$cy"
shot panel-drag
# H shows the keys-and-mouse overlay, ? (Shift+/) hides it again.
xdotool key h
shot help-on
xdotool key question
shot help-off
# P saves the 3D view as a PNG in the viewer's folder (this run's OUT_DIR).
xdotool key p
shot after-p 1.5
xdotool key 3
shot split
xdotool key 1
# Resizing must not crash the viewer, and frames must still come afterwards.
xdotool windowsize "$wid" 700 480
sleep 1.5
xdotool windowsize "$wid" 1280 800
sleep 1.5
alive "after a resize"
xdotool key space
shot resized-a 1.5
shot resized-b 0.8
alive "at the end"
INNER
echo "window_test: screenshots in $out"
