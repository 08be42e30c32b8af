#!/usr/bin/env bash
# Side by side in one run: `sinew bench anim` against three.js AnimationMixer (the peer in
# ../shared/peers, "full" = sample + world + bone matrices, the like-for-like figure).
# Prints a table of ms/frame, joints/s and the speed-up over three.js.
# usage: scripts/bench_anim.sh [FRAMES]   (needs node/npm for the peer)
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-300}
peers=../shared/peers
samples=../shared/samples/gltf
cargo build --release --quiet
out=$(mktemp -d)
for model in Fox CesiumMan; do
  clip=(); [ "$model" = Fox ] && clip=(--clip Walk)   # the clip the peer plays
  for k in 100 1000; do
    for t in 1 2; do
      target/release/sinew bench anim --model "$samples/$model.glb" "${clip[@]}" --instances $k --threads $t --frames "$frames" --json > "$out/sinew-$model-$k-$t.json"
    done
  done
done
"$peers/run.sh" anim --models Fox,CesiumMan --k 100,1000 --out "$out/threejs.json" > "$out/threejs.log"
python3 - "$out" <<'PY'
import json, sys, glob, os
out = sys.argv[1]
peer = {(r["model"], r["K"]): r for r in json.load(open(os.path.join(out, "threejs.json")))["results"]}
print(f"{'model':10} {'clip':7} {'N':>5} {'threads':>7} | {'sinew ms':>9} {'p10':>7} {'p90':>7} {'M joints/s':>10} | {'three.js full ms':>16} | {'speed-up':>8}")
for model in ["Fox", "CesiumMan"]:
    for k in [100, 1000]:
        p = peer[(model, k)]["full"]["ms_median"]
        for t in [1, 2]:
            s = json.load(open(os.path.join(out, f"sinew-{model}-{k}-{t}.json")))
            print(f"{model:10} {s['clip'][:7]:7} {k:>5} {t:>7} | {s['ms_median']:9.3f} {s['ms_p10']:7.3f} {s['ms_p90']:7.3f} {s['joints_per_second']/1e6:10.1f} | {p:16.3f} | {p/s['ms_median']:7.1f}x")
PY
