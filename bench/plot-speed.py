"""Bar chart of the side-by-side speeds written by bench/run-bench.sh.

    plot-speed.py speeds.dat out.png     (speeds.dat: lines "style katom-step/s")
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(dat, png):
    rows = [line.split() for line in open(dat) if line.strip()]
    names = [r[0] for r in rows]
    speeds = [float(r[1]) for r in rows]
    ref = dict(zip(names, speeds))["smd-ulsph"]
    colours = ["tab:blue" if n.startswith("tribo") else "tab:grey" for n in names]
    fig, ax = plt.subplots(figsize=(7.5, 3.8))
    bars = ax.barh(names[::-1], speeds[::-1], color=colours[::-1])
    for bar, s in zip(bars, speeds[::-1]):
        ax.text(bar.get_width(), bar.get_y() + bar.get_height() / 2, f"  {s:.0f} ({s / ref:.2f}x)",
                va="center", fontsize=8)
    ax.set_xlabel("katom-step/s, one core (ratio to smd/ulsph)")
    ax.set_xlim(0, 1.3 * max(speeds))
    ax.set_title("Reference block, 25,215 particles, same neighbour count", fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=120)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
