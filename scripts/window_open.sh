#!/usr/bin/env bash
# Opening a file with O under bare Xvfb, where no desktop portal answers: the viewer shows its own
# "Open file" window (the native dialog is unavailable there, and it says why). The script turns
# the camera with a drag, presses O, types the path of SECOND into the path field — a path with
# the letters h and r in it, keys that would otherwise toggle the help and reset the camera —
# presses Enter, and pauses the new model. No window focus is given: the viewer takes it.
# Writes open-before.png, open-dialog.png, open-typed.png, open-after.png and viewer.log into
# OUT_DIR; tests/window.rs checks them against a headless render of SECOND.
#
# usage: scripts/window_open.sh SINEW_BINARY OUT_DIR FIRST.glb SECOND.glb
set -euo pipefail
source "$(dirname "$0")/window_lib.sh"
win_init window_open "$(realpath "$1")"
out=$(mkdir -p "$2" && realpath "$2")
first=$(realpath "$3") second=$(realpath "$4")
rm -rf "$out"/open-*.png "$out/viewer.log" "$out/hr"
mkdir -p "$out/hr"
cp "$second" "$out/hr/rh-second.glb"
# No session bus (a fresh runtime folder, no address): the desktop portal cannot be reached. A
# machine with zenity would show zenity's dialog instead; there the native dialog is turned off.
unset DBUS_SESSION_BUS_ADDRESS
XDG_RUNTIME_DIR=$(mktemp -d)
export XDG_RUNTIME_DIR
if command -v zenity >/dev/null; then export SINEW_NO_NATIVE_DIALOG=1; fi
cd "$out"

win_start "$out/viewer.log" "$first"
WIN_AT=0
wait_log '^sinew: took the keyboard focus'
key space PlayPause
wait_still
read -r vx vy vw vh < <(grep "sinew: view " "$out/viewer.log" | tail -1 | awk '{print $3, $4, $5, $6}')
cx=$(awk -v x="$vx" -v w="$vw" 'BEGIN { printf "%d", x + w / 2 }')
cy=$(awk -v y="$vy" -v h="$vh" 'BEGIN { printf "%d", y + h / 2 }')
# Turn the camera: a horizontal drag right from the view's centre.
drag "$cx" "$cy" $((cx + 120)) "$cy"
wait_log '^sinew: camera rotation '
# Out of the way of the dialog.
point $((vx + vw - 10)) $((vy + 10))
wait_still
shot "$out/open-before.png"
key o Open
wait_log '^sinew: widget open-path '
wait_still
shot "$out/open-dialog.png"
# The path field has the keyboard: select what it holds and type the new path over it. Then a
# pointer move the viewer logs: X delivers events in order, so once it took the move it took
# every letter, and the frame after it shows the typed path.
xdotool key ctrl+a
xdotool type --delay 40 "$out/hr/rh-second.glb"
point $((vx + vw - 11)) $((vy + 10))
wait_still
shot "$out/open-typed.png"
mark
xdotool key Return
wait_log '^sinew: opened '
# The new model plays from its start: a frame of it, then pause it.
wait_frames 1
key space PlayPause
wait_still
shot "$out/open-after.png"
kill -0 "$WIN_PID" 2>/dev/null || win_fail "the viewer died at the end"
echo "window_open: screenshots in $out"
