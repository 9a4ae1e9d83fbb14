"""The numbers as text: the printed summaries of a run and of a study, the markdown tables,
and the update of the tables block of a markdown page (doc/results.md)."""

import math
import os

from .constants import A_CG, LAYERS, PAPER_TANH, REGIONS, SIGN_NOTE
from .load import run_sort_key


def _partial(res):
    return "" if res.get("complete") else " (partial %.0f%%)" % (100 * (res.get(
        "fraction_of_slide") or 0))


def _fmt(v, f="%.4g"):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f % v if isinstance(v, (int, float)) else str(v)


def print_run_summary(res, log=print):
    log("run %s: case %s, V = %s m/s, L2 held at %s%s%s" % (
        res["name"], res["case"], res["V"], ("%s K" % res["hold"]) if res["hold"] else "-",
        ", quick" if res.get("quick") else "", _partial(res)))
    if res.get("mu_mean") is not None:
        log("  sliding distance %.3f um (%.2f a_CG)" % (res["distance_um"],
                                                       res["distance_um"] / A_CG))
        log("  steady part (after %s of the slide): mu = %+.4f +- %.4f   |mu| = %.4f" % (
            res.get("start_fraction_str", "20 %"), res["mu_mean"], res["mu_std"],
            res["abs_mu_mean"]))
        log("  mean of |mu(t)| = %.4f" % res["mean_abs_mu_t"])
        log("  frictional work -int F_fri dx = %.4g fJ (would heat L4 alone by %.3g K); "
            "friction heat deposited %s fJ" % (res["frictional_work_fJ"],
                                               res["frictional_work_L4_rise_K"],
                                               _fmt(res.get("friction_heat_fJ"))))
        log("  |mean F_fri / mean F_nor| = %s   (mean F_fri %s nN, F_nor %s nN)" % (
            _fmt(res["abs_mu_of_mean_forces"]), _fmt(res["F_fri_mean"]),
            _fmt(res["F_nor_mean"])))
        sp = res["stick_slip_spacing_um"]
        log("  stick-slip: %d peaks, median spacing %s um = %s a_CG (a_CG = %.3f um)" % (
            res["stick_slip_npeaks"], _fmt(sp), _fmt(res["stick_slip_spacing_over_aCG"]),
            A_CG))
    if res.get("T_rise"):
        log("  temperature rise (mean of the last 20 % minus the first value), K:")
        log("    " + "  ".join("%s %+.2f" % (c, res["T_rise"][c]) for c in LAYERS))
        log("    " + "  ".join("%s %+.2f" % (c, res["T_rise"][c]) for c in REGIONS))
        log("  hottest layer (plateau): %s" % res["hottest_layer"])
        fits = res.get("sigmoid_fits") or {}
        parts = []
        for c in LAYERS:
            p = fits.get(c)
            parts.append("%s %s" % (c, "-" if not p else "dT %.2f t0 %.3g w %.3g rms %.2g" % (
                p["dT"], p["t0"], p["w"], p["rms"])))
        log("  sigmoid fits (t in %s): %s" % (res.get("sigmoid_time_unit"), "; ".join(parts)))


def print_study_summary(summary, log=print):
    log("sign: " + SIGN_NOTE)
    log("%-14s %-5s %-6s %-5s %-9s %-9s %-8s %-9s %-8s %-8s %s" % (
        "run", "case", "V", "hold", "mu", "|mu|", "std", "spacing", "rise L4", "rise L2",
        "status"))
    for n, r in sorted(summary["runs"].items(), key=lambda kv: run_sort_key(kv[0])):
        rise = r.get("T_rise") or {}
        log("%-14s %-5s %-6s %-5s %-9s %-9s %-8s %-9s %-8s %-8s %s" % (
            n, r["case"], r["V"], r["hold"] or "-", _fmt(r.get("mu_mean"), "%+.4f"),
            _fmt(r.get("abs_mu_mean"), "%.4f"), _fmt(r.get("mu_std"), "%.4f"),
            _fmt(r.get("stick_slip_spacing_over_aCG"), "%.3f aCG"),
            _fmt(rise.get("L4"), "%.2f"), _fmt(rise.get("L2"), "%.2f"),
            "done" if r["complete"] else "partial %.0f%%" % (100 * (r.get(
                "fraction_of_slide") or 0))))
    vs = summary.get("velocity_sweep")
    if vs:
        for key in ("fit_exponential", "fit_tanh"):
            p = vs.get(key)
            if p:
                log("%s: %s" % (key, ", ".join("%s = %.4g" % kv for kv in p.items())))
        log("paper tanh: a = 0.1492, b = 0.0781, c = 0.0398, d = 0.0931; rms(ours - paper) = "
            "%.4f" % vs["rms_vs_paper_tanh"])
    if summary["paper_comparison"]:
        log("against the paper:")
        for c in summary["paper_comparison"]:
            log("  %-52s paper %-10s ours %s%s" % (c["quantity"], _fmt(c["paper"]),
                                                   _fmt(c["ours"], "%.4g"),
                                                   " (partial data)" if c["partial"] else ""))
    log("figures: " + (", ".join(os.path.basename(f) for f in summary["figures"]) or "none"))
    log("results: " + summary.get("results_json", "-"))


def markdown_tables(summary, walltimes=None):
    """The study's numbers as markdown: the paper comparison, the fits, one row per run."""
    walltimes = walltimes or {}
    md = ["| quantity | paper | ours |", "| --- | --- | --- |"]
    for c in summary["paper_comparison"]:
        md.append("| %s | %s | %s%s |" % (c["quantity"].replace("|", "\\|"), _fmt(c["paper"]),
                                          _fmt(c["ours"], "%.4g"),
                                          " (partial run)" if c["partial"] else ""))
    vs = summary.get("velocity_sweep")
    if vs:
        md += ["", "| fit of the friction coefficient over V | parameters | rms |",
               "| --- | --- | --- |"]
        for key, label in (("fit_exponential", "ours, a (1 - exp(-b V)) + c"),
                           ("fit_tanh", "ours, a tanh(b V) + c V^0.1 + d")):
            p = vs.get(key)
            md.append("| %s | %s | %s |" % (label, ", ".join(
                "%s = %.4g" % (k, v) for k, v in p.items() if k != "rms") if p else "no fit",
                _fmt(p["rms"], "%.3g") if p else "-"))
        md.append("| the paper, a tanh(b V) + c V^0.1 + d | %s | - |" % ", ".join(
            "%s = %s" % kv for kv in PAPER_TANH.items()))
    md += ["", "| run | V (m/s) | L2 held (K) | heat rule | slide (um) | mu (mean +- std) | "
           "mean abs(mu(t)) | stick-slip spacing / a_CG | rise L4 (K) | rise L2 (K) | "
           "friction heat (fJ) | frictional work (fJ) | wall (s) |",
           "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for n, r in sorted(summary["runs"].items(), key=lambda kv: run_sort_key(kv[0])):
        rise = r.get("T_rise") or {}
        md.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            n + ("" if r["complete"] else " (partial %.0f %%)" % (
                100 * (r.get("fraction_of_slide") or 0))),
            r["V"], r["hold"] or "-", r.get("rule", "work"),
            _fmt(r.get("distance_um"), "%.3f"),
            "%+.4f +- %.4f" % (r["mu_mean"], r["mu_std"]) if r.get("mu_mean") is not None
            else "-", _fmt(r.get("mean_abs_mu_t"), "%.3f"),
            _fmt(r.get("stick_slip_spacing_over_aCG"), "%.3f"),
            _fmt(rise.get("L4"), "%.2e"), _fmt(rise.get("L2"), "%.2e"),
            _fmt(r.get("friction_heat_fJ"), "%.3g"), _fmt(r.get("frictional_work_fJ"), "%.3g"),
            walltimes.get(n, "-")))
    return "\n".join(md) + "\n"


DOC_BEGIN = "<!-- results tables: analyze.py --update-doc; begin -->"
DOC_END = "<!-- results tables: end -->"


def update_doc(path, text):
    """Replace the text between DOC_BEGIN and DOC_END in a markdown file."""
    with open(path) as f:
        doc = f.read()
    i, j = doc.find(DOC_BEGIN), doc.find(DOC_END)
    if i < 0 or j < i:
        raise SystemExit("%s has no '%s' ... '%s' block" % (path, DOC_BEGIN, DOC_END))
    with open(path, "w") as f:
        f.write(doc[:i + len(DOC_BEGIN)] + "\n" + text + doc[j:])
