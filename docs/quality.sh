#!/usr/bin/env bash
# Reproduces the figures of docs/QUALITY.md: run from the project root after a build.
set -euo pipefail
ctab=build/bin/ctab
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Rendered scenes: training frames (seeds 100-139) and test frames (seeds 1001-1020)
# never overlap; "hard" adds twice the noise, vignetting and uneven light.
"$ctab" render --out "$work/train" --seed 100 --count 40 >/dev/null
"$ctab" render --out "$work/test" --seed 1001 --count 20 >/dev/null
"$ctab" render --out "$work/hard" --seed 2001 --count 20 --noise 2 --vignetting 2 --light 2 >/dev/null
"$ctab" learn --truth "$work/train/truth" --out "$work/learned.ctab" "$work"/train/*.png >/dev/null

for set in test hard; do
  for table in resources/default.ctab "$work/learned.ctab"; do
    echo "== $set frames, table $(basename "$table")"
    "$ctab" eval --table "$table" --truth "$work/$set/truth" "$work/$set"/*.png
  done
done

# TORSO-21: a table learned on one real image, scored on it and on the other.
torso=../shared/data/torso21
if [ -d "$torso" ]; then
  map=resources/truth-maps/torso21.map
  for n in 1 2; do
    "$ctab" learn --truth "$torso" --truth-map "$map" --fill 4 --out "$work/torso_$n.ctab" \
      "$torso/segmentation_${n}_1.png" >/dev/null
  done
  for a in 1 2; do
    for b in 1 2; do
      echo "== TORSO-21: learned on image $a, scored on image $b"
      "$ctab" eval --table "$work/torso_$a.ctab" --truth "$torso" --truth-map "$map" --ball none \
        "$torso/segmentation_${b}_1.png"
    done
  done
fi
