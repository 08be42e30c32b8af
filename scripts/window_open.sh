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
bin=$(realpath "$1")
out=$(mkdir -p "$2" && realpath "$2")
first=$(realpath "$3"); second=$(realpath "$4")
for tool in xvfb-run import xdotool; do
  command -v "$tool" >/dev/null || { echo "window_open: $tool is missing" >&2; exit 3; }
done
rm -rf "$out"/open-*.png "$out/viewer.log" "$out/hr"
mkdir -p "$out/hr"
cp "$second" "$out/hr/rh-second.glb"
# No session bus (a fresh runtime folder, no address): the desktop portal cannot be reached. A
# machine with zenity would show zenity's dialog instead; there the native dialog is turned off.
unset DBUS_SESSION_BUS_ADDRESS
export XDG_RUNTIME_DIR=$(mktemp -d)
command -v zenity >/dev/null && export SINEW_NO_NATIVE_DIALOG=1

xvfb-run -a -s "-screen 0 1280x800x24" bash -s "$bin" "$out" "$first" <<'INNER'
set -euo pipefail
bin=$1; out=$2; first=$3
cd "$out"
SINEW_LOG_WIDGETS=1 "$bin" "$first" >"$out/viewer.log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
alive() { kill -0 $pid 2>/dev/null || { echo "viewer died ($1):"; cat "$out/viewer.log"; exit 1; }; }
for _ in $(seq 1 120); do
  grep -q "first frame presented" "$out/viewer.log" 2>/dev/null && break
  alive "before its first frame"
  sleep 0.5
done
sleep 1.5
xdotool key space
sleep 1.0
read -r vx vy vw vh < <(grep "sinew: view " "$out/viewer.log" | tail -1 | awk '{print $3, $4, $5, $6}')
cx=$(awk -v x="$vx" -v w="$vw" 'BEGIN { printf "%d", x + w / 2 }')
cy=$(awk -v y="$vy" -v h="$vh" 'BEGIN { printf "%d", y + h / 2 }')
# Turn the camera: a horizontal drag right from the view's centre.
xdotool mousemove "$cx" "$cy" mousedown 1
for k in 1 2 3 4 5 6; do xdotool mousemove $((cx + 20 * k)) "$cy"; sleep 0.05; done
xdotool mouseup 1
# Out of the way of the dialog.
xdotool mousemove $((vx + vw - 10)) $((vy + 10))
sleep 1.2
import -window root "$out/open-before.png"
xdotool key o
for _ in $(seq 1 40); do grep -q "widget open-path" "$out/viewer.log" && break; sleep 0.25; done
grep -q "widget open-path" "$out/viewer.log" || { echo "no open dialog:"; cat "$out/viewer.log"; exit 1; }
sleep 1.0
import -window root "$out/open-dialog.png"
# The path field has the keyboard: select what it holds and type the new path over it.
xdotool key ctrl+a
xdotool type --delay 40 "$out/hr/rh-second.glb"
sleep 1.0
import -window root "$out/open-typed.png"
xdotool key Return
for _ in $(seq 1 40); do grep -q "sinew: opened" "$out/viewer.log" && break; sleep 0.25; done
alive "after Enter"
sleep 1.0
xdotool key space
sleep 1.5
import -window root "$out/open-after.png"
alive "at the end"
INNER
echo "window_open: screenshots in $out"
