# The one harness of the window scripts (scripts/window_*.sh source it; bash, set -euo pipefail):
# a private Xvfb, the viewer with its log, and waits on what the viewer logs instead of fixed
# sleeps. With SINEW_LOG_WIDGETS=1 the viewer logs (src/app.rs, controls::input_note):
#   sinew: input cursor X Y | input mouse Left Pressed | input key KEY STATE   an input it took
#   sinew: key action ACTION                                                   a key's action
#   sinew: presented N next MS      frame N is on screen; the next is due in MS ms (0: at once),
#                                   or "never" (nothing moves: the picture stays until input)
# so every step is: act, wait for the line saying the viewer took it, then wait for the frame
# drawn after it (the still one, where nothing moves). The Vulkan driver here (lavapipe, a
# software driver) copies the image to the X server inside vkQueuePresentKHR (Mesa's X11 WSI
# keeps no present thread for software drivers), so the frame is with the X server before the
# `presented` line is written, and a screenshot taken after that line shows it.
#
#   win_init NAME BIN             tools, a private Xvfb 1280×800 on a free display, cleanup trap
#   win_start LOG ARGS...         the viewer BIN ARGS (SINEW_LOG_WIDGETS=1) logging into LOG;
#                                 returns after its first frame
#   mark                          later waits look only at lines logged after this
#   wait_log PATTERN [TIMEOUT]    the next line (after the last one waited for) matching the awk
#                                 regex PATTERN; fails with the log's tail if the viewer dies or
#                                 TIMEOUT (default $WIN_TIMEOUT s) passes
#   wait_frames N                 N more frames presented
#   wait_still                    the next frame after which the viewer waits for input
#   shot FILE                     a screenshot of the screen (after the frame waited for)
#   key KEYSYM ACTION             presses a key and waits for the viewer's `key action ACTION`
#   point X Y / press / release   pointer moves and left button, each waited for in the log
#   click X Y                     point, then a click: returns once the viewer took the release
#                                 (the press and release go together: egui times clicks)
#   drag X0 Y0 X1 Y1 [STEPS]      press at the first point, STEPS moves (each in a frame of its
#                                 own, as a person's drag arrives), release
#   win_wait_exit                 waits for the viewer to exit by itself
WIN_TIMEOUT=${WIN_TIMEOUT:-120}

win_init() {
  WIN_NAME=$1 WIN_BIN=$2 WIN_PID='' WIN_LOG='' WIN_AT=0 WIN_XVFB=''
  for tool in Xvfb import xdotool; do
    command -v "$tool" >/dev/null || {
      echo "$WIN_NAME: $tool is missing (apt-get install xvfb imagemagick xdotool)" >&2
      exit 3
    }
  done
  WIN_TMP=$(mktemp -d)
  trap win_cleanup EXIT
  # -displayfd: the server takes the first free display itself and writes its number once it
  # accepts clients (xvfb-run -a picks the number before starting, which two runs at once can
  # both pick). A server started in the same instant by another program can still take the
  # display this one was binding, and this one then exits: try again, a few times.
  local try
  for try in 1 2 3 4 5; do
    win_xvfb && return 0
    echo "$WIN_NAME: Xvfb did not start (try $try):" >&2
    cat "$WIN_TMP/xvfb.log" >&2
  done
  exit 1
}

# Starts Xvfb; false if it exits before naming its display.
win_xvfb() {
  : >"$WIN_TMP/display"
  Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>"$WIN_TMP/display" >"$WIN_TMP/xvfb.log" 2>&1 &
  WIN_XVFB=$!
  local t0=$SECONDS
  until [ "$(wc -l <"$WIN_TMP/display")" -ge 1 ]; do
    kill -0 "$WIN_XVFB" 2>/dev/null || { WIN_XVFB=''; return 1; }
    ((SECONDS - t0 < WIN_TIMEOUT)) || { echo "$WIN_NAME: Xvfb gave no display in ${WIN_TIMEOUT} s" >&2; exit 1; }
    sleep 0.05
  done
  export DISPLAY=":$(head -1 "$WIN_TMP/display")"
}

win_cleanup() {
  if [ -n "$WIN_PID" ]; then kill "$WIN_PID" 2>/dev/null || true; fi
  if [ -n "$WIN_XVFB" ]; then kill "$WIN_XVFB" 2>/dev/null || true; fi
  rm -rf "$WIN_TMP" || true
}

win_start() {
  WIN_LOG=$1 WIN_AT=0
  shift
  # The log exists before the viewer starts: the background job opens it only once it runs.
  : >"$WIN_LOG"
  SINEW_LOG_WIDGETS=1 "$WIN_BIN" "$@" >"$WIN_LOG" 2>&1 &
  WIN_PID=$!
  wait_log '^sinew: first frame presented$'
}

win_fail() {
  echo "$WIN_NAME: $1" >&2
  echo "--- the viewer's log, last 40 lines but the frame lines, then the last frame line:" >&2
  grep -v '^sinew: presented ' "$WIN_LOG" | tail -n 40 >&2 || true
  grep '^sinew: presented ' "$WIN_LOG" | tail -n 1 >&2 || true
  exit 1
}

mark() { WIN_AT=$(wc -l <"$WIN_LOG"); }

# The number of the first whole line after WIN_AT that matches $1, or nothing. Only lines
# already ended are read: a line being written may be a prefix of what it will say.
win_find() {
  local whole
  whole=$(wc -l <"$WIN_LOG")
  PAT=$1 awk -v from="$WIN_AT" -v to="$whole" 'NR > to { exit } NR > from && $0 ~ ENVIRON["PAT"] { print NR; exit }' "$WIN_LOG"
}

wait_log() {
  local pat=$1 limit=${2:-$WIN_TIMEOUT} t0=$SECONDS at
  while :; do
    at=$(win_find "$pat")
    [ -n "$at" ] && { WIN_AT=$at; return 0; }
    kill -0 "$WIN_PID" 2>/dev/null || { at=$(win_find "$pat"); [ -n "$at" ] && { WIN_AT=$at; return 0; }; win_fail "the viewer exited while the script waited for /$pat/ after log line $WIN_AT"; }
    ((SECONDS - t0 < limit)) || win_fail "no line /$pat/ after log line $WIN_AT within $limit s"
    sleep 0.05
  done
}

wait_frames() {
  local k
  for ((k = 0; k < $1; k++)); do wait_log '^sinew: presented '; done
}

wait_still() { wait_log '^sinew: presented [0-9]+ next (never|[1-9][0-9]*)$'; }

shot() { import -window root "$1"; }

key() {
  mark
  xdotool key "$1"
  wait_log "^sinew: key action $2\$"
}

point() {
  # A move to where the pointer already is sends no event: step off it first.
  if [ "$(xdotool getmouselocation --shell | awk -F= '/^[XY]=/ { printf "%s ", $2 }')" = "$1 $2 " ]; then
    xdotool mousemove "$(($1 > 0 ? $1 - 1 : 1))" "$2"
  fi
  mark
  xdotool mousemove "$1" "$2"
  wait_log "^sinew: input cursor $1 $2\$"
}

press() {
  mark
  xdotool mousedown 1
  wait_log '^sinew: input mouse Left Pressed$'
}

release() {
  mark
  xdotool mouseup 1
  wait_log '^sinew: input mouse Left Released$'
}

# egui counts a press and release as a click only if they come within 0.8 s of its frame
# clock, so both go in one xdotool call, microseconds apart (not a press, a wait for the log,
# then a release: under load that spans frames and egui sees a long press).
click() {
  point "$1" "$2"
  mark
  xdotool mousedown 1 mouseup 1
  wait_log '^sinew: input mouse Left Released$'
}

# Each move waits for the viewer to take it and draw a frame, so egui sees a drag (a press,
# moves, a release in frames of their own) and not one click.
drag() {
  local x0=$1 y0=$2 x1=$3 y1=$4 n=${5:-6} k
  point "$x0" "$y0"
  press
  wait_frames 1
  for ((k = 1; k <= n; k++)); do
    point $((x0 + (x1 - x0) * k / n)) $((y0 + (y1 - y0) * k / n))
    wait_frames 1
  done
  release
}

win_wait_exit() {
  local t0=$SECONDS
  while kill -0 "$WIN_PID" 2>/dev/null; do
    ((SECONDS - t0 < WIN_TIMEOUT)) || win_fail "the viewer did not exit within $WIN_TIMEOUT s"
    sleep 0.05
  done
  WIN_PID=''
}
