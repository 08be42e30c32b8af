#!/usr/bin/env bash
# The Metaballs panel in a real window under Xvfb, driven by real mouse events: opens
# `sinew --scene metaballs`, pauses the blobs with the panel's checkbox, then drags the
# "blobs" and "resolution" sliders, taking a screenshot after each step. The viewer prints
# where its controls are (SINEW_LOG_WIDGETS=1), so nothing here depends on the layout.
# Writes mb-*.png and viewer.log into OUT_DIR; tests/window.rs checks the pictures.
#
# The default character keeps playing behind the metaballs scene, so the viewer never goes
# still here: each step waits for the viewer to take the input and then for two frames, the
# one that applies it (the panel runs before the surface is made) and the one that shows the
# panel's new state (the viewer draws one more frame after the surface changes).
#
# usage: scripts/window_metaballs.sh SINEW_BINARY OUT_DIR
set -euo pipefail
source "$(dirname "$0")/window_lib.sh"
win_init window_metaballs "$(realpath "$1")"
out=$(mkdir -p "$2" && realpath "$2")
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
rm -f "$out"/mb-*.png "$out/viewer.log" "$out/slice-rect.txt"

win_start "$out/viewer.log" --scene metaballs
WIN_AT=0
wait_log '^sinew: widget gpu '
# "sinew: widget NAME X Y W H" -> the rectangle of a control (its slider's rail is the first
# 100 points of a slider's rectangle).
widget() { grep "widget $1 " "$out/viewer.log" | head -1 | awk '{print $4, $5, $6, $7}'; }
read -r px py pw ph <<<"$(widget pause)"
read -r bx by bw bh <<<"$(widget blobs)"
read -r rx ry rw rh <<<"$(widget resolution)"
settle() { wait_frames 2; }
wait_frames 3
shot "$out/mb-moving-a.png"
# The blobs move on the wall clock: a time, then a frame drawn after it.
sleep 0.8
mark
wait_frames 1
shot "$out/mb-moving-b.png"
# Pause the blobs with the checkbox.
click $((px + 8)) $((py + ph / 2))
settle
shot "$out/mb-paused-a.png"
# What is checked is that time passing no longer moves them: nothing to wait for but time.
sleep 0.8
mark
wait_frames 1
shot "$out/mb-paused-b.png"
# A slider dragged along its rail through the x offsets given, then released.
slide() { # Y X0 X1 X2 ...
  local y=$1 x
  shift
  point "$1" "$y"
  press
  wait_frames 1
  shift
  for x in "$@"; do
    point "$x" "$y"
    wait_frames 1
  done
  release
  settle
}
# The blobs slider to its left end (1 blob).
slide $((by + bh / 2)) $((bx + 30)) $((bx + 24)) $((bx + 16)) $((bx + 8)) $((bx + 2))
shot "$out/mb-one-blob.png"
# The resolution slider down to its left end (16 points per axis: visibly faceted).
slide $((ry + rh / 2)) $((rx + 30)) $((rx + 20)) $((rx + 10)) $((rx + 4)) $((rx + 1))
shot "$out/mb-coarse.png"
# Switch the same field to the GPU path (compute passes, drawn indirectly).
read -r gx gy gw gh <<<"$(widget gpu)"
click $((gx + gw / 2)) $((gy + gh / 2))
settle
shot "$out/mb-gpu.png"
# The slice view: marching squares on a z-slice, drawn in the panel below the checkbox. First
# the blobs slider back to its right end, so slices cut many blobs wherever they were paused.
slide $((by + bh / 2)) $((bx + 2)) $((bx + 30)) $((bx + 60)) $((bx + 90)) $((bx + 99))
read -r sx sy sw sh <<<"$(widget slice)"
click $((sx + 8)) $((sy + sh / 2))
settle
shot "$out/mb-slice.png"
echo "slice $sx $sy $sw $sh" >"$out/slice-rect.txt"
# Where the paused blob sits depends on when it was paused, so sweep the slice's z slider (the
# row under the checkbox; its rail is the first 100 px) and shoot each: one of them cuts the blob.
zy=$((sy + sh + 14)) zx=$((sx + 50))
for k in 1 2 3 4 5; do
  to=$((sx + 8 + (k - 1) * 21))
  slide "$zy" "$zx" $((zx + (to - zx) / 3)) $((zx + (to - zx) * 2 / 3)) "$to"
  zx=$to
  shot "$out/mb-slice-$k.png"
done
kill -0 "$WIN_PID" 2>/dev/null || win_fail "the viewer died during the test"
echo "window_metaballs: screenshots in $out"
