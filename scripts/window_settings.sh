#!/usr/bin/env bash
# Settings that persist, in a real window under Xvfb. Three runs with one config folder
# (SINEW_CONFIG_DIR=OUT_DIR/config): run 1 switches to Split (key 3), clicks the panel's MSAA 1× button
# (found through the logged widget rectangles) and quits with Esc, which
# saves; run 2 starts again (settings-2.png); then the settings file is corrupted and run 3
# starts (settings-3.png). Logs: viewer-N.log, all of them also in viewer.log.
#
# usage: scripts/window_settings.sh SINEW_BINARY OUT_DIR MODEL
set -euo pipefail
bin=$(realpath "$1")
out=$(mkdir -p "$2" && realpath "$2")
model=$(realpath "$3")
for tool in xvfb-run import xdotool; do
  command -v "$tool" >/dev/null || { echo "window_settings: $tool is missing" >&2; exit 3; }
done
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
rm -rf "$out/config" "$out"/settings-*.png "$out"/viewer*.log

xvfb-run -a -s "-screen 0 1280x800x24" bash -s "$bin" "$out" "$model" <<'INNER'
set -euo pipefail
bin=$1; out=$2; model=$3
export SINEW_CONFIG_DIR="$out/config" SINEW_LOG_WIDGETS=1
run() { # N KEYS...: start, wait for a frame, shoot, press the keys, then Esc and wait for the exit
  local n=$1; shift
  "$bin" "$model" >"$out/viewer-$n.log" 2>&1 &
  local pid=$!
  for _ in $(seq 1 120); do
    grep -q "first frame presented" "$out/viewer-$n.log" 2>/dev/null && break
    kill -0 $pid 2>/dev/null || { echo "run $n: viewer exited early:"; cat "$out/viewer-$n.log"; exit 1; }
    sleep 0.5
  done
  sleep 1.5
  local wid; wid=$(xdotool search --name "sinew" | head -1)
  xdotool windowfocus "$wid" || true
  import -window root "$out/settings-$n.png"
  for k in "$@"; do
    case $k in
      click:*) # click the centre of a logged widget
        read -r x y w h < <(grep "widget ${k#click:} " "$out/viewer-$n.log" | tail -1 | awk '{print $4, $5, $6, $7}')
        xdotool mousemove $((x + w / 2)) $((y + h / 2)) click 1 ;;
      *) xdotool key "$k" ;;
    esac
    sleep 0.8
  done
  xdotool key Escape
  for _ in $(seq 1 40); do kill -0 $pid 2>/dev/null || break; sleep 0.25; done
  if kill -0 $pid 2>/dev/null; then echo "run $n: Esc did not quit"; kill $pid; exit 1; fi
}
run 1 3 click:msaa-1
run 2
printf '{ "skinning": ' > "$out/config/settings.json"
run 3
INNER
cat "$out"/viewer-*.log > "$out/viewer.log"
echo "window_settings: screenshots in $out"
