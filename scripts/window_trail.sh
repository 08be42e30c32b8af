#!/usr/bin/env bash
# Motion trails in a real window: opens the viewer on MODEL with `--trail JOINT`, pauses, and
# takes a screenshot of the still frame (trail-paused.png) for tests/window.rs to compare with
# the headless `render --trail` of the same pose and camera.
#
# usage: scripts/window_trail.sh SINEW_BINARY OUT_DIR MODEL JOINT
set -euo pipefail
source "$(dirname "$0")/window_lib.sh"
win_init window_trail "$(realpath "$1")"
out=$(mkdir -p "$2" && realpath "$2")
model=$(realpath "$3")
joint=$4
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
rm -f "$out"/trail-*.png "$out/viewer.log"
cd "$out"

win_start "$out/viewer.log" --reset-settings --trail "$joint" "$model"
key space PlayPause
wait_log '^sinew: paused clip '
wait_still
shot "$out/trail-paused.png"
kill -0 "$WIN_PID" 2>/dev/null || win_fail "the viewer died during the test"
echo "window_trail: screenshot in $out"
