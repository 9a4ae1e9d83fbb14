"""Tables and figures of the friction-rough study (examples/friction-rough/run-rough-study):
the model's hardness, the real contact area and mu against load, mu against speed and start
temperature, the flash temperatures against Jaeger's moving band and the partition against
Blok's, the sources of the heat, the energy budget, two lattice spacings, slab and 3-D.

    /usr/bin/python3 -m tribo_sph.rough_study RUNS [FIGDIR]

prints the markdown tables of doc/results.md and writes the figures into FIGDIR."""

import math
import os
import sys

import numpy as np

from . import jaeger, rough, rough_scene

# iron at 300 K (potentials/Fe.thermal: kappa 80.2 W/(m K), Cp 450.2 J/(kg K)), SI
K_IRON, CP_IRON, RHO_IRON = 80.2, 450.2, 7870.0
KAPPA_IRON = K_IRON / (RHO_IRON * CP_IRON)
E_IRON = 9 * 166.2e9 * 81.47e9 / (3 * 166.2e9 + 81.47e9)
SIGMA_Y0 = 175e6    # Johnson-Cook's A, Pa


def indentation(rundir):
    """(depth um, mean pressure GPa) of in.indent's output."""
    d = np.loadtxt(os.path.join(rundir, "indent.dat"), ndmin=2)
    return d[:, 1], d[:, 3] * 1e-6    # kPa -> GPa


def hardness(rundir, depth=0.5):
    """The mean pressure under the punch at the given depth (um), GPa."""
    z, p = indentation(rundir)
    return float(np.interp(depth, z, p))


def face_slope(ridged, n, length, seed, rms=0.4, lam_long=32.0, lam_short=2.0, hurst=0.8):
    """The rms slope of the combined face (substrate + slider heights) as the generator
    made it (before the lattice's rounding)."""
    h1 = rough.self_affine(n, length, hurst, rms, lam_long, lam_short, seed, ridged=ridged)
    h2 = rough.self_affine(n, length, hurst, rms, lam_long, lam_short, seed + 1000003,
                           ridged=ridged)
    h = h1 + h2
    q = 2 * np.pi * np.fft.fftfreq(n, d=length / n)
    if ridged:
        g = np.fft.ifft(1j * q * np.fft.fft(h)).real
        return float(np.sqrt(np.mean(g ** 2)))
    hq = np.fft.fft2(h)
    gx = np.fft.ifft2(1j * q[:, None] * hq).real
    gy = np.fft.ifft2(1j * q[None, :] * hq).real
    return float(np.sqrt(np.mean(gx ** 2 + gy ** 2)))


def persson_area(p, slope, modulus=E_IRON, nu=0.29):
    """Persson's elastic contact area fraction erf(sqrt(2) p / (E* h'_rms)) (small load:
    sqrt(8/pi) p / (E* h'_rms)), E* = E / (2 (1 - nu^2)) for two equal bodies."""
    estar = modulus / (2 * (1 - nu * nu))
    return math.erf(math.sqrt(2.0) * p / (estar * slope))


def patch_half_width(rundir, a, lx):
    """Mean half-width (um) of the contact patches over the snapshots of contact.dump."""
    widths = [w for snap in rough_scene.snapshots(os.path.join(rundir, "contact.dump"))
              for _, w in rough_scene.patches(snap, a, lx)]
    return 0.5 * float(np.mean(widths)) if widths else float("nan")


def flash(rundir, s):
    """Jaeger's band for the run's junctions: the patch half-width l, the flux q of the
    friction power over the real area, Pe, Blok's partition (the slider's pad a slab of its
    thickness, its top held), the substrate's maximum rise for its share, and the
    measured."""
    p = rough_scene.parameters(rundir)
    d = rough_scene.read(rundir)
    steady = d["dist"] >= 0.25 * d["dist"][-1]
    power = float(np.mean(d["ffric"][steady])) * 1e-9 * p["V"]        # W
    area = float(np.mean(d["Ar"][steady])) * 1e-12                   # m^2
    l = patch_half_width(rundir, p["a"], p["lx"]) * 1e-6
    V = p["V"]
    q = power / area
    pe = jaeger.peclet(l, V, KAPPA_IRON)
    thick = 4e-6
    blok = jaeger.blok_partition_band(l, V, K_IRON, KAPPA_IRON, k1=K_IRON, H=thick)
    _, rise2 = jaeger.band_max_rise(blok.f2 * q, l, V, K_IRON, KAPPA_IRON)
    return {"l_um": l * 1e6, "q_GW_m2": q * 1e-9, "Pe": pe, "blok_slider": blok.f1,
            "jaeger_dTmax": rise2, "dTmax_substrate": s["dTmax_substrate"],
            "dTmax_slider": s["dTmax_slider"], "slider_share": s["slider_share"]}


def collect(top):
    runs = {}
    for name in sorted(os.listdir(top)):
        d = os.path.join(top, name)
        if os.path.isfile(os.path.join(d, "rough.dat")):
            try:
                runs[name] = rough_scene.summary(d)
            except (ValueError, IndexError):
                continue
    return runs


def tables(top):
    runs = collect(top)
    out = []
    h_dyn = hardness(os.path.join(top, "indent"))
    h_sta = hardness(os.path.join(top, "indent-static"))
    out.append("| indentation (plane strain, flat punch 4 um, 10 m/s) | p at 0.25 um | "
               "p at 0.5 um | p at 1 um |")
    out.append("| --- | --- | --- | --- |")
    for label, name in (("Johnson-Cook with its rate term (C = 0.06)", "indent"),
                        ("without it (C = 0)", "indent-static")):
        r = os.path.join(top, name)
        out.append(f"| {label} | " + " | ".join(
            f"{hardness(r, z):.3g} GPa" for z in (0.25, 0.5, 1.0)) + " |")
    out.append("")
    slope = face_slope(True, 64, 32.0, 1)
    out.append(f"H (at 0.5 um) = {h_dyn:.3g} GPa (rate term), {h_sta:.3g} GPa (static); rms "
               f"slope of the combined slab face h'_rms = {slope:.3g}")
    out.append("")
    out.append("| run | P (MPa) | V (m/s) | T0 (K) | mu | A_r/A | P/H | Persson (elastic) | "
               "slip share | plastic share | budget | heat check | dT_max slider / substrate"
               " (K) |")
    out.append("| --- " * 13 + "|")
    for name, s in runs.items():
        # the hardness at the punch's rate (10 m/s), the rate of the slide's junctions
        ph = s["P_MPa"] * 1e-3 / h_dyn
        pa = persson_area(s["P_MPa"] * 1e6, slope)
        out.append(f"| {name} | {s['P_MPa']:.0f} | {s['V']:.0f} | {s['T0']:.0f} | "
                   f"{s['mu']:.3f} +- {s['mu_se']:.3f} | {s['Ar_fraction']:.3f} | {ph:.3f} | "
                   f"{pa:.3f} | {s['slip_share']:.3f} | {s['plastic_share']:.3f} | "
                   f"{s['budget']:.1e} | {s['heat_check']:.1e} | "
                   f"{s['dTmax_slider']:.1f} / {s['dTmax_substrate']:.1f} |")
    out.append("")
    out.append("| run | l (um) | q (GW/m^2) | Pe | Blok: slider share | measured slider share | "
               "Jaeger dT_max (substrate) | measured dT_max substrate / slider |")
    out.append("| --- " * 8 + "|")
    for name, s in runs.items():
        if "fine" in name or "3d" in name:
            continue
        f = flash(os.path.join(top, name), s)
        out.append(f"| {name} | {f['l_um']:.2f} | {f['q_GW_m2']:.3g} | {f['Pe']:.2g} | "
                   f"{f['blok_slider']:.2f} | {f['slider_share']:.2f} | "
                   f"{f['jaeger_dTmax']:.1f} | {f['dTmax_substrate']:.1f} / "
                   f"{f['dTmax_slider']:.1f} |")
    return "\n".join(out), runs, h_dyn, h_sta, slope


def figures(top, figdir, runs, h_dyn, slope):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(figdir, exist_ok=True)
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
    for v, mark in ((10, "o"), (30, "s")):
        sel = [s for n, s in runs.items() if n.startswith("P") and f"_V{v}" in n and
               n.endswith(f"V{v}")]
        sel.sort(key=lambda s: s["P_MPa"])
        P = np.array([s["P_MPa"] for s in sel])
        ax[0].errorbar(P, [s["mu"] for s in sel], [s["mu_se"] for s in sel], marker=mark,
                       label=f"tau yield, {v} m/s", capsize=3)
        ax[1].plot(P, [s["Ar_fraction"] for s in sel], mark + "-", label=f"model, {v} m/s")
    weak = sorted([s for n, s in runs.items() if "tau30" in n], key=lambda s: s["P_MPa"])
    if weak:
        ax[0].errorbar([s["P_MPa"] for s in weak], [s["mu"] for s in weak],
                       [s["mu_se"] for s in weak], marker="^", label="tau 30 MPa, 10 m/s",
                       capsize=3)
    pp = np.geomspace(20, 400, 50)
    k_yield = SIGMA_Y0 / math.sqrt(3) * 1e-9
    ax[0].axhline(k_yield / h_dyn, color="gray", ls=":", label="tau/H (tau = A/sqrt 3)")
    ax[0].axhline(0.03 / h_dyn, color="gray", ls="--", label="tau/H (tau = 30 MPa)")
    ax[0].set(xscale="log", xlabel="nominal pressure P (MPa)", ylabel="mu")
    ax[0].legend(fontsize=7)
    ax[1].plot(pp, pp * 1e-3 / h_dyn, "k--", label="P/H")
    ax[1].plot(pp, [persson_area(x * 1e6, slope) for x in pp], "k:", label="Persson, elastic")
    ax[1].set(xscale="log", yscale="log", xlabel="nominal pressure P (MPa)",
              ylabel="real contact area A_r/A")
    ax[1].legend(fontsize=7)
    vs = sorted([s for n, s in runs.items() if n.startswith("P1e5_V") and "_T" not in n and
                 "tau" not in n and "fine" not in n and "3d" not in n], key=lambda s: s["V"])
    ax[2].errorbar([s["V"] for s in vs], [s["mu"] for s in vs], [s["mu_se"] for s in vs],
                   marker="o", label="against V (300 K)", capsize=3)
    ts = sorted([s for n, s in runs.items() if n == "P1e5_V10" or "_V10_T" in n],
                key=lambda s: s["T0"])
    ax2 = ax[2].twiny()
    ax2.errorbar([s["T0"] for s in ts], [s["mu"] for s in ts], [s["mu_se"] for s in ts],
                 marker="s", color="C3", label="against T0 (10 m/s)", capsize=3)
    ax[2].set(xscale="log", xlabel="V (m/s)", ylabel="mu (100 MPa)")
    ax2.set_xlabel("start temperature T0 (K)", color="C3")
    ax[2].legend(fontsize=7, loc="lower left")
    ax2.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "rough-friction.png"), dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
    for name, label in (("indent", "C = 0.06"), ("indent-static", "C = 0")):
        z, p = indentation(os.path.join(top, name))
        ax[0].plot(z, p, label=label)
    ax[0].set(xlabel="depth (um)", ylabel="mean pressure under the punch (GPa)")
    ax[0].legend(fontsize=8)
    for name in ("P1e5_V10", "P1e5_V100", "P3e5_V10"):
        if name in runs:
            d = rough_scene.read(os.path.join(top, name))
            ax[1].plot(d["dist"], d["tmaxb"], label=name + " substrate")
            ax[1].plot(d["dist"], d["tmaxs"], "--", label=name + " slider")
    ax[1].set(xlabel="distance slid (um)", ylabel="hottest particle (K)")
    ax[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "rough-indent-flash.png"), dpi=120)
    plt.close(fig)


def main(argv):
    top = argv[0]
    text, runs, h_dyn, h_sta, slope = tables(top)
    print(text)
    if len(argv) > 1:
        figures(top, argv[1], runs, h_dyn, slope)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
