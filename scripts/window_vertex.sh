#!/usr/bin/env bash
# Picking a vertex in a real window: opens MODEL, pauses, opens the Motion section, turns on
# "pick vertex" (the viewer logs where both are, SINEW_LOG_WIDGETS=1), then waits for the test
# to write OUT_DIR/click.txt ("X Y": where the test's own headless projection puts the vertex
# it expects), clicks there, waits for the viewer to log which vertex it picked, and takes a
# screenshot with that vertex's trail (vertex-trail.png) for tests/window_vertex.rs.
#
# usage: scripts/window_vertex.sh SINEW_BINARY OUT_DIR MODEL
set -euo pipefail
source "$(dirname "$0")/window_lib.sh"
win_init window_vertex "$(realpath "$1")"
out=$(mkdir -p "$2" && realpath "$2")
model=$(realpath "$3")
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
rm -f "$out"/vertex-*.png "$out/viewer.log" "$out/click.txt"
cd "$out"

win_start "$out/viewer.log" --reset-settings "$model"
WIN_AT=0
wait_log '^sinew: widget motion-header '
# "sinew: widget NAME X Y W H" -> its centre (the latest position logged).
centre() { grep "widget $1 " "$out/viewer.log" | tail -1 | awk '{print int($4 + $6 / 2), int($5 + $7 / 2)}'; }
wid=$(xdotool search --name "sinew" | head -1)
xdotool windowfocus "$wid" || true
key space PlayPause
wait_log '^sinew: paused clip '
wait_still
read -r hx hy <<<"$(centre motion-header)"
click "$hx" "$hy"
wait_log '^sinew: widget pick-vertex '
wait_still
read -r px py <<<"$(centre pick-vertex)"
click "$px" "$py"
wait_log '^sinew: picking vertex on$'
wait_still
# The test reads the log so far (the view, the pause) and says where to click.
echo "window_vertex: waiting for $out/click.txt"
t0=$SECONDS
until [ -s "$out/click.txt" ] && grep -q ' ' "$out/click.txt"; do
  ((SECONDS - t0 < WIN_TIMEOUT)) || win_fail "no click.txt from the test within $WIN_TIMEOUT s"
  kill -0 "$WIN_PID" 2>/dev/null || win_fail "the viewer died while the script waited for click.txt"
  sleep 0.05
done
read -r cx cy <"$out/click.txt"
click "$cx" "$cy"
wait_log '^sinew: picked '
wait_still
shot "$out/vertex-trail.png"
kill -0 "$WIN_PID" 2>/dev/null || win_fail "the viewer died during the test"
echo "window_vertex: screenshot in $out"
