#!/usr/bin/env bash
# Compares two builds' `sinew check --json` (findings, counts, messages with their worst
# triangles and times) on the generated rigs, the project's assets, the shared samples and a
# 1 000 000-triangle file: the pose loop's rewrites must not change a finding.
#   scripts/check_compare.sh OLD_BINARY [NEW_BINARY (default target/release/sinew)]
set -euo pipefail
old=${1:?old binary}
new=${2:-target/release/sinew}
dir=$(mktemp -d)
SINEW_RIGS_DIR=$dir cargo test --release --test check write_rigs_for_comparison -- --ignored -q >/dev/null
"$new" gen-big "$dir/big.glb" >/dev/null
files=("$dir"/*.glb assets/*.glb)
for s in CesiumMan.glb Fox.glb RiggedSimple.glb SimpleSkin.gltf MorphStressTest.gltf; do
    [ -f "../shared/samples/gltf/$s" ] && files+=("../shared/samples/gltf/$s")
done
fail=0
for f in "${files[@]}"; do
    a=$("$old" check "$f" --json 2>/dev/null || true)
    b=$("$new" check "$f" --json 2>/dev/null || true)
    if [ "$a" == "$b" ]; then
        echo "same  $(echo "$b" | grep -c '"code"') finding(s)  $f"
    else
        echo "DIFF  $f"; diff <(echo "$a") <(echo "$b") | head -20; fail=1
    fi
done
rm -rf "$dir"
exit $fail
