#!/usr/bin/env bash
# The Rig check list in a real window under Xvfb: opens MODEL (a rig with findings about
# vertices), pauses, opens the "Rig check" section, clicks the first finding (its vertices
# are highlighted in the 3D view) and clicks it again (the highlight goes). The viewer prints
# where the section's rows are (SINEW_LOG_WIDGETS=1), so nothing here depends on the layout.
# Writes rig-open.png, rig-on.png, rig-off.png and viewer.log into OUT_DIR; tests/window.rs
# checks them.
#
# usage: scripts/window_rig.sh SINEW_BINARY OUT_DIR MODEL.glb
set -euo pipefail
bin=$(realpath "$1")
out=$(mkdir -p "$2" && realpath "$2")
model=$(realpath "$3")
for tool in xvfb-run import xdotool; do
  command -v "$tool" >/dev/null || { echo "window_rig: $tool is missing (apt-get install xvfb imagemagick xdotool)" >&2; exit 3; }
done
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
rm -f "$out"/rig-*.png "$out/viewer.log"

xvfb-run -a -s "-screen 0 1280x800x24" bash -s "$bin" "$out" "$model" <<'INNER'
set -euo pipefail
bin=$1; out=$2; model=$3
SINEW_LOG_WIDGETS=1 "$bin" "$model" >"$out/viewer.log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
alive() { kill -0 $pid 2>/dev/null || { echo "viewer died ($1):"; cat "$out/viewer.log"; exit 1; }; }
# Waits (up to 60 s) for a line matching $1 in the viewer's log.
wait_for() {
  for _ in $(seq 1 120); do
    grep -q "$1" "$out/viewer.log" 2>/dev/null && return 0
    alive "waiting for '$1'"
    sleep 0.5
  done
  echo "no '$1' within 60 s:"; cat "$out/viewer.log"; exit 1
}
# "sinew: widget NAME X Y W H" -> its centre (the latest position logged).
centre() { grep "widget $1 " "$out/viewer.log" | tail -1 | awk '{print int($4 + $6 / 2), int($5 + $7 / 2)}'; }
wait_for "first frame presented"
wait_for "widget rig-header"
sleep 1.0
# Bare Xvfb has no window manager to hand the window focus: give it directly, then pause.
wid=$(xdotool search --name "sinew" | head -1)
xdotool windowfocus "$wid" || true
xdotool key space
sleep 0.5
read -r hx hy <<<"$(centre rig-header)"
xdotool mousemove "$hx" "$hy" click 1
wait_for "widget rig-finding-0"
sleep 1.0
import -window root "$out/rig-open.png"
read -r fx fy <<<"$(centre rig-finding-0)"
xdotool mousemove "$fx" "$fy" click 1
wait_for "highlight [1-9][0-9]* vertices"
sleep 1.0
import -window root "$out/rig-on.png"
# Move away and back, so the second click is a click of its own.
xdotool mousemove $((fx + 300)) "$fy"
sleep 0.3
read -r fx fy <<<"$(centre rig-finding-0)"
xdotool mousemove "$fx" "$fy" click 1
wait_for "highlight 0 vertices"
sleep 1.0
import -window root "$out/rig-off.png"
alive "during the test"
INNER
echo "window_rig: screenshots in $out"
