#!/usr/bin/env bash
# `sinew --watch` in a real window under Xvfb: the viewer opens a copy of the tentacle, is
# paused, and the file is then overwritten, first with another model and then with garbage.
# Writes watch-a.png (before), watch-b.png (after the new model), watch-c.png (after the
# broken file), then, playing again, watch-d.png after a 1 000 000-triangle file that loads on a
# worker thread, and viewer.log into OUT_DIR. tests/window.rs checks them.
#
# Each shot waits for the viewer's own word that the file was (re)loaded or refused and then
# for a frame drawn after it: a fixed pause here once took watch-d before the large model's
# first frame, which takes seconds on a software GPU with other builds sharing the CPU.
#
# usage: scripts/window_watch.sh SINEW_BINARY OUT_DIR FIRST.glb SECOND.glb
set -euo pipefail
source "$(dirname "$0")/window_lib.sh"
win_init window_watch "$(realpath "$1")"
out=$(mkdir -p "$2" && realpath "$2")
first=$(realpath "$3") second=$(realpath "$4")
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
rm -f "$out"/watch-*.png "$out/viewer.log"
cp "$first" "$out/model.glb"
# A 1 000 000-triangle model for the last step (made before the viewer starts).
"$WIN_BIN" gen-big "$out/big.glb" --triangles 1000000 >/dev/null
cd "$out"

win_start "$out/viewer.log" --watch model.glb
# Bare Xvfb has no window manager to hand the window focus: give it directly.
wid=$(xdotool search --name "sinew" | head -1)
xdotool windowfocus "$wid" || true
key space PlayPause
wait_still
shot "$out/watch-a.png"
# Overwrite in place with another model: the viewer reloads it.
mark
cp "$second" "$out/model.glb"
wait_log '^sinew: reloaded '
wait_still
shot "$out/watch-b.png"
# Overwrite with garbage: refused, the banner shows, the last good model stays.
mark
printf 'not a glTF file at all' >"$out/model.glb"
wait_log '^sinew: refused reload '
wait_still
shot "$out/watch-c.png"
# Playing again, then a large file: it loads on a worker thread while frames keep coming.
key space PlayPause
wait_frames 2
mark
cp "$out/big.glb" "$out/model.glb"
wait_log '^sinew: reloaded '
# Playing, so never still: the first frame after the reload is the large model's.
wait_frames 1
shot "$out/watch-d.png"
kill -0 "$WIN_PID" 2>/dev/null || win_fail "the viewer died after loading the large file"
echo "window_watch: screenshots in $out"
