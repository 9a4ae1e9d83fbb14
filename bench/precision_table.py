"""The errors of pair tribo/sph's mixed pass against its double pass, as a markdown table:
the closed forms of the knob study (heat against erf, wave speed), the energy drift of a free
block (bench/in.drift), the paper's scene (mu(x) and the L4 rise), and the rates of a random
cluster against the brute-force sum (test_pair_tribo_sph, its Mixed variants).

    precision_table.py OUT.md KNOBS_DIR DRIFT_DOUBLE.log DRIFT_MIXED.log TEST_OUTPUT [SCENE_DIR]

KNOBS_DIR: bench/knobs/run-knobs.sh's runs (rows cut3-default and mixed); SCENE_DIR:
run-scene-knobs.sh's (rows study-cut3-dt50ps and mixed-cut3-dt50ps); TEST_OUTPUT: what
test_pair_tribo_sph --gtest_filter='*Mixed*' printed.
"""
import os
import re
import sys

from tribo_sph import knobs


def knob_row(runs, name):
    d = os.path.join(runs, name)
    a = float(open(os.path.join(d, "setting.txt")).read().split()[1])
    heat = knobs.heat_error(os.path.join(d, "heat.dump"), a)
    wave = knobs.wave_speed(os.path.join(d, "wave.dat")) / knobs.C_THEORY - 1.0
    return heat, wave


def drift(log):
    m = re.search(r"drift: energy change over 600 steps ([-+0-9.eE]+)", open(log).read())
    if not m:
        raise SystemExit("precision_table: no drift line in " + log)
    return float(m.group(1))


def main(out, knobs_dir, drift_double, drift_mixed, test_out, scene_dir=None):
    rows = []
    hd, wd = knob_row(knobs_dir, "cut3-default")
    hm, wm = knob_row(knobs_dir, "mixed")
    rows.append(("1-D heat conduction: rms error against erf / 100 K", "%.3e" % hd, "%.3e" % hm,
                 "%+.1e" % (hm - hd)))
    rows.append(("elastic wave: c / c_theory - 1", "%+.4e" % wd, "%+.4e" % wm, "%+.1e" % (wm - wd)))
    dd, dm = drift(drift_double), drift(drift_mixed)
    rows.append(("free block (in.drift): energy change over 600 steps", "%+.4e" % dd, "%+.4e" % dm,
                 "%+.1e" % (dm - dd)))
    if scene_dir:
        ref = knobs.read_run(os.path.join(scene_dir, "study-cut3-dt50ps"))
        mix = knobs.read_run(os.path.join(scene_dir, "mixed-cut3-dt50ps"))
        if ref["ok"] and mix["ok"]:
            end = min(ref["dist"][-1], ref["tdist"][-1], mix["dist"][-1], mix["tdist"][-1])
            for r in (ref, mix):
                knobs.at_common_end(r, end)
            rms = knobs.mu_rms(mix, ref, end)
            rows.append(("paper's scene: mean mu from 1 a_CG to %.1f um" % end, "%+.5f" % ref["mu_mean"],
                         "%+.5f" % mix["mu_mean"], "%+.1e" % (mix["mu_mean"] - ref["mu_mean"])))
            rows.append(("paper's scene: rms of mu(x), mixed - double", "", "", "%.1e" % rms))
            rows.append(("paper's scene: L4 rise (K; temps.dat keeps 6 digits of T, 1e-3 K)", "%.5f" % ref["dT_L4"], "%.5f" % mix["dT_L4"],
                         "%+.1e" % (mix["dT_L4"] - ref["dT_L4"])))
            rows.append(("paper's scene: loop time (s, 2 ranks)", "%.1f" % ref["loop"],
                         "%.1f" % mix["loop"], "%.2f x" % (ref["loop"] / mix["loop"])))
    worst = [0.0] * 4
    found = 0
    for line in open(test_out):
        m = re.search(r"force ([0-9.e+-]+), d rho/dt ([0-9.e+-]+), du/dt ([0-9.e+-]+), dS/dt "
                      r"([0-9.e+-]+)", line)
        if m:
            found += 1
            worst = [max(w, float(v)) for w, v in zip(worst, m.groups())]
    if not found:
        raise SystemExit("precision_table: no '[ mixed ]' lines in " + test_out)
    for label, w in zip(("force", "d rho/dt", "du/dt", "dS/dt"), worst):
        rows.append(("random cluster against the brute-force sum: largest error of %s / its largest "
                     "value (%d variants)" % (label, found), "< 1e-10 (test bound)", "%.1e" % w, ""))
    md = ["| quantity | double pass | mixed pass | mixed - double |", "| --- | --- | --- | --- |"]
    md += ["| %s | %s | %s | %s |" % r for r in rows]
    with open(out, "w") as f:
        f.write("\n".join(md) + "\n")
    print("precision_table.py: wrote %s (%d rows)" % (out, len(rows)))


if __name__ == "__main__":
    if len(sys.argv) not in (6, 7):
        raise SystemExit(__doc__)
    main(*sys.argv[1:])
