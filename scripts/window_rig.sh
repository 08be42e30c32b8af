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
source "$(dirname "$0")/window_lib.sh"
win_init window_rig "$(realpath "$1")"
out=$(mkdir -p "$2" && realpath "$2")
model=$(realpath "$3")
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
rm -f "$out"/rig-*.png "$out/viewer.log"

win_start "$out/viewer.log" "$model"
WIN_AT=0
wait_log '^sinew: widget rig-header '
# "sinew: widget NAME X Y W H" -> its centre (the latest position logged).
centre() { grep "widget $1 " "$out/viewer.log" | tail -1 | awk '{print int($4 + $6 / 2), int($5 + $7 / 2)}'; }
# Bare Xvfb has no window manager to hand the window focus: give it directly, then pause.
wid=$(xdotool search --name "sinew" | head -1)
xdotool windowfocus "$wid" || true
key space PlayPause
wait_still
read -r hx hy <<<"$(centre rig-header)"
click "$hx" "$hy"
wait_log '^sinew: widget rig-finding-0 '
wait_still
shot "$out/rig-open.png"
read -r fx fy <<<"$(centre rig-finding-0)"
click "$fx" "$fy"
wait_log '^sinew: highlight [1-9][0-9]* vertices$'
wait_still
shot "$out/rig-on.png"
# Move away and back, so the second click is a click of its own.
point $((fx + 300)) "$fy"
wait_still
read -r fx fy <<<"$(centre rig-finding-0)"
click "$fx" "$fy"
wait_log '^sinew: highlight 0 vertices$'
wait_still
shot "$out/rig-off.png"
kill -0 "$WIN_PID" 2>/dev/null || win_fail "the viewer died during the test"
echo "window_rig: screenshots in $out"
