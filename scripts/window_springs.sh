#!/usr/bin/env bash
# The Springs and Expressions sections in a real window: opens the viewer on MODEL (a VRM with
# spring bones and expressions), pauses, opens the Springs section (its header found where the
# viewer logs it) and takes a screenshot with the springs on; unticks "spring bones" and takes
# another; then closes it, opens the Expressions section and clicks expression K's slider along its rail
# to near its right end (the weight the viewer logs) and takes a third. After each step the log is kept as it was:
#   springs-on.png / .log      paused, the springs on (the pose they reached)
#   springs-off.png / .log     after the untick: the clip's own pose of the spring joints
#   expression.png / .log      after the slider click (springs still off)
# tests/window.rs renders the same pose headless (with and without the springs, with the
# logged expression weight) and compares.
#
# usage: scripts/window_springs.sh SINEW_BINARY OUT_DIR MODEL K
set -euo pipefail
source "$(dirname "$0")/window_lib.sh"
win_init window_springs "$(realpath "$1")"
out=$(mkdir -p "$2" && realpath "$2")
model=$(realpath "$3")
k=$4
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
rm -f "$out"/springs-*.png "$out"/springs-*.log "$out"/expression.* "$out/viewer.log"
cd "$out"

snap() {
  shot "$out/$1.png"
  cp "$WIN_LOG" "$out/$1.log"
}
# The last logged line starting with $1, its fields from $2 on.
last() { grep "^$1" "$WIN_LOG" | tail -1 | cut -d' ' -f"$2"-; }

win_start "$out/viewer.log" --reset-settings "$model"
key space PlayPause
wait_log '^sinew: paused clip '
wait_still
WIN_AT=0
wait_log '^sinew: widget springs-header '
read -r x y w h < <(last 'sinew: widget springs-header ' 4)
mark
click $((x + 10)) $((y + h / 2))
wait_log '^sinew: widget springs-on '
# Off the panel's widgets, so nothing is drawn hovered in the shots.
read -r vx vy vw vh < <(last 'sinew: view ' 3)
park_x=$(awk -v x="$vx" -v w="$vw" 'BEGIN { printf "%d", x + w - 20 }')
park_y=$(awk -v y="$vy" -v h="$vh" 'BEGIN { printf "%d", y + h - 20 }')
point "$park_x" "$park_y"
wait_still
snap springs-on

read -r x y w h < <(last 'sinew: widget springs-on ' 4)
mark
click $((x + 8)) $((y + h / 2))
wait_log '^sinew: springs off$'
point "$park_x" "$park_y"
wait_still
snap springs-off

# The Springs section closed again (the Expressions one comes up, on the screen), then the
# Expressions one opened; each waited for until its widgets stop moving (headers animate).
read -r x y w h < <(last 'sinew: widget springs-header ' 4)
mark
click $((x + 10)) $((y + h / 2))
wait_log '^sinew: widget expressions-header '
wait_still
read -r x y w h < <(last 'sinew: widget expressions-header ' 4)
mark
click $((x + 10)) $((y + h / 2))
wait_log "^sinew: widget expression-$k "
wait_still
read -r x y w h < <(last "sinew: widget expression-$k " 4)
# A drag along the rail to near its right end (a slider follows a held pointer; a click's
# press and release in one frame would not move it).
from=$(wc -l <"$WIN_LOG")
drag $((x + 10)) $((y + h / 2)) $((x + w - 3)) $((y + h / 2)) 4
# The weight is logged during the drag, before the waits of its release.
WIN_AT=$from
wait_log "^sinew: expression $k "
point "$park_x" "$park_y"
wait_still
snap expression
kill -0 "$WIN_PID" 2>/dev/null || win_fail "the viewer died during the test"
echo "window_springs: screenshots in $out"
