#!/usr/bin/env bash
# #21's whole-frame goal: today's frame (e9c8ec0, before #21) against the PBR frame with IBL
# (studio) and the shadow, alternating, same adapter.
set -u
cd "$(dirname "$0")/.."
export XDG_RUNTIME_DIR=$(mktemp -d)
OLD=${SINEW_BEFORE:?set SINEW_BEFORE to a build from before #21, e.g. e9c8ec0}; NEW=target/release/sinew
C=../shared/samples/gltf/CesiumMan.glb; F=../shared/samples/gltf/Fox.glb
echo "== load $(cut -d' ' -f1-3 /proc/loadavg) $(date -u +%H:%M)"
for r in 1 2; do
  echo "old CesiumMan: $($OLD bench skin --model $C --frames 20 2>&1 | grep -oE 'LBS [0-9.]+ ms/frame' | head -1)"
  echo "new CesiumMan env+shadow: $($NEW bench skin --model $C --env studio --frames 20 2>&1 | grep -oE 'LBS [0-9.]+ ms/frame' | head -1)"
done
for r in 1; do
  echo "old Fox x100: $($OLD bench skin --model $F --instances 100 --frames 8 2>&1 | grep -oE 'LBS [0-9.]+ ms/frame' | head -1)"
  echo "new Fox x100 env+shadow: $($NEW bench skin --model $F --instances 100 --env studio --frames 8 2>&1 | grep -oE 'LBS [0-9.]+ ms/frame' | head -1)"
done
echo "== load $(cut -d' ' -f1-3 /proc/loadavg) $(date -u +%H:%M)"
