#!/bin/sh
# SPDX-License-Identifier: MIT
# The README's lens figure: one Lego Knights view at three focal planes (columns: z = -100, the castle wall; 0, the UV
# plane, the knights; 60, in front of them) and two apertures (rows: 0, the bilinear basis; 3 ST node spacings).
# Usage: scripts/lens_figure.sh [LIGHT_FIELD_FOLDER] [OUT.png]; about 10 s on 2 cores.
set -eu
data=${1:-../shared/data/lego-knights-17x17}
out=${2:-docs/images/lego_knights_focal_aperture.png}
cli=${LUMIGRAPH_CLI:-build/bin/lumigraph}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$cli" import "$data" -o "$tmp/lego.h5" >/dev/null
frames=""
for a in 0 3; do
    for z in -100 0 60; do
        "$cli" render "$tmp/lego.h5" --eye 1045,445,455.4 --look-at 1034.6,451.1,0 --fov 32 --size 192x192 \
            --focal-plane "$z" --aperture "$a" -o "$tmp/z${z}_a${a}.png" >/dev/null
        frames="$frames $tmp/z${z}_a${a}.png"
    done
done
# shellcheck disable=SC2086
"$cli" montage $frames --columns 3 -o "$out"
