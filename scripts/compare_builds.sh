#!/usr/bin/env bash
# Side by side, in one run: the README's performance figures (anim, crowd CPU, metaballs,
# load, check) for two builds of sinew, alternating OLD and NEW each round so both see the
# same machine state. Prints one line per figure: old, new, new/old (medians over the rounds).
#
# usage: scripts/compare_builds.sh OLD_BINARY NEW_BINARY [ROUNDS]
set -euo pipefail
old=$1 new=$2 rounds=${3:-3}
cd "$(dirname "$0")/.."
big=$(mktemp -d)/big.glb
"$new" gen-big "$big" >/dev/null
fox=../shared/samples/gltf/Fox.glb
[ -f "$fox" ] || fox=assets/sinew.glb
declare -A figures=(
  [anim_ms]="bench anim --model $fox --instances 1000 --threads 1 --frames 300 --json|ms_median"
  [crowd_cpu_ms]="bench crowd --model $fox --instances 1000 --threads 1 --frames 200 --render-frames 2 --size 320x240 --json|cpu_ms_median"
  [metaballs_ms]="bench metaballs --res 64 --blobs 20 --frames 60 --json|ms_median"
  [load_ms]="bench load $big --runs 5 --json|total_ms"
)
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
json_field() { python3 -c "import json,sys; print(json.load(sys.stdin)[sys.argv[1]])" "$1"; }
declare -A results
for r in $(seq 1 "$rounds"); do
  for name in "${!figures[@]}"; do
    IFS='|' read -r args field <<<"${figures[$name]}"
    for which in old new; do
      bin=${!which}
      # shellcheck disable=SC2086
      v=$("$bin" $args 2>/dev/null | json_field "$field")
      results[$name.$which]+="$v "
    done
  done
  for which in old new; do
    bin=${!which}
    t0=$(date +%s.%N); "$bin" check "$big" --json >/dev/null || true; t1=$(date +%s.%N)
    results[check_s.$which]+="$(echo "$t1 - $t0" | bc) "
  done
done
printf '%-14s %12s %12s %8s\n' figure old new new/old
for name in anim_ms crowd_cpu_ms metaballs_ms load_ms check_s; do
  o=$(tr ' ' '\n' <<<"${results[$name.old]}" | grep . | median)
  n=$(tr ' ' '\n' <<<"${results[$name.new]}" | grep . | median)
  printf '%-14s %12.4f %12.4f %8.3f\n' "$name" "$o" "$n" "$(echo "$n / $o" | bc -l)"
done
