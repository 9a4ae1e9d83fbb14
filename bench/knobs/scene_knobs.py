#!/usr/bin/python3
"""Errors of the scene knob study (bench/knobs/run-scene-knobs.sh): mu and the L4 temperature
rise of each setting against the first (the finest), as a markdown table and a Pareto plot.

    scene_knobs.py RUNS_DIR OUT.md OUT.png

RUNS_DIR holds one directory per setting with mu.dat, temps.dat (in.friction-iron's fix
ave/time files), log.lammps and setting.txt (name kcut hmode dt [mode [precision]]); a run that stopped has no
"Loop time" line in its log and is reported as such."""
import os
import sys

from tribo_sph.knobs import at_common_end, mu_rms, read_run


def main(runs_dir, out_md, out_png):
    names = sorted(os.listdir(runs_dir))
    runs = [read_run(os.path.join(runs_dir, n)) for n in names
            if os.path.isfile(os.path.join(runs_dir, n, "setting.txt"))]
    ref = next(r for r in runs if r["name"].startswith("finest"))
    if not ref["ok"]:
        raise SystemExit("scene_knobs: the reference run stopped: " + ref["why"])
    end = min(min(r["dist"][-1], r["tdist"][-1]) for r in runs if r["ok"])
    for r in runs:
        if r["ok"]:
            at_common_end(r, end)
    lines = ["| setting | bodies | cutoff / h | h | dt (ps) | loop s (steps) | cost / study | mean mu "
             "| mu - mu_finest | rms of mu(x) - mu_finest(x) | L4 rise (K) | rise - rise_finest (K) |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    main = next(r for r in runs if r["name"].startswith("study"))
    for r in sorted(runs, key=lambda r: (not r["name"].startswith("finest"), r["name"])):
        bodies = ("SPH" if r["mode"] == "sph" else "rigid") + (
            ", mixed precision" if r["prec"] == "mixed" else "")
        head = "| %s | %s | %g | %s | %g |" % (r["name"], bodies, r["kcut"], r["hmode"],
                                              r["dt"] * 1e6)
        if not r["ok"]:
            lines.append(head + " stopped: %s | | | | | | |" % r["why"].replace("|", "/"))
            continue
        r["rms"] = mu_rms(r, ref, end)
        r["cost"] = r["loop"] / main["loop"]
        lines.append(head + " %.1f (%d) | %.2f | %+.4f | %+.4f | %.4f | %.4f | %+.4f |" % (
            r["loop"], r["steps"], r["cost"], r["mu_mean"], r["mu_mean"] - ref["mu_mean"],
            r["rms"], r["dT_L4"], r["dT_L4"] - ref["dT_L4"]))
    with open(out_md, "w") as f:
        f.write("\n".join(lines) + "\n")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for r in runs:
        if not r["ok"] or r is ref:
            continue
        axes[0].scatter(r["cost"], r["rms"])
        axes[0].annotate(r["name"], (r["cost"], r["rms"]), fontsize=7)
        axes[1].scatter(r["cost"], abs(r["dT_L4"] - ref["dT_L4"]) + 1e-6)
        axes[1].annotate(r["name"], (r["cost"], abs(r["dT_L4"] - ref["dT_L4"]) + 1e-6), fontsize=7)
    axes[0].set_ylabel("rms of mu(x) - mu_finest(x)")
    axes[1].set_ylabel("|L4 rise - L4 rise_finest| (K)")
    for ax in axes:
        ax.set_xlabel("cost / the study's settings (loop time)")
        ax.set_xscale("log")
        ax.set_yscale("log")
    fig.suptitle("Scene knobs: Case 2, 50 m/s, first %.1f um; reference: %s" % (end, ref["name"]),
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(out_png, dpi=120)


if __name__ == "__main__":
    main(*sys.argv[1:4])
