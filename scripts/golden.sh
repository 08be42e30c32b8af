#!/usr/bin/env bash
# Records what sinew shows and writes, to prove a rearrangement changed nothing:
#   scripts/golden.sh record DIR [BIN]   headless renders (PNG), exports (PLY/OBJ), info/check JSON
#   scripts/golden.sh compare DIR_A DIR_B  byte-for-byte; lists every file that differs
# Printed times ("N ms") and the output folder are masked. BIN defaults to target/release/sinew. Models: the project's own assets, and the samples in
# ../shared/samples/gltf where that folder exists (it says so when it does not).
set -euo pipefail
cd "$(dirname "$0")/.."

record() {
  local out=$1 bin=${2:-target/release/sinew}
  mkdir -p "$out"
  local samples=../shared/samples/gltf
  local n=0
  run() { # NAME ARGS...: one output per case; stdout and the exit code go to NAME.txt
    local name=$1; shift
    local rc=0
    "$bin" "$@" >"$out/$name.txt" 2>&1 || rc=$?
    echo "exit $rc" >>"$out/$name.txt"
    # The output folder and measured times are not behaviour.
    sed -i -e "s|$out|OUT|g" -e 's/[0-9.]* ms/T ms/g' "$out/$name.txt"
    n=$((n + 1))
  }
  local models=(assets/sinew.glb assets/bend.glb assets/twist.glb assets/sinew-tentacle.glb)
  if [ -d "$samples" ]; then
    models+=("$samples/CesiumMan.glb" "$samples/Fox.glb" "$samples/RiggedSimple.glb" \
             "$samples/SimpleSkin.gltf" "$samples/MorphStressTest.gltf")
  else
    echo "golden.sh: no $samples; recording the project's own assets only"
  fi
  for m in "${models[@]}"; do
    local b; b=$(basename "${m%.*}")
    run "info-$b" info "$m" --json
    run "check-$b" check "$m" --json
    run "render-$b" render "$m" --out "$out/render-$b.png" --size 320x240
    run "render-$b-t07-dqs" render "$m" --out "$out/render-$b-t07-dqs.png" --size 320x240 --time 0.7 --skinning dqs
    run "render-$b-split-skel" render "$m" --out "$out/render-$b-split-skel.png" --size 400x240 --time 1.3 \
      --skinning split --skeleton --yaw 60 --pitch 10
    run "render-$b-blend" render "$m" --out "$out/render-$b-blend.png" --size 320x240 --time 0.4 \
      --skinning blend --dqs-blend 0.3 --no-grid
    run "render-$b-weights" render "$m" --out "$out/render-$b-weights.png" --size 320x240 --weights 1 --msaa 1
    run "export-$b-lbs" export "$m" --out "$out/export-$b-lbs.ply" --time 0.5
    run "export-$b-dqs" export "$m" --out "$out/export-$b-dqs.obj" --time 0.9 --skinning dqs
  done
  run render-sinew-clip1 render assets/sinew.glb --out "$out/render-sinew-clip1.png" --size 320x240 --clip 1 --time 0.6
  run render-sinew-blendclips render assets/sinew.glb --out "$out/render-sinew-blendclips.png" --size 320x240 \
    --clip 0 --blend 1:0.5 --time 0.3
  run export-sinew-blendclips export assets/sinew.glb --out "$out/export-sinew-blendclips.ply" --clip 0 --blend 1:0.4 --time 0.8
  run render-sinew-highlight render assets/sinew.glb --out "$out/render-sinew-highlight.png" --size 320x240 --highlight-finding 0
  if [ -d "$samples" ]; then
    run render-fox-run render "$samples/Fox.glb" --out "$out/render-fox-run.png" --size 320x240 --clip Run --time 0.2 --distance 300
    run export-fox-walk export "$samples/Fox.glb" --out "$out/export-fox-walk.ply" --clip Walk --time 0.33
  fi
  run mb-default metaballs --out "$out/mb-default.png" --size 320x240
  run mb-gpu metaballs --gpu --out "$out/mb-gpu.png" --size 320x240 --time 1.5 --res 48
  run mb-csg metaballs --out "$out/mb-csg.png" --size 320x240 --csg subtract-torus --kernel wyvill --blobs 20 --flat
  run mb-wire metaballs --out "$out/mb-wire.png" --size 320x240 --wireframe --seed 3 --time 2
  run mb-export metaballs --export "$out/mb-export.obj" --res 40 --time 0.5 --kernel three
  run mb-export-gpu metaballs --gpu --export "$out/mb-export-gpu.ply" --res 40 --time 0.5
  run bad-file info ../shared/samples/invalid/does-not-exist.gltf
  echo "golden.sh: recorded $n cases in $out"
}

compare() {
  local a=$1 b=$2 bad=0
  for f in "$a"/*; do
    local name; name=$(basename "$f")
    if [ ! -e "$b/$name" ]; then echo "only in $a: $name"; bad=1
    elif ! cmp -s "$f" "$b/$name"; then echo "differs: $name"; bad=1; fi
  done
  for f in "$b"/*; do [ -e "$a/$(basename "$f")" ] || { echo "only in $b: $(basename "$f")"; bad=1; }; done
  [ $bad = 0 ] && echo "golden.sh: $(ls "$a" | wc -l) files identical"
  return $bad
}

case "${1:-}" in
  record) shift; record "$@" ;;
  compare) shift; compare "$@" ;;
  *) echo "usage: scripts/golden.sh record DIR [BIN] | compare DIR_A DIR_B" >&2; exit 2 ;;
esac
