#!/usr/bin/python3
"""Errors of the knob study (bench/knobs): reads the runs of run-knobs.sh and writes the table
(markdown) and the Pareto plot (error against cost).

    knobs.py RUNS_DIR OUT.md OUT.png

RUNS_DIR holds one directory per setting with heat.dump, wave.dat, log.heat, log.wave and
setting.txt (name a cut hmode courant [precision])."""
import os
import sys

from tribo_sph.knobs import C_THEORY, heat_error, loop_time, wave_speed


def main(runs, out_md, out_png):
    rows = []
    for name in sorted(os.listdir(runs)):
        d = os.path.join(runs, name)
        files = ("setting.txt", "heat.dump", "wave.dat", "log.heat", "log.wave")
        if not all(os.path.isfile(os.path.join(d, f)) for f in files):
            print("knobs.py: %s is incomplete, left out" % d)
            continue
        fields = open(os.path.join(d, "setting.txt")).read().split()
        a, cut, hmode, courant = fields[1:5]
        prec = fields[5] if len(fields) > 5 else "double"
        a, cut, courant = float(a), float(cut), float(courant)
        r = {"name": name, "a": a, "cut": cut, "hmode": hmode, "courant": courant, "prec": prec}
        r["heat_err"] = heat_error(os.path.join(d, "heat.dump"), a)
        r["heat_s"], r["heat_steps"], r["heat_atoms"] = loop_time(os.path.join(d, "log.heat"))
        c = wave_speed(os.path.join(d, "wave.dat"))
        r["wave_err"] = c / C_THEORY - 1.0
        r["wave_s"], r["wave_steps"], r["wave_atoms"] = loop_time(os.path.join(d, "log.wave"))
        rows.append(r)
    md = ["| setting | spacing (um) | cutoff / h | h | courant | precision | heat: rms error / 100 K | "
          "heat: loop s (atoms) | wave: c / c_theory - 1 | wave: loop s (atoms, steps) |",
          "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        md.append("| %s | %.4g | %.3g | %s | %.3g | %s | %.2e | %.2f (%d) | %+.2e | %.2f (%d, %d) |" % (
            r["name"], r["a"], r["cut"], r["hmode"], r["courant"], r["prec"], r["heat_err"], r["heat_s"],
            r["heat_atoms"], r["wave_err"], r["wave_s"], r["wave_atoms"], r["wave_steps"]))
    with open(out_md, "w") as f:
        f.write("\n".join(md) + "\n")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, key, cost, title in ((axes[0], "heat_err", "heat_s", "1-D heat conduction vs erf"),
                                 (axes[1], "wave_err", "wave_s", "wave speed vs theory")):
        for r in rows:
            ax.loglog(r[cost], abs(r[key]) + 1e-12, "o")
            ax.annotate(r["name"], (r[cost], abs(r[key]) + 1e-12), fontsize=7,
                        xytext=(3, 3), textcoords="offset points")
        ax.set_xlabel("cost: loop time (s, one core)")
        ax.set_ylabel("|error|")
        ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(out_png, dpi=120)
    print("knobs.py: wrote %s and %s (%d settings)" % (out_md, out_png, len(rows)))


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:4])
