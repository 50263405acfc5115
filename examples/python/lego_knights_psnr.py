#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Lego Knights from Python: import the Stanford images, render a small orbit, and plot the PSNR of each ST basis
on held-out views (keep the cameras of even row and column, reconstruct the others) with matplotlib.

    PYTHONPATH=build/python python3 examples/python/lego_knights_psnr.py [--data ../shared/data] [-o out/python]

Writes OUT/orbit_NN.png (the orbit's frames) and OUT/psnr_per_basis.png (the plot), and prints the numbers.
"""
import argparse
import os
import time

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import numpy as np

import lumigraph


def main():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=os.path.join(root, "..", "shared", "data"),
                        help="folder holding lego-knights-17x17 (default ../shared/data)")
    parser.add_argument("-o", "--output", default=os.path.join(root, "out", "python"), help="output folder")
    parser.add_argument("--frames", type=int, default=8, help="cameras of the orbit")
    parser.add_argument("--threads", type=int, default=0, help="worker threads (0 = all cores)")
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)

    start = time.perf_counter()
    lf = lumigraph.import_folder(os.path.join(args.data, "lego-knights-17x17"), threads=args.threads)
    g = lf.slabs[0].geometry
    print(f"imported {lf!r} in {time.perf_counter() - start:.2f} s; samples {lf.slabs[0].samples.shape}")

    # A small orbit inside the region from which the slab sees all of the UV rectangle.
    cameras = lumigraph.camera_path("orbit", frames=args.frames, width=256, height=256, fov_deg=20, geometry=g)
    start = time.perf_counter()
    frames = lf.render_many(cameras, threads=args.threads)
    print(f"rendered {len(frames)} orbit frames (rt bilinear, 256x256) in {time.perf_counter() - start:.2f} s")
    for n, frame in enumerate(frames):
        lumigraph.write_png(os.path.join(args.output, f"orbit_{n:02d}.png"), frame)

    reports = {}
    for basis in ("constant", "linear", "bilinear", "cubic"):
        reports[basis] = lumigraph.evaluate(lf, method="rt", basis=basis, threads=args.threads)
        r = reports[basis]
        print(f"{basis:>8}: mean PSNR {r['mean_psnr']:.2f} dB (worst {r['worst_psnr']:.2f}), "
              f"mean SSIM {r['mean_ssim']:.4f}, over {len(r['views'])} held-out views")
    baseline = reports["bilinear"]["baseline_mean_psnr"]
    print(f"nearest kept view, unchanged: mean PSNR {baseline:.2f} dB")

    fig, ax = plt.subplots(figsize=(7, 4))
    bases = list(reports)
    per_view = [[v["psnr"] for v in reports[b]["views"]] for b in bases]
    ax.boxplot(per_view, labels=bases, showmeans=True)
    ax.axhline(baseline, color="grey", linestyle="--", label=f"nearest kept view ({baseline:.2f} dB)")
    ax.set_ylabel("PSNR of held-out views (dB)")
    ax.set_title(f"Lego Knights: rt reconstruction from the {reports['bilinear']['kept_grid'][0]}x"
                 f"{reports['bilinear']['kept_grid'][1]} even nodes, {len(per_view[0])} held-out views")
    ax.legend(loc="lower right")
    fig.tight_layout()
    plot = os.path.join(args.output, "psnr_per_basis.png")
    fig.savefig(plot, dpi=100)
    print(f"wrote {plot} and {len(frames)} orbit frames to {args.output}")


if __name__ == "__main__":
    main()
