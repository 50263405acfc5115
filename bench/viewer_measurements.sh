#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The viewer's figures on this machine's display (run it through scripts/with-xvfb.sh for Mesa's llvmpipe):
#  1. the window thread's redraws/s while rt renders 1024x1024 frames (dragging, --full-while-moving),
#  2. input to photon: xdotool presses basis keys in the interactive window; from the key's event to the swap of the
#     first frame that shows it (reduced resolution while moving counts: that is the first photon),
#  3. frames/s shown of rt, sw and gl at 512x512 replaying an orbit without writing it (first shown frame to last).
# Usage: bench/viewer_measurements.sh LIGHT_FIELD.h5 [THREADS] [RUNS]   (prints one line per figure, medians of RUNS)
set -euo pipefail
lf=$1
threads=${2:-0}
runs=${3:-3}
lg=${LUMIGRAPH:-build/bin/lumigraph}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

median() { sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
json() { python3 -c "import json, sys; d = json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }

"$lg" path orbit --frames 24 --size 512x512 --light-field "$lf" -o "$tmp/small.json" >/dev/null

# Dragging back and forth (1 degree each way, 25 times a second) with every frame at full size: rt renders 1024x1024 frames
# back to back; Esc while still dragging, so the readout's last second is all motion.
for ((r = 0; r < runs; r++)); do
  "$lg" view "$lf" --method rt --threads "$threads" --size 1024x1024 --full-while-moving --stats "$tmp/big.json" \
    >/dev/null &
  viewer=$!
  w=$(timeout 30 xdotool search --sync --name 'lumigraph view' | head -n 1)
  drag=()
  for ((i = 0; i < 100; i++)); do drag+=(mousemove_relative 6 0 sleep 0.02 mousemove_relative -- -6 0 sleep 0.02); done
  xdotool mousemove --window "$w" 500 500 sleep 1 mousedown 1 "${drag[@]}" key Escape mouseup 1
  wait "$viewer"
  json "$tmp/big.json" "'%.1f %.2f %.1f' % (d['readout']['redraws_per_s'], d['readout']['rendered_per_s'], \
    d['readout']['median_ms'])" >>"$tmp/window_rate"
done
read -r rate fps ms < <(sort -g "$tmp/window_rate" | awk '{a[NR] = $0} END {print a[int((NR + 1) / 2)]}')
echo "window thread while rt renders 1024x1024 back to back ($fps frames/s, median $ms ms):" \
  "$rate redraws/s (median of $runs runs)"

for ((r = 0; r < runs; r++)); do
  "$lg" view "$lf" --method rt --threads "$threads" --size 512x512 --no-panel --stats "$tmp/input.json" >/dev/null &
  viewer=$!
  w=$(timeout 30 xdotool search --sync --name 'lumigraph view' | head -n 1)
  xdotool mousemove --window "$w" 256 256 sleep 1
  for key in 1 2 3 4 1 2 3 4; do xdotool key "$key" sleep 0.6; done
  xdotool key Escape
  wait "$viewer"
  json "$tmp/input.json" "'\n'.join('%.1f' % f['input_to_photon_ms'] for f in d['shown'] if 'input_to_photon_ms' in f)" \
    >>"$tmp/latency"
done
echo "input to photon, rt 512x512, basis keys: median $(median <"$tmp/latency") ms," \
  "worst $(sort -g "$tmp/latency" | tail -n 1) ms over $(wc -l <"$tmp/latency") key presses"

for method in rt sw gl; do
  : >"$tmp/fps_$method"
  : >"$tmp/render_$method"
  for ((r = 0; r < runs; r++)); do
    "$lg" view "$lf" --method "$method" --threads "$threads" --replay "$tmp/small.json" --stats "$tmp/s.json" >/dev/null
    json "$tmp/s.json" "'%.2f' % ((len(d['shown']) - 1) / (d['shown'][-1]['shown_at_s'] - d['shown'][0]['shown_at_s']))" \
      >>"$tmp/fps_$method"
    # Side by side: the same orbit through `render --path` (no window), its median frame as frames/s.
    rm -rf "$tmp/r"
    "$lg" render "$lf" --method "$method" --threads "$threads" --path "$tmp/small.json" -o "$tmp/r" |
      sed -n 's/.*(\([0-9.]*\) frames\/s).*/\1/p' >>"$tmp/render_$method"
  done
  echo "$method 512x512 in the window: $(median <"$tmp/fps_$method") frames/s shown;" \
    "render --path beside it: $(median <"$tmp/render_$method") frames/s (medians of $runs runs)"
done
