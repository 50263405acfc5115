#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `make demo`: synthesize the default fruit light field, render an orbit with rt and its ray-traced ground truth,
# write frames and a side-by-side contact sheet under out/demo/, print frames/s and the mean PSNR against the truth.
set -euo pipefail
cd "$(dirname "$0")/.."
lg=build/bin/lumigraph
out=out/demo
frames=${DEMO_FRAMES:-12}
mkdir -p "$out"

# The light field is kept between runs when it still opens; delete it (or out/) to synthesize afresh.
if ! "$lg" info "$out/fruit.h5" >/dev/null 2>&1; then
  "$lg" synth --scene fruit --st 32x32 --uv 256x256 -o "$out/fruit.h5"
fi
"$lg" info "$out/fruit.h5"
"$lg" path orbit --frames "$frames" --size 512x512 --light-field "$out/fruit.h5" -o "$out/orbit.json"
rm -rf "$out/rt" "$out/truth"
"$lg" render "$out/fruit.h5" --method rt --basis bilinear --path "$out/orbit.json" -o "$out/rt"
"$lg" truth --scene fruit --path "$out/orbit.json" -o "$out/truth"
"$lg" compare "$out/rt" "$out/truth" | tail -n 1

# Contact sheet: rt | truth, one row per third frame.
sheet=()
for ((i = 0; i < frames; i += 3)); do
  f=$(printf 'frame_%04d.png' "$i")
  sheet+=("$out/rt/$f" "$out/truth/$f")
done
"$lg" montage "${sheet[@]}" --columns 2 -o "$out/contact_sheet.png"
echo "demo: frames in $out/rt and $out/truth, contact sheet $out/contact_sheet.png"
