#!/usr/bin/env bash
# The paper's Table 1 on this machine's GPU (issue #32): `relief bench` of
# the turtle at 800x600 and 1920x1080, the test head of tests/svg/head and
# the scale example's 200-part character at 800x600, with MSAA 4 and 1
# (every bench has its grid and per-pixel normal-field runs). Writes one
# JSON per bench and table.md, the runs side by side with the paper's
# column (benches/gpu_table.py). Run from the repository root:
#
#   benches/gpu.sh RELIEF_BINARY [OUT_DIR] [FRAMES]
#
# e.g. `benches/gpu.sh target/release/relief gpu-bench 120`; on lavapipe
# try `benches/gpu.sh ~/.cache/relief-target/debug/relief /tmp/gpu 3`.
set -euo pipefail
relief=${1:?usage: benches/gpu.sh RELIEF_BINARY [OUT_DIR] [FRAMES]}
out=${2:-gpu-bench}
frames=${3:-120}
warmup=$((frames / 6 + 2))
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out/scenes"

# The head, imported as its artist drew it, one profile mirrored.
"$relief" import-svg --view front=0,0:tests/svg/head/front.svg \
    --view side=0,90:tests/svg/head/side.svg --view top=90,0:tests/svg/head/top.svg \
    --mirror -o "$out/scenes/head.scene.ron" > /dev/null
# The 200-part character: made by the scale example where cargo is at hand,
# else taken from OUT_DIR/scenes/character.scene.ron if it was carried there.
character="$out/scenes/character.scene.ron"
if [ ! -f "$character" ] && command -v cargo > /dev/null; then
    cargo run -q --release --example scale -- --write "$character" --parts 200 --views 25 > /dev/null
fi

benches=(
    "turtle assets/scenes/turtle.scene.ron 800x600 4"
    "turtle assets/scenes/turtle.scene.ron 800x600 1"
    "turtle assets/scenes/turtle.scene.ron 1920x1080 4"
    "turtle assets/scenes/turtle.scene.ron 1920x1080 1"
    "head $out/scenes/head.scene.ron 800x600 4"
    "head $out/scenes/head.scene.ron 800x600 1"
    "character $character 800x600 4"
)
for b in "${benches[@]}"; do
    set -- $b
    name=$1 scene=$2 size=$3 msaa=$4
    if [ ! -f "$scene" ]; then
        echo "skipped $name: no $scene (no cargo to generate it)" >&2
        continue
    fi
    file="$out/${name}_${size}_msaa${msaa}.json"
    echo "relief bench $scene --size $size --msaa $msaa --frames $frames --warmup $warmup" >&2
    "$relief" bench "$scene" --size "$size" --msaa "$msaa" --frames "$frames" \
        --warmup "$warmup" --json > "$file"
done
python3 "$here/gpu_table.py" "$out"/*.json > "$out/table.md"
cat "$out/table.md"
