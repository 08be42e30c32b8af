#!/usr/bin/env bash
# `sinew --watch` in a real window under Xvfb: the viewer opens a copy of the tentacle, is
# paused, and the file is then overwritten, first with another model and then with garbage.
# Writes watch-a.png (before), watch-b.png (after the new model), watch-c.png (after the
# broken file), then, playing again, watch-d.png after a 1 000 000-triangle file that loads on a
# worker thread, and viewer.log into OUT_DIR. tests/window.rs checks them.
#
# usage: scripts/window_watch.sh SINEW_BINARY OUT_DIR FIRST.glb SECOND.glb
set -euo pipefail
bin=$(realpath "$1")
out=$(mkdir -p "$2" && realpath "$2")
first=$(realpath "$3"); second=$(realpath "$4")
for tool in xvfb-run import xdotool; do
  command -v "$tool" >/dev/null || { echo "window_watch: $tool is missing" >&2; exit 3; }
done
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
rm -f "$out"/watch-*.png "$out/viewer.log"
cp "$first" "$out/model.glb"
# A 1 000 000-triangle model for the last step (made before the viewer starts).
"$bin" gen-big "$out/big.glb" --triangles 1000000 >/dev/null

xvfb-run -a -s "-screen 0 1280x800x24" bash -s "$bin" "$out" "$second" <<'INNER'
set -euo pipefail
bin=$1; out=$2; second=$3
cd "$out"
SINEW_LOG_WIDGETS=1 "$bin" --watch model.glb >"$out/viewer.log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
alive() { kill -0 $pid 2>/dev/null || { echo "viewer died ($1):"; cat "$out/viewer.log"; exit 1; }; }
for _ in $(seq 1 120); do
  grep -q "first frame presented" "$out/viewer.log" 2>/dev/null && break
  alive "before its first frame"
  sleep 0.5
done
sleep 1.5
# Bare Xvfb has no window manager to hand the window focus: give it directly.
wid=$(xdotool search --name "sinew" | head -1)
xdotool windowfocus "$wid" || true
xdotool key space
sleep 1.5
import -window root "$out/watch-a.png"
# Overwrite in place with another model: the viewer reloads it.
cp "$second" "$out/model.glb"
for _ in $(seq 1 40); do grep -q "sinew: reloaded" "$out/viewer.log" && break; sleep 0.25; done
sleep 1.0
import -window root "$out/watch-b.png"
alive "after the reload"
# Overwrite with garbage: refused, the banner shows, the last good model stays.
printf 'not a glTF file at all' > "$out/model.glb"
for _ in $(seq 1 40); do grep -q "sinew: refused reload" "$out/viewer.log" && break; sleep 0.25; done
sleep 1.0
import -window root "$out/watch-c.png"
alive "after the refused reload"
# Playing again, then a large file: it loads on a worker thread while frames keep coming.
xdotool key space
sleep 0.5
cp "$out/big.glb" "$out/model.glb"
for _ in $(seq 1 120); do [ "$(grep -c "sinew: reloaded" "$out/viewer.log")" -ge 2 ] && break; sleep 0.25; done
sleep 1.0
import -window root "$out/watch-d.png"
alive "after loading the large file"
INNER
echo "window_watch: screenshots in $out"
