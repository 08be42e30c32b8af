#!/usr/bin/env bash
# Side by side in one run: `sinew bench metaballs` (CPU, 1 and 2 threads, and the GPU path)
# against the peers in ../shared/peers on the same benchmark scene: three.js MarchingCubes
# (whole frame, field and polygonize), VTK Flying Edges / VTK marching cubes / PyMCubes and
# scikit-image (marching cubes alone on the same field). Prints markdown tables with ratios.
# usage: scripts/bench_mc.sh [FRAMES]   (needs node/npm and python3 for the peers)
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-200}
peers=../shared/peers
cargo build --release --quiet
out=$(mktemp -d)
bin=target/release/sinew
for res in 28 64 128 256; do
  for blobs in 10 20 50; do
    for t in 1 2; do
      $bin bench metaballs --res $res --blobs $blobs --threads $t --frames "$frames" --json > "$out/sinew-$res-$blobs-$t.json"
    done
    $bin bench metaballs --res $res --blobs $blobs --gpu --frames 20 --json > "$out/gpu-$res-$blobs.json" 2>/dev/null || echo '{}' > "$out/gpu-$res-$blobs.json"
  done
done
"$peers/run.sh" mc --res 28,64,128 --blobs 10,20,50 --frames "$frames" --out "$out/three.json" > "$out/three.log"
"$peers/run.sh" fe --res 64 128 256 --blobs 10 20 50 --runs 7 --out "$out/fe.json" > "$out/fe.log"
"$peers/run.sh" skimage --res 64,128,256 --blobs 10,20,50 --runs 7 --out "$out/sk.json" > "$out/sk.log"
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
load = lambda f: json.load(open(os.path.join(out, f)))
three = {(r["res"], r["blobs"]): r for r in load("three.json")["results"]}
fe = {(r["res"], r["blobs"]): r for r in load("fe.json")["results"]}
sk = {(r["res"], r["blobs"]): r for r in load("sk.json")["results"]}
s = lambda res, b, t: load(f"sinew-{res}-{b}-{t}.json")
print("### Whole frame vs three.js MarchingCubes (ms per frame, median; field / polygonize)\n")
print("| res | blobs | three.js | sinew 1 thread | speed-up | sinew 2 threads | speed-up | triangles t=0 (both) |")
print("|---:|---:|---|---|---:|---|---:|---:|")
for (res, b), p in sorted(three.items()):
    a, c = s(res, b, 1), s(res, b, 2)
    assert a["triangles_t0"] == p["triangles_t0"], (res, b, a["triangles_t0"], p["triangles_t0"])
    print(f"| {res} | {b} | {p['ms_median']:.3f} ({p['ms_field_median']:.3f} / {p['ms_polygonize_median']:.3f}) "
          f"| {a['ms_median']:.3f} ({a['ms_field_median']:.3f} / {a['ms_polygonize_median']:.3f}) | {p['ms_median']/a['ms_median']:.1f}x "
          f"| {c['ms_median']:.3f} ({c['ms_field_median']:.3f} / {c['ms_polygonize_median']:.3f}) | {p['ms_median']/c['ms_median']:.1f}x | {a['triangles_t0']} |")
print("\n### Polygonize alone vs Flying Edges, VTK marching cubes, PyMCubes, scikit-image (ms, median; all single-threaded)\n")
print("| res | blobs | Flying Edges | VTK MC | PyMCubes | skimage | sinew 1 thread | FE / sinew | sinew 2 threads: whole frame | ÷ FE polygonize |")
print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
for (res, b), f in sorted(fe.items()):
    a, c = s(res, b, 1), s(res, b, 2)
    fem = f["flying_edges"]["ms_median"]
    print(f"| {res} | {b} | {fem:.3f} | {f['vtk_marching_cubes']['ms_median']:.2f} | {f['pymcubes']['ms_median']:.2f} | {sk[(res, b)]['ms_mc_median']:.2f} "
          f"| {a['ms_polygonize_median']:.3f} | {fem/a['ms_polygonize_median']:.2f}x | {c['ms_median']:.3f} | {c['ms_median']/fem:.2f} |")
print("\n### GPU compute path (adapter in the path column) beside the CPU path (ms per frame, median)\n")
print("| res | blobs | path | GPU whole frame | GPU field | GPU polygonize | triangles t=0 | CPU 2 threads |")
print("|---:|---:|---|---:|---:|---:|---:|---:|")
for res in [28, 64, 128, 256]:
    for b in [10, 20, 50]:
        g = load(f"gpu-{res}-{b}.json")
        if not g:
            continue
        print(f"| {res} | {b} | {g['path']} | {g['ms_median']:.2f} | {g['ms_field_median']:.2f} | {g['ms_polygonize_median']:.2f} | {g['triangles_t0']} | {s(res, b, 2)['ms_median']:.3f} |")
PY
echo "raw JSON in $out"
