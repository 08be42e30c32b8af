#!/usr/bin/env bash
# Quiet-machine figures for the closing note (run from /work/main after CI).
set -u
cd "$(dirname "$0")/.."
export XDG_RUNTIME_DIR=$(mktemp -d)
S=target/release/sinew
echo "== load $(cut -d' ' -f1-3 /proc/loadavg) $(date -u +%H:%M)"
[ -f /tmp/un.glb ] || $S gen-big /tmp/un.glb --layout unindexed >/dev/null
[ -f /tmp/nn.glb ] || $S gen-big /tmp/nn.glb --layout no-normals >/dev/null
for i in 1 2 3; do /usr/bin/time -f "check unindexed: %e s wall, %U user" $S check /tmp/un.glb >/dev/null; done
for i in 1 2 3; do /usr/bin/time -f "check indexed, no normals: %e s wall, %U user" $S check /tmp/nn.glb >/dev/null; done
echo "== springs (60 FPS by default: two 1/120 s steps a frame)"; for i in 1 2 3; do $S bench springs --json; done
echo "== springs, colliders where no chain's bound skips one"; for i in 1 2 3; do $S bench springs --collider-layout near --no-exact --json; done
echo "== springs at 120 FPS (one step a frame)"; $S bench springs --fps 120 --no-exact --json
echo "== ghosts"; $S bench skin --model assets/sinew.glb --ghosts 8 --frames 30 2>&1 | grep -i -E "ghost|LBS [0-9]"
echo "== ik"; $S bench ik 2>&1 | tail -12
for i in 1 2 3; do $S bench ik 2>&1 | grep -E "two-bone|crowd"; done
echo "== ibl"; $S bench ibl --runs 9
echo "== load $(cut -d' ' -f1-3 /proc/loadavg) $(date -u +%H:%M)"
