#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# The table (Markdown, stdout) and the PSNR-against-ratio plot of docs/compression.md from the logs of
# scripts/compression_measurements.sh. Usage: plot_compression.py OUT.png|- LOG...
import re, sys
rows = []
for log in sys.argv[2:] if len(sys.argv) > 2 else []:
    try: text = open(log).read()
    except OSError: continue
    for block in text.split("=== ")[1:]:
        head = block.split("\n")[0]
        d, name = head.split(":")[0].split()
        args = head.split(": ", 1)[1]
        m = re.search(r"encode ([\d.]+) s, decode ([\d.]+) s \(([\d.]+) Mtexel/s\)", block)
        r = re.search(r"\(([\d.]+):1; file (\d+) bytes, ([\d.]+):1\)", block)
        sp = re.search(r"samples PSNR ([\d.]+) dB", block)
        ps = [float(x) for x in re.findall(r"PSNR ([\d.]+) dB SSIM", block)]
        ss = [float(x) for x in re.findall(r"SSIM ([\d.]+)", block)]
        if not (m and r and ps): continue
        rows.append(dict(data=d, name=name, args=args.replace("--codec ", ""), enc=float(m[1]), dec_s=float(m[2]), mtex=float(m[3]),
                         ratio=float(r[3]), payload_ratio=float(r[1]), spsnr=float(sp[1]), psnr_min=min(ps), psnr_mean=sum(ps)/len(ps), ssim_min=min(ss)))
names = {"fruit": "fruit 32x32x256x256 (synth)", "lego": "Lego Knights 17x17x256x256", "hci": "HCI backgammon 9x9x512x512"}
print("| data set | codec and options | ratio (file) | render PSNR dB, min / mean of 4 | SSIM min | sample PSNR dB | encode s | decode Mtexel/s |")
print("|---|---|---|---|---|---|---|---|")
for x in sorted(rows, key=lambda x: (list(names).index(x["data"]), x["ratio"])):
    print(f"| {x['data']} | {x['args']} | {x['ratio']:.1f}:1 | {x['psnr_min']:.1f} / {x['psnr_mean']:.1f} | {x['ssim_min']:.3f} | {x['spsnr']:.1f} | {x['enc']:.1f} | {x['mtex']:.0f} |")
if sys.argv[1] != "-":
    import matplotlib; matplotlib.use("Agg"); import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for d, colour in zip(names, ["tab:red", "tab:blue", "tab:green"]):
        for codec, marker in (("bc1", "s"), ("vq", "o"), ("vq+zstd", "^")):
            pts = [(x["ratio"], x["psnr_mean"]) for x in rows if x["data"] == d and
                   ((codec == "bc1") == x["args"].startswith("bc1")) and ((codec == "vq+zstd") == ("--zstd" in x["args"]))]
            if pts:
                ax.scatter(*zip(*pts), c=colour, marker=marker, label=f"{d} {codec}")
    ax.set_xscale("log"); ax.set_xlabel("compression ratio (raw RGBA8 samples : file bytes)"); ax.set_ylabel("render PSNR vs raw data (dB, mean of 4 views)")
    ax.axhline(36, ls=":", c="gray"); ax.axhline(33, ls=":", c="gray"); ax.axvline(24, ls=":", c="gray"); ax.axvline(100, ls=":", c="gray")
    ax.grid(True, which="both", alpha=0.3); ax.legend(fontsize=7, ncol=3); ax.set_title("lumigraph compress: quality against ratio (rt, bilinear, 384x384)")
    fig.tight_layout(); fig.savefig(sys.argv[1], dpi=110)
