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
# Every step waits for the viewer to log that it took the input and then for the frame drawn
# after it (scripts/window_lib.sh). tests/window.rs calls this and checks the pictures against
# headless renders.
#
# usage: scripts/window_test.sh SINEW_BINARY OUT_DIR MODEL
set -euo pipefail
source "$(dirname "$0")/window_lib.sh"
win_init window_test "$(realpath "$1")"
out=$(mkdir -p "$2" && realpath "$2")
model=$(realpath "$3")
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
rm -f "$out"/shot-*.png "$out"/sinew-*.png "$out/viewer.log"
cd "$out"

win_start "$out/viewer.log" "$model"
wait_frames 3
shot "$out/shot-before.png"
# No input for a moment: the model is animated, so the picture changes by itself. The
# animation runs on the wall clock, so this one wait is a time, then a frame drawn after it.
sleep 0.7
mark
wait_frames 1
shot "$out/shot-moving.png"
wid=$(xdotool search --name "sinew" | head -1)
xdotool windowfocus "$wid" || true
# Space pauses; from here on only input changes the picture.
key space PlayPause
wait_log '^sinew: paused clip '
wait_still
shot "$out/shot-paused-a.png"
# What is checked is that time passing changes nothing: there is nothing to wait for but time.
sleep 0.8
shot "$out/shot-paused-b.png"
# Paused and untouched, the viewer should sleep: its CPU time over 5 s (utime + stime, in clock
# ticks) into idle-cpu.txt as "TICKS TICKS_PER_SECOND SECONDS". A measurement over a span of
# time: the one fixed wait that stays.
t0=$(awk '{print $14 + $15}' "/proc/$WIN_PID/stat")
sleep 5
t1=$(awk '{print $14 + $15}' "/proc/$WIN_PID/stat")
echo "$((t1 - t0)) $(getconf CLK_TCK) 5" >"$out/idle-cpu.txt"
# The 3D view's rectangle, as the viewer logs it: drags start at its centre.
read -r vx vy vw vh < <(grep "sinew: view " "$out/viewer.log" | tail -1 | awk '{print $3, $4, $5, $6}')
cx=$(awk -v x="$vx" -v w="$vw" 'BEGIN { printf "%d", x + w / 2 }')
cy=$(awk -v y="$vy" -v h="$vh" 'BEGIN { printf "%d", y + h / 2 }')
# A drag in the 3D view ends with the camera the viewer logs, then the frame drawn from it.
drag "$cx" "$cy" $((cx + 120)) "$cy"
wait_log '^sinew: camera rotation '
wait_still
shot "$out/shot-yaw.png"
key r ResetView
wait_still
shot "$out/shot-reset.png"
drag "$cx" "$cy" "$cx" $((cy + 100))
wait_log '^sinew: camera rotation '
wait_still
shot "$out/shot-pitch.png"
key r ResetView
# Shift-drag diagonally: the turn stays about the vertical axis. A shot mid-drag shows the
# arcball circle and the drag arc.
mark
xdotool keydown shift
wait_log '^sinew: input key Named\(Shift\) Pressed$'
point "$cx" "$cy"
press
wait_frames 1
for k in 1 2 3 4 5 6; do
  point $((cx + 120 * k / 6)) $((cy + 45 * k / 6))
  wait_frames 1
done
wait_still
shot "$out/shot-dragging.png"
release
wait_log '^sinew: camera rotation '
mark
xdotool keyup shift
wait_log '^sinew: input key Named\(Shift\) Released$'
wait_still
shot "$out/shot-shift-yaw.png"
key r ResetView
# From an empty part of the left panel (below its controls) into the 3D view: no turn, so
# nothing to wait for but the frame after the release.
drag 40 $((vy + vh - 40)) $((cx + 120)) "$cy"
wait_still
shot "$out/shot-panel-drag.png"
# H shows the keys-and-mouse overlay, ? (Shift+/) hides it again.
key h Help
wait_log '^sinew: help shown '
wait_still
shot "$out/shot-help-on.png"
key question Help
wait_log '^sinew: help hidden$'
wait_still
shot "$out/shot-help-off.png"
# P saves the 3D view as a PNG in the viewer's folder (this run's OUT_DIR).
key p Screenshot
wait_log '^sinew: saved '
wait_still
shot "$out/shot-after-p.png"
key 3 SkinningSplit
wait_still
shot "$out/shot-split.png"
key 1 SkinningLbs
wait_still
# Resizing must not crash the viewer, and frames must still come afterwards: each size is
# taken once the viewer logs the new 3D view and draws a frame at it.
mark
xdotool windowsize "$wid" 700 480
wait_log '^sinew: view '
wait_still
mark
xdotool windowsize "$wid" 1280 800
wait_log "^sinew: view $vx $vy $vw $vh\$"
wait_still
key space PlayPause
wait_frames 2
shot "$out/shot-resized-a.png"
# Playing: the animation moves on the wall clock (as for shot-moving above).
sleep 0.8
mark
wait_frames 1
shot "$out/shot-resized-b.png"
kill -0 "$WIN_PID" 2>/dev/null || win_fail "the viewer died at the end"
echo "window_test: screenshots in $out"
