#!/usr/bin/env bash
# Side by side in one run: `sinew bench crowd` (Fox, clip Walk; --blend: every odd instance
# crossfading Walk → Run) against three.js AnimationMixer (the peer in ../shared/peers; "full"
# = sample + world + bone matrices, the like-for-like figure) for 1, 10, 100 and 1000
# instances. Prints a markdown table: CPU ms per frame and the speed-up over three.js, and the
# headless frame time of one instanced draw against one draw per instance (same run).
# usage: scripts/bench_crowd.sh [CPU_FRAMES] [RENDER_FRAMES]   (needs node/npm for the peer)
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-300}
render_frames=${2:-5}
peers=../shared/peers
fox=../shared/samples/gltf/Fox.glb
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
cargo build --release --quiet
out=$(mktemp -d)
# Two threads only where a crowd uses them (at least 256 instances per thread).
for k in 1 10 100 1000; do
  threads=(1); [ $k -ge 512 ] && threads=(1 2)
  for t in "${threads[@]}"; do
    target/release/sinew bench crowd --model "$fox" --clip Walk --instances $k --threads $t --blend \
      --frames "$frames" --render-frames "$render_frames" --json > "$out/sinew-$k-$t.json"
  done
done
"$peers/run.sh" anim --models Fox --k 1,10,100,1000 --frames 100 --out "$out/threejs.json" > "$out/threejs.log"
python3 - "$out" <<'PY'
import json, sys, os
out = sys.argv[1]
peer = {r["K"]: r for r in json.load(open(os.path.join(out, "threejs.json")))["results"] if r["model"] == "Fox"}
first = json.load(open(os.path.join(out, "sinew-1-1.json")))
print(f"Fox ({first['clip']}, {first['joints']} joints); crossfades into {first['blend_clip']} on half; frames on {first['adapter']} at {first['width']}x{first['height']}\n")
print("| N | threads | sinew CPU ms | with crossfades ms | three.js full ms | speed-up | speed-up (crossfades) | frame ms (1 instanced draw) | drawing ms: instanced / one draw per instance | CPU side of drawing ms: instanced / per instance | draw calls |")
print("|---:|---:|---:|---:|---:|---:|---:|---:|---|---|---|")
for k in [1, 10, 100, 1000]:
    p = peer[k]["full"]["ms_median"]
    for t in [1, 2]:
        f = os.path.join(out, f"sinew-{k}-{t}.json")
        if not os.path.exists(f):
            continue
        s = json.load(open(f))
        c, b = s["cpu_ms_median"], s["blend_cpu_ms_median"]
        print(f"| {k} | {s['threads_used']} | {c:.4f} | {b:.4f} | {p:.4f} | {p / c:.1f}x | {p / b:.1f}x | {s['frame_ms_median']:.2f} | "
              f"{s['draw_ms_median']:.2f} / {s['separate_draw_ms_median']:.2f} | "
              f"{s['submit_ms_median']:.3f} / {s['separate_submit_ms_median']:.3f} | {s['draw_calls']} / {s['separate_draw_calls']} |")
PY
