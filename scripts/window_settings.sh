#!/usr/bin/env bash
# Settings that persist, in a real window under Xvfb. Three runs with one config folder
# (SINEW_CONFIG_DIR=OUT_DIR/config): run 1 switches to Split (key 3), clicks the panel's MSAA 1× button
# (found through the logged widget rectangles) and quits with Esc, which
# saves; run 2 starts again (settings-2.png); then the settings file is corrupted and run 3
# starts (settings-3.png). Logs: viewer-N.log, all of them also in viewer.log.
#
# usage: scripts/window_settings.sh SINEW_BINARY OUT_DIR MODEL
set -euo pipefail
source "$(dirname "$0")/window_lib.sh"
win_init window_settings "$(realpath "$1")"
out=$(mkdir -p "$2" && realpath "$2")
model=$(realpath "$3")
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
rm -rf "$out/config" "$out"/settings-*.png "$out"/viewer*.log
export SINEW_CONFIG_DIR="$out/config"

run() { # N STEPS...: start, shoot the first settled frame, take the steps, then Esc and wait for the exit
  local n=$1 step what want x y w h
  shift
  win_start "$out/viewer-$n.log" "$model"
  local wid
  wid=$(xdotool search --name "sinew" | head -1)
  xdotool windowfocus "$wid" || true
  # The model plays, so the viewer never goes still: a few frames, so the window's size and
  # the panel's layout have settled.
  wait_frames 3
  shot "$out/settings-$n.png"
  for step in "$@"; do
    case $step in
      click:*) # click:NAME[:PATTERN]: click the centre of a logged widget, wait for the line it
        # leads to (if given); its new state shows two frames later
        what=${step#click:} want=''
        if [[ $what == *:* ]]; then want=${what#*:} what=${what%%:*}; fi
        read -r x y w h < <(grep "widget $what " "$out/viewer-$n.log" | tail -1 | awk '{print $4, $5, $6, $7}')
        click $((x + w / 2)) $((y + h / 2))
        if [ -n "$want" ]; then wait_log "$want"; fi
        wait_frames 2 ;;
      *=*) key "${step%%=*}" "${step#*=}" ;; # KEYSYM=ACTION
    esac
  done
  key Escape Quit
  wait_log '^sinew: settings saved to '
  win_wait_exit
}
run 1 3=SkinningSplit 'click:msaa-1:^sinew: MSAA 1x$'
run 2
printf '{ "skinning": ' >"$out/config/settings.json"
run 3
cat "$out"/viewer-*.log >"$out/viewer.log"
echo "window_settings: screenshots in $out"
