#!/usr/bin/env bash
# Side by side in one run: `sinew info FILE` as a whole process (start, import, print, exit)
# against three.js GLTFLoader's in-process parse of the same file (../shared/peers, file read +
# parse, median of its runs), then `sinew bench load FILE` for the importer's stage split.
# usage: scripts/bench_load.sh [FILE] [RUNS] [ROUNDS]
#   FILE defaults to /tmp/sinew-big.glb, made by `sinew gen-big` (1 000 000 triangles) if absent.
#   Each round: RUNS `sinew info` processes, then the peer with --runs RUNS; medians per round.
# usage: scripts/bench_load.sh --layouts [TRIANGLES] [RUNS] [ROUNDS]
#   Every `sinew gen-big --layout` (normals, no-normals, unindexed, many-prims, many-nodes,
#   sparse): `sinew bench load FILE` (in-process import, median of RUNS) against three.js
#   GLTFLoader's in-process parse (median of RUNS), interleaved per round; the table gives the
#   medians over the rounds.
# usage: scripts/bench_load.sh --draco [RUNS] [ROUNDS]
#   KHR_draco_mesh_compression files made by glTF-Transform (`gltf-transform draco`, defaults)
#   from the character, CesiumMan, Fox and the 1 000 000-triangle tentacle: `sinew bench load`
#   against three.js GLTFLoader + DRACOLoader (scripts/draco_peer.mjs), the uncompressed
#   originals beside them.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = --layouts ] || [ "${1:-}" = --draco ]; then
  mode=${1#--}
  shift
  exec bash scripts/bench_load_table.sh "$mode" "$@"
fi
file=${1:-/tmp/sinew-big.glb}
runs=${2:-5}
rounds=${3:-3}
cargo build --release --quiet
sinew=target/release/sinew
[ -f "$file" ] || "$sinew" gen-big "$file" >/dev/null
bytes=$(stat -c %s "$file")
out=$(mktemp -d)
for r in $(seq "$rounds"); do
  for i in $(seq "$runs"); do
    t0=$(date +%s%N)
    "$sinew" info "$file" >/dev/null
    t1=$(date +%s%N)
    echo $(( (t1 - t0) / 1000 )) >> "$out/sinew-$r.txt"
  done
  ../shared/peers/run.sh load "$file" --runs "$runs" > "$out/peer-$r.json"
done
"$sinew" bench load "$file" --runs "$runs" --json > "$out/bench.json"
python3 - "$out" "$rounds" "$bytes" <<'PY'
import json, os, statistics, sys
out, rounds, size = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
print(f"file size {size} bytes ({size/1e6:.1f} MB)")
print(f"{'round':>5} | {'sinew info ms (whole process)':>29} | {'three.js parse ms':>17} | {'three.js / sinew':>16} | {'sinew MB/s':>10}")
for r in range(1, rounds + 1):
    s = statistics.median(int(x) / 1e3 for x in open(os.path.join(out, f"sinew-{r}.txt")))
    p = json.load(open(os.path.join(out, f"peer-{r}.json")))["ms_median"]
    print(f"{r:>5} | {s:29.1f} | {p:17.1f} | {p / s:16.2f} | {size / 1e6 / (s / 1e3):10.0f}")
b = json.load(open(os.path.join(out, "bench.json")))
stages = ["read", "parse", "validate", "buffers", "extensions", "decode", "normals", "images", "scene"]
print(f"sinew bench load: import {b['total_ms']:.1f} ms (median of {b['runs']}), {b['mb_per_s']:.0f} MB/s; "
      + ", ".join(f"{k} {b[k + '_ms']:.1f}" for k in stages))
PY
