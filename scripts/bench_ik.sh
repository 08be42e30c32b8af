#!/usr/bin/env bash
# Side by side in one run: three.js CCDIKSolver (../shared/peers/run.sh ik) and `sinew bench ik` on
# the same cases (the peer dumps them; sinew reads that file), then the ratios.
# usage: scripts/bench_ik.sh [PEERS_RUN_SH]   (default ../shared/peers/run.sh)
# SINEW_BEFORE=path/to/older/sinew also runs that build on the same cases, in the same run, for
# before/after figures side by side. SINEW_SEED picks the second target set's seed.
set -euo pipefail
cd "$(dirname "$0")/.."
peer=${1:-../shared/peers/run.sh}
cargo build --release --quiet
out=$(mktemp -d)
"$peer" ik --targets 1000 --out "$out/peer.json" --dump-cases "$out/cases.json"
target/release/sinew bench ik --cases "$out/cases.json" --json > "$out/sinew.json"
# A second target set on the same chains (sinew's own seed), so the figures are not the peer's
# targets' alone; its ratios are to three.js's time on the peer's targets.
target/release/sinew bench ik --seed "${SINEW_SEED:-20261217}" --json > "$out/second.json"
if [ -n "${SINEW_BEFORE:-}" ]; then
    "$SINEW_BEFORE" bench ik --cases "$out/cases.json" --json > "$out/before.json"
fi
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
peer = json.load(open(f"{out}/peer.json"))["results"]
ours = json.load(open(f"{out}/sinew.json"))
p64 = {r["chain"]: r for r in peer if r["iterations"] == 64}
print("three.js CCDIKSolver, 64 iterations:")
for c, r in p64.items():
    print(f"  {c:<11} {r['us_per_solve_median']:8.2f} µs  within 1e-3 {100*r['converged_1e3']:5.1f}%  max {r['err_max']:.1e}")
print("sinew:")
for r in ours["chains"]:
    ratio = p64[r["chain"]]["us_per_solve_median"] * 1000 / r["ns_per_solve_median"]
    print(f"  {r['chain']:<11} {r['solver']:<9} {r['ns_per_solve_median']/1000:8.3f} µs  within 1e-4 {100*r['within_1e4']:5.1f}%"
          f"  max {r['err_max']:.1e}  {ratio:6.1f}× three.js's time")
c = ours["crowd"]
print(f"crowd: {c['characters']} characters × 4 two-bone + look-at: {c['ms_1_thread']:.3f} ms (1 thread), {c['ms_2_threads']:.3f} ms (2 threads)"
      + (f"; one character at a time {c['scalar_ms_1_thread']:.3f} ms (1 thread)" if "scalar_ms_1_thread" in c else ""))
second = json.load(open(f"{out}/second.json"))
print("sinew, second target set (bench ik --seed):")
for r in second["chains"]:
    ratio = p64[r["chain"]]["us_per_solve_median"] * 1000 / r["ns_per_solve_median"]
    print(f"  {r['chain']:<11} {r['solver']:<9} {r['ns_per_solve_median']/1000:8.3f} µs  within 1e-4 {100*r['within_1e4']:5.1f}%"
          f"  max {r['err_max']:.1e}  {ratio:6.1f}× three.js's time")
try:
    before = json.load(open(f"{out}/before.json"))
except FileNotFoundError:
    before = None
if before:
    print("before (SINEW_BEFORE, same cases, same run):")
    for r in before["chains"]:
        ratio = p64[r["chain"]]["us_per_solve_median"] * 1000 / r["ns_per_solve_median"]
        print(f"  {r['chain']:<11} {r['solver']:<9} {r['ns_per_solve_median']/1000:8.3f} µs  within 1e-4 {100*r['within_1e4']:5.1f}%"
              f"  max {r['err_max']:.1e}  {ratio:6.1f}× three.js's time")
    c = before["crowd"]
    print(f"  crowd: {c['ms_1_thread']:.3f} ms (1 thread), {c['ms_2_threads']:.3f} ms (2 threads)")
print(f"(JSON in {out})")
PY
