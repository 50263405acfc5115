#!/bin/sh
# SPDX-License-Identifier: MIT
# The README's two Lego Knights figures, of one view (eye behind and beside the camera plane):
# - the lens: three focal planes (columns: z = -100, the castle wall; 0, the UV plane, the knights; 60, in front of
#   them) and two apertures (rows: 0, the bilinear basis; 3 ST node spacings);
# - depth: without depth correction (left: the castle wall, off the UV plane, doubles) and with the depth maps
#   `lumigraph depth` estimates from the light field itself (right).
# Usage: scripts/lego_figures.sh [LIGHT_FIELD_FOLDER] [LENS.png] [DEPTH.png]; about 50 s on 2 cores (the depth
# estimate is most of it).
set -eu
data=${1:-../shared/data/lego-knights-17x17}
lens_out=${2:-docs/images/lego_knights_focal_aperture.png}
depth_out=${3:-docs/images/lego_knights_depth.png}
cli=${LUMIGRAPH_CLI:-build/bin/lumigraph}
view="--eye 1045,445,455.4 --look-at 1034.6,451.1,0 --fov 32"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$cli" import "$data" -o "$tmp/lego.h5" >/dev/null
frames=""
for a in 0 3; do
    for z in -100 0 60; do
        # shellcheck disable=SC2086
        "$cli" render "$tmp/lego.h5" $view --size 192x192 --focal-plane "$z" --aperture "$a" \
            -o "$tmp/z${z}_a${a}.png" >/dev/null
        frames="$frames $tmp/z${z}_a${a}.png"
    done
done
# shellcheck disable=SC2086
"$cli" montage $frames --columns 3 -o "$lens_out"
"$cli" depth "$tmp/lego.h5" >/dev/null
for d in plane stored; do
    # shellcheck disable=SC2086
    "$cli" render "$tmp/lego.h5" $view --size 256x256 --depth "$d" -o "$tmp/$d.png" >/dev/null
done
"$cli" montage "$tmp/plane.png" "$tmp/stored.png" --columns 2 -o "$depth_out"
