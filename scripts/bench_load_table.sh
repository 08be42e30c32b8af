#!/usr/bin/env bash
# The tables of `scripts/bench_load.sh --layouts` and `--draco` (see there): sinew's in-process
# import (`sinew bench load --json`, median of RUNS) against three.js's in-process GLTFLoader
# parse (median of RUNS; with DRACOLoader for Draco files), interleaved file by file, ROUNDS
# times; medians over the rounds, the ratio three.js / sinew (> 1: sinew is faster), MB/s of
# each, and the load average before and after.
# usage: scripts/bench_load_table.sh layouts [TRIANGLES] [RUNS] [ROUNDS]
#        scripts/bench_load_table.sh draco [RUNS] [ROUNDS]
set -euo pipefail
cd "$(dirname "$0")/.."
mode=$1; shift
cargo build --release --quiet
sinew=$PWD/target/release/sinew
work=${SINEW_BENCH_DIR:-/tmp/sinew-bench-load}
mkdir -p "$work"
files=()
if [ "$mode" = layouts ]; then
  tris=${1:-1000000}; runs=${2:-5}; rounds=${3:-3}
  for l in normals no-normals unindexed many-prims many-nodes sparse; do
    f="$work/big-$l-$tris.glb"
    [ -f "$f" ] || "$sinew" gen-big "$f" --triangles "$tris" --layout "$l" >/dev/null
    files+=("$f")
  done
else
  runs=${1:-5}; rounds=${2:-3}
  gt=${SINEW_GLTF_TRANSFORM_DIR:-/tmp/sinew-gltf-transform}
  if [ ! -x "$gt/node_modules/.bin/gltf-transform" ]; then
    mkdir -p "$gt"
    (cd "$gt" && npm install --no-audit --no-fund --loglevel=error @gltf-transform/cli@4.5.1 draco3dgltf@1.5.9)
  fi
  big="$work/big-normals-1000000.glb"
  [ -f "$big" ] || "$sinew" gen-big "$big" --layout normals >/dev/null
  for src in assets/sinew.glb ../shared/samples/gltf/CesiumMan.glb ../shared/samples/gltf/Fox.glb "$big"; do
    [ -f "$src" ] || continue
    d="$work/draco-$(basename "$src")"
    [ -f "$d" ] || "$gt/node_modules/.bin/gltf-transform" draco "$src" "$d" >/dev/null
    files+=("$src" "$d")
  done
  # The peers' three.js is installed by run.sh; the Draco driver uses that copy.
  ../shared/peers/run.sh load "${files[0]}" --runs 1 >/dev/null
fi
out=$(mktemp -d)
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
for r in $(seq "$rounds"); do
  for i in "${!files[@]}"; do
    f=${files[$i]}
    "$sinew" bench load "$f" --runs "$runs" --json > "$out/sinew-$i-$r.json"
    if [ "$mode" = draco ]; then
      node scripts/draco_peer.mjs "$f" --runs "$runs" > "$out/peer-$i-$r.json"
    else
      ../shared/peers/run.sh load "$f" --runs "$runs" > "$out/peer-$i-$r.json"
    fi
  done
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
python3 - "$out" "$rounds" "$load_before" "$load_after" "${files[@]}" <<'PY'
import json, os, statistics, sys
out, rounds, before, after, files = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5:]
print(f"load average before {before}, after {after}; medians of {rounds} rounds")
print("| file | MB | vertices | triangles | sinew import ms | three.js parse ms | three.js / sinew | sinew MB/s | three.js MB/s |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
for i, f in enumerate(files):
    s = [json.load(open(os.path.join(out, f"sinew-{i}-{r}.json"))) for r in range(1, rounds + 1)]
    p = [json.load(open(os.path.join(out, f"peer-{i}-{r}.json"))) for r in range(1, rounds + 1)]
    sm = statistics.median(x["total_ms"] for x in s)
    pm = statistics.median(x["ms_median"] for x in p)
    mb = s[0]["bytes"] / 1e6
    assert abs(p[0]["triangles"] - s[0]["triangles"]) < 1, (f, p[0]["triangles"], s[0]["triangles"])
    print(f"| {os.path.basename(f)} | {mb:.1f} | {s[0]['vertices']} | {s[0]['triangles']} | {sm:.1f} | {pm:.1f} | "
          f"{pm / sm:.2f} | {mb / (sm / 1e3):.0f} | {mb / (pm / 1e3):.0f} |")
PY
