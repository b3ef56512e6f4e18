#!/usr/bin/env bash
# Two relief binaries on every bundled and test scene (and the head of
# tests/svg/head/ imported): renders at four orientations (128², PNG bytes),
# poses as JSON, and `check` of every bad scene (message and exit code),
# compared byte for byte. Prints each difference and a count.
# Usage: tools/compare_binaries.sh OLD_RELIEF NEW_RELIEF
OLD=${1:?usage: tools/compare_binaries.sh OLD_RELIEF NEW_RELIEF}
NEW=${2:?usage: tools/compare_binaries.sh OLD_RELIEF NEW_RELIEF}
OUT=/tmp/compare; rm -rf $OUT; mkdir -p $OUT/old $OUT/new
cd "$(dirname "${BASH_SOURCE[0]}")/.."
$NEW import-svg --view front=0,0:tests/svg/head/front.svg --view side=0,90:tests/svg/head/side.svg --view top=90,0:tests/svg/head/top.svg -o $OUT/head.scene.ron >/dev/null 2>&1
scenes="assets/scenes/*.scene.ron tests/render_scenes/*.scene.ron $OUT/head.scene.ron"
same=0; diff=0
for scene in $scenes; do
  name=$(basename $scene .scene.ron)
  for o in "0 0" "20 40" "-30 150" "60 -100"; do
    set -- $o
    for b in old new; do
      bin=$([ $b = old ] && echo $OLD || echo $NEW)
      $bin render $scene --out $OUT/$b/$name.$1.$2.png --size 128x128 --pitch $1 --yaw $2 >/dev/null 2>$OUT/$b/$name.$1.$2.err
      $bin pose $scene --pitch $1 --yaw $2 --json > $OUT/$b/$name.$1.$2.json 2>/dev/null
    done
    for ext in png json; do
      if cmp -s $OUT/old/$name.$1.$2.$ext $OUT/new/$name.$1.$2.$ext; then same=$((same+1)); else diff=$((diff+1)); echo "DIFFERS: $name $1 $2 $ext"; fi
    done
  done
done
for scene in tests/bad_scenes/*.scene.ron; do
  name=$(basename $scene .scene.ron)
  $OLD check $scene > $OUT/old/$name.check 2>&1; echo "rc $?" >> $OUT/old/$name.check
  $NEW check $scene > $OUT/new/$name.check 2>&1; echo "rc $?" >> $OUT/new/$name.check
  if cmp -s $OUT/old/$name.check $OUT/new/$name.check; then same=$((same+1)); else diff=$((diff+1)); echo "DIFFERS: $name check"; fi
done
echo "identical: $same, differing: $diff"
