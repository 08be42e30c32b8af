#!/usr/bin/env bash
# IK handles in a real window: opens the viewer on MODEL, pauses, ticks "inverse kinematics"
# in the left panel (found where the viewer logs it), frames the model for the narrower view
# (F), then drags the handle of joint HAND (found where the viewer logs it) 40 px right and
# 50 px up, and then drags on empty space in the 3D view. After each step it takes a
# screenshot and keeps a copy of the log as it was then:
#   ik-before.png / .log     the panel open, handles shown, nothing dragged
#   ik-dragged.png / .log    after the handle drag (the goal pinned where it was left)
#   ik-turned.png / .log     after the drag on empty space (the camera turned, not the goal)
#   ik-deeper.png / .log     after a Shift-drag of joint OTHER's handle 40 px up (along the view)
# tests/window.rs renders `sinew render MODEL --ik HAND=x,y,z` at the logged goal and compares.
#
# usage: scripts/window_ik.sh SINEW_BINARY OUT_DIR MODEL HAND OTHER
set -euo pipefail
source "$(dirname "$0")/window_lib.sh"
win_init window_ik "$(realpath "$1")"
out=$(mkdir -p "$2" && realpath "$2")
model=$(realpath "$3")
hand=$4
other=$5
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
rm -f "$out"/ik-*.png "$out"/ik-*.log "$out/viewer.log"
cd "$out"

# A screenshot of the still frame and the log as it stands.
snap() {
  shot "$out/ik-$1.png"
  cp "$WIN_LOG" "$out/ik-$1.log"
}
# The last logged line starting with $1, its fields from $2 on.
last() { grep "^$1" "$WIN_LOG" | tail -1 | cut -d' ' -f"$2"-; }

win_start "$out/viewer.log" --reset-settings "$model"
key space PlayPause
wait_log '^sinew: paused clip '
wait_still
WIN_AT=0
wait_log '^sinew: widget ik-open '
read -r x y w h < <(last 'sinew: widget ik-open ' 4)
click $((x + 10)) $((y + h / 2))
wait_log "^sinew: ik handle $hand "
# The panel on the right narrowed the view: F frames the model for it, as headless does.
key f FrameModel
wait_still
snap before

# The hand's handle, where it was last logged (window pixels), dragged in frames of its own.
read -r hx hy < <(last "sinew: ik handle $hand " 5 | awk '{ printf "%d %d\n", $1 + 0.5, $2 + 0.5 }')
mark
drag "$hx" "$hy" $((hx + 40)) $((hy - 50)) 8
wait_log "^sinew: ik drag end $hand "
# Away from the handle, so it is drawn plain (not hovered) in the shot.
point $((hx + 40)) $((hy + 60))
wait_still
snap dragged

# A press on empty space (the view's top right, far from the model) turns the camera.
read -r vx vy vw vh < <(last 'sinew: view ' 3)
ex=$(awk -v x="$vx" -v w="$vw" 'BEGIN { printf "%d", x + w - 80 }')
ey=$(awk -v y="$vy" 'BEGIN { printf "%d", y + 70 }')
drag "$ex" "$ey" $((ex - 90)) $((ey + 20))
wait_log '^sinew: camera rotation '
wait_still
snap turned

# Shift-drag the other handle 40 px up: its goal goes away along the view ray, under the same
# pixel.
read -r ox oy < <(last "sinew: ik handle $other " 5 | awk '{ printf "%d %d\n", $1 + 0.5, $2 + 0.5 }')
mark
xdotool keydown shift
wait_log '^sinew: input key Named\(Shift\) Pressed$'
drag "$ox" "$oy" "$ox" $((oy - 40)) 8
wait_log "^sinew: ik drag end $other "
mark
xdotool keyup shift
wait_log '^sinew: input key Named\(Shift\) Released$'
point $((ox + 50)) $((oy + 70))
wait_still
snap deeper
kill -0 "$WIN_PID" 2>/dev/null || win_fail "the viewer died during the test"
echo "window_ik: screenshots in $out"
