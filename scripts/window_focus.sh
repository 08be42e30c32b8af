#!/usr/bin/env bash
# Keyboard focus without a window manager: opens the viewer under bare Xvfb and presses H with
# xdotool WITHOUT focusing or clicking the window first. The viewer must have taken the focus
# itself (X11 SetInputFocus) for the key to arrive. Writes focus-before.png, focus-help.png and
# viewer.log into OUT_DIR; tests/window.rs checks that the help overlay showed.
#
# usage: scripts/window_focus.sh SINEW_BINARY OUT_DIR MODEL
set -euo pipefail
source "$(dirname "$0")/window_lib.sh"
win_init window_focus "$(realpath "$1")"
out=$(mkdir -p "$2" && realpath "$2")
model=$(realpath "$3")
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
rm -f "$out"/focus-*.png "$out/viewer.log"
cd "$out"

win_start "$out/viewer.log" "$model"
# The keys go to whatever window holds the X input focus: wait until the viewer says it took it.
WIN_AT=0
wait_log '^sinew: took the keyboard focus'
# Pause, so the two pictures differ only by the overlay. No windowfocus, no click.
key space PlayPause
wait_still
shot "$out/focus-before.png"
key h Help
wait_log '^sinew: help shown '
wait_still
shot "$out/focus-help.png"
kill -0 "$WIN_PID" 2>/dev/null || win_fail "the viewer died during the test"
echo "window_focus: screenshots in $out"
