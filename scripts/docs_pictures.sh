#!/usr/bin/env bash
# Renders every picture the README shows into docs/, with `sinew render`, `sinew plot` and `sinew metaballs`,
# so they stay current with the code. usage: scripts/docs_pictures.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
bin=target/release/sinew
mkdir -p docs
# The default character twisting its forearms: LBS pinches them (left), DQS keeps them (right).
$bin render assets/sinew.glb --clip twist --time 1.5 --skinning split --yaw 20 --pitch 8 --size 900x450 --out docs/character-split.png
# The default character waving.
$bin render assets/sinew.glb --clip wave --time 1.0 --size 450x450 --out docs/character-wave.png
# The spacing and timing chart of the waving forearm.
$bin plot assets/sinew.glb --joint forearm.R --clip wave --size 900x600 --out docs/spacing-wave.png
# The candy wrapper on the two-joint limb.
$bin render assets/twist.glb --clip twist --time 2 --skinning split --pitch 10 --size 800x400 --out docs/candy-wrapper.png
# Light (#21): CesiumMan's materials in the default PBR look, and in clay.
$bin render ../shared/samples/gltf/CesiumMan.glb --time 0.5 --size 450x450 --out docs/pbr-cesiumman.png
$bin render ../shared/samples/gltf/CesiumMan.glb --time 0.5 --size 450x450 --clay --out docs/pbr-cesiumman-clay.png
# Metaballs minus a box.
$bin metaballs --blobs 20 --time 1 --csg subtract-box --res 128 --size 800x400 --pitch 30 --yaw 50 --out docs/metaballs.png
echo "docs/: $(ls docs | tr '\n' ' ')"
