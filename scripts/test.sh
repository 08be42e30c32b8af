#!/usr/bin/env bash
# Runs sinew's whole test suite. On Debian/Ubuntu it first installs what is missing:
# Mesa's software Vulkan (lavapipe) for the GPU tests, and Xvfb, ImageMagick and xdotool for
# the real-window test, and Chromium (headless) for the three.js comparison. Extra arguments go to `cargo test`.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(mesa-vulkan-drivers libvulkan1 xvfb xauth x11-xkb-utils xkb-data imagemagick xdotool
          libxkbcommon-x11-0 libxcursor1 libxrandr2 libxi6 libx11-xcb1 chromium)
missing=()
if command -v dpkg >/dev/null; then
  for p in "${packages[@]}"; do
    dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
  done
fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "test.sh: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
fi

# Mesa's Vulkan loader wants a runtime dir; CI machines often have none.
if [ -z "${XDG_RUNTIME_DIR:-}" ]; then
  XDG_RUNTIME_DIR=$(mktemp -d)
  export XDG_RUNTIME_DIR
fi

log=$(mktemp)
status=0
cargo test --release "$@" 2>&1 | tee "$log" || status=$?
# One closing line over every test binary.
passed=$(grep -oE '^test result: .* ([0-9]+) passed' "$log" | grep -oE '[0-9]+ passed' | awk '{s+=$1} END {print s+0}')
failed=$(grep -oE '[0-9]+ failed;' "$log" | awk '{s+=$1} END {print s+0}')
rm -f "$log"
echo "tests: $passed passed, $failed failed"
exit $status
