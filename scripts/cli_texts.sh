#!/usr/bin/env bash
# Records what the command line itself prints, to prove a rearrangement of src/cli changed nothing:
#   scripts/cli_texts.sh record DIR [BIN]   every --help / -h text, `help X`, --version, and usage and
#                                           input errors (stdout, stderr and the exit code, one file each)
#   scripts/cli_texts.sh compare DIR_A DIR_B  byte-for-byte (the same as golden.sh compare)
# BIN defaults to target/release/sinew. Needs no GPU: no case renders.
set -euo pipefail
cd "$(dirname "$0")/.."

record() {
  local out=$1 bin=${2:-target/release/sinew} n=0
  mkdir -p "$out"
  local tmp; tmp=$(mktemp -d)
  # clap's usage lines name the program as it was called: run every binary as `sinew`.
  mkdir "$tmp/bin" && cp "$bin" "$tmp/bin/sinew" && bin=$tmp/bin/sinew
  case_() { # NAME ARGS...: stdout, stderr and the exit code of one run, in NAME.txt
    local name=$1; shift
    local rc=0
    "$bin" "$@" >"$tmp/stdout" 2>"$tmp/stderr" </dev/null || rc=$?
    { echo "== stdout"; cat "$tmp/stdout"; echo "== stderr"; cat "$tmp/stderr"; echo "== exit $rc"; } \
      | sed -e "s|$tmp|TMP|g" >"$out/$name.txt"
    # Measured times are not behaviour (help texts keep their "ms").
    case $name in ok-*) sed -i -e 's/[0-9.]* ms/T ms/g' "$out/$name.txt" ;; esac
    n=$((n + 1))
  }
  case_ top-help --help
  case_ top-h -h
  case_ top-version --version
  case_ top-help-cmd help
  for c in render export bench info check metaballs plot gen-assets gen-big help; do
    case_ "$c-help" "$c" --help
    case_ "$c-h" "$c" -h
    case_ "help-$c" help "$c"
  done
  for b in anim crowd metaballs load skin help; do
    case_ "bench-$b-help" bench "$b" --help
    case_ "bench-$b-h" bench "$b" -h
    case_ "help-bench-$b" help bench "$b"
    case_ "bench-help-$b" bench help "$b"
  done
  local m=assets/sinew.glb
  # Usage errors (clap) and input errors (sinew's own messages).
  case_ err-no-args-render render
  case_ err-render-no-out render "$m"
  case_ err-bad-size render "$m" --out "$tmp/x.png" --size 800
  case_ err-bad-size2 render "$m" --out "$tmp/x.png" --size 0x600
  case_ err-bad-size3 render "$m" --out "$tmp/x.png" --size axb
  case_ err-bad-msaa render "$m" --out "$tmp/x.png" --msaa 3
  case_ err-bad-msaa-top --msaa 5
  case_ err-bad-skinning render "$m" --out "$tmp/x.png" --skinning foo
  case_ err-bad-dqs-blend render "$m" --out "$tmp/x.png" --dqs-blend 2
  case_ err-bad-dqs-blend2 render "$m" --out "$tmp/x.png" --dqs-blend abc
  case_ err-bad-distance render "$m" --out "$tmp/x.png" --distance -1
  case_ err-bad-time render "$m" --out "$tmp/x.png" --time nan
  case_ err-bad-time2 render "$m" --out "$tmp/x.png" --time abc
  case_ err-bad-blend render "$m" --out "$tmp/x.png" --blend foo
  case_ err-unknown-clip render "$m" --out "$tmp/x.png" --clip nope
  case_ err-unknown-blend-clip render "$m" --out "$tmp/x.png" --blend nope:0.5
  case_ err-unknown-joint render "$m" --out "$tmp/x.png" --weights nope
  case_ err-unknown-highlight render "$m" --out "$tmp/x.png" --highlight NOPE
  case_ err-highlight-index render "$m" --out "$tmp/x.png" --highlight-finding 999
  case_ err-highlight-conflict render "$m" --out "$tmp/x.png" --highlight A --highlight-finding 0
  case_ err-missing-file-render render does-not-exist.glb --out "$tmp/x.png"
  case_ err-missing-file-info info does-not-exist.glb
  case_ err-missing-file-check check does-not-exist.glb
  case_ err-missing-file-export export does-not-exist.glb --out "$tmp/x.ply"
  case_ err-missing-file-view does-not-exist.glb
  case_ err-check-unknown-clip check "$m" --clip nope
  case_ err-export-bad-ext export "$m" --out "$tmp/x.stl"
  case_ err-export-unknown-clip export "$m" --out "$tmp/x.ply" --clip nope
  case_ err-export-bad-skinning export "$m" --out "$tmp/x.ply" --skinning split
  case_ err-unknown-flag render "$m" --out "$tmp/x.png" --frobnicate
  case_ err-unknown-subcommand frobnicate extra
  case_ err-watch-no-file --watch
  case_ err-instances-0 --instances 0
  case_ err-instances-big --instances 1001
  case_ err-bad-scene --scene nope
  case_ err-mb-no-output metaballs
  case_ err-mb-res metaballs --out "$tmp/x.png" --res 8
  case_ err-mb-blobs metaballs --out "$tmp/x.png" --blobs 0
  case_ err-mb-kernel metaballs --out "$tmp/x.png" --kernel nope
  case_ err-mb-csg metaballs --out "$tmp/x.png" --csg nope
  case_ err-mb-export-ext metaballs --export "$tmp/x.stl"
  case_ err-bench-none bench
  case_ err-bench-load-missing bench load does-not-exist.glb
  case_ err-bench-load-runs bench load "$m" --runs 0
  case_ err-bench-crowd-instances bench crowd --instances 0
  case_ err-bench-skin-msaa bench skin --msaa 3
  case_ err-bench-mb-res bench metaballs --res 2
  case_ err-bench-anim-missing bench anim --model does-not-exist.glb
  case_ err-gen-big-unwritable gen-big /nonexistent-dir/x.glb --triangles 2000
  case_ err-gen-assets-unwritable gen-assets /proc/nope
  # Input that works and prints (no GPU).
  case_ ok-info "$m"
  case_ ok-info info "$m"
  case_ ok-info-json info "$m" --json
  case_ ok-check check "$m"
  case_ ok-check-clip check "$m" --clip 1
  case_ ok-export export "$m" --out "$tmp/x.obj" --clip 1 --time 0.25 --skinning dqs
  case_ ok-mb-export metaballs --export "$tmp/x.ply" --res 24 --blobs 5 --time 0.3
  case_ ok-gen-big gen-big "$tmp/big.glb" --triangles 2000
  case_ ok-gen-assets gen-assets "$tmp/assets"
  cp "$tmp/x.obj" "$out/ok-export.obj"
  cp "$tmp/big.glb" "$out/ok-gen-big.glb"
  (cd "$tmp/assets" && for f in *; do cp "$f" "$out/ok-gen-assets-$f"; done)
  rm -rf "$tmp"
  echo "cli_texts.sh: recorded $n cases in $out"
}

case "${1:-}" in
  record) shift; record "$@" ;;
  compare) shift; exec scripts/golden.sh compare "$@" ;;
  *) echo "usage: scripts/cli_texts.sh record DIR [BIN] | compare DIR_A DIR_B" >&2; exit 2 ;;
esac
