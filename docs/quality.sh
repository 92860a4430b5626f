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

# Strokes to calibrate (issue 22): the simulated user on the sample frames (held out:
# the test frames), on harder frames (held out: the rest of them) and on TORSO-21.
"$ctab" calibrate-sim --truth sample_images/truth --heldout "$work/test" --out "$work/sim_sample" \
  sample_images/*.png
mkdir -p "$work/hardheld/truth"
for n in $(seq 2006 2020); do
  cp "$work/hard/scene_$n.png" "$work/hardheld/"
  cp "$work/hard/truth/scene_$n.pgm" "$work/hardheld/truth/"
done
"$ctab" calibrate-sim --truth "$work/hard/truth" --heldout "$work/hardheld" --out "$work/sim_hard" \
  "$work"/hard/scene_200[1-5].png
if [ -d "$torso" ]; then
  mkdir -p "$work/torso_held"
  cp "$torso"/segmentation_2_* "$work/torso_held/"
  "$ctab" calibrate-sim --truth "$torso" --truth-map resources/truth-maps/torso21.map \
    --heldout "$work/torso_held" --out "$work/sim_torso" "$torso/segmentation_1_1.png"
fi
for brush in "6 2" "10 2" "10 3"; do
  set -- $brush
  echo "== brush R $1, C $2"
  "$ctab" calibrate-sim --truth sample_images/truth --strategy ambiguous,plain --radius "$1" \
    --colour-radius "$2" --out "$work/sim_brush" sample_images/*.png
done
