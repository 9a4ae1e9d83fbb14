"""The paper's scene reduced to one rigid, commensurate column: a check of the full SPH scene
and the tool behind the bounds of doc/results.md ("What the paper's model cannot give").

At the paper's spring constants the SPH bodies are about 1e4 times stiffer than every spring
(iron's K = 107.5 GPa over a_CG is ~1e8 nN/um per particle; the drive springs are 51-510
nN/um, the interface springs 1-10 nN/um), so the slider and the substrate move as rigid
bodies.  The substrate (L1 fixed, L2 and L3 elastic but loaded by ~100 nN in all) is held
fixed; the slider is one rigid body of the scene's 4000 particles, translating in x and z
(y stays 0 by symmetry).  Because the slider's bottom layer L4 is commensurate with the
substrate's top layer L3 (same lattice, periodic along y), each of the 400 L4 particles sees
the same L3 neighbourhood: one column stands for all.  The forces, as in
examples/friction-iron/in.friction-iron and doc/Howto_tribo_sph.rst:

  eq. (5)  Prandtl-Tomlinson springs on each slider particle, K = kv / V, anchors moving at V
           (all slider particles, or only the top layer: --drive top; --free-z drops the z
           components, so the load must rest on the contact)
  eq. (6)  interface springs of each L4 particle with the L3 sites within r0,
           F^a = -k_a (r - r0) r^a / r, k_x = 10.2, k_y = k_z = 1.02 nN/um (times --ks)
  eq. (4)  damping -m gamma (v - V) on each slider particle (gamma = 1e-3 1/us)
  load     the external pressure on the slider's top, 100 kPa x (20 a)^2 = 29.24 uN

integrated with the scheme of fix tribo/sph (velocity-Verlet positions, the forces at the
predicted velocity v + dt a, then the trapezoidal corrector) at the study's time step.  From
the forces on L4 it computes eqs. (7)-(9) as compute tribo/friction does (F_fri, F_nor: the
x and z sums of spring and interface forces over L4; mu = F_fri / F_nor), and the friction
heat of the work rule of pair tribo/interface (-F_int . v_rel, trapezoidal in time; the
substrate is at rest, so v_rel is the slider's velocity).

Its command line is examples/friction-iron/rigid_column.py (or python3 -m tribo_sph.rigid_column):

    /usr/bin/python3 rigid_column.py                     Case 2's mechanics, 50 m/s, full slide
    /usr/bin/python3 rigid_column.py --V 10 --length 2.565
    /usr/bin/python3 rigid_column.py --ks 501.8 --free-z --drive top --gamma 5 --V 1
    /usr/bin/python3 rigid_column.py --bounds            the bounds' numbers (no slide)
    /usr/bin/python3 rigid_column.py --out mu.dat        also mu(x) in the columns of mu.dat

Prints mean and standard deviation of mu over the steady part (the last 80 % of the slide,
as analyze.py), the peak of L4's z-spring force and where it occurs, the friction heat, and
the energy budget of the slide.  Temperature plays no part: in the paper's model it does not
act back on the mechanics (doc/results.md), so Cases 1-3 have one mechanics."""

import argparse
import json
import math
import sys

# the scene (examples/friction-iron/in.friction-iron)
A_CG = 0.855                 # um
MASS = 5.01                  # pg per particle
NX_SLIDER, NY, NZ_SLIDER = 20, 20, 10
N_SLIDER = NX_SLIDER * NY * NZ_SLIDER        # 4000 particles
N_L4 = NX_SLIDER * NY                        # 400 particles (and 400 in the top layer)
KX, KY, KZ = 0.2 * 51.0, 0.02 * 51.0, 0.02 * 51.0   # nN/um: k_x = 0.2 K(100 m/s), k_y = k_z
R0 = 1.2 * A_CG              # um, the interface cutoff (the smoothing length)
KV = 5100.0                  # nN/us: K V of the drive (K = 51 nN/um at 100 m/s)
GAMMA = 1e-3                 # 1/us
PRESSURE = 100.0             # kPa
SLIDE = 55.575               # um
DT = 5e-5                    # us, the study's time step (the input's default is 3e-5)
CP = 450.2                   # fJ/(pg K), iron at 300 K (potentials/Fe.thermal)
N_L2 = 89 * 20 * 8           # substrate layer L2
STEADY_FROM = 0.2            # the steady part: after the first 20 % of the slide


def interface_force(dx, gap, r0, k):
    """The interface force (x, z) on one L4 particle at x offset dx from an L3 site (any
    offset: the lattice is periodic) and height gap above L3, summed over the L3 sites within
    r0 (rows at y = 0, +-a, ...; the y forces cancel)."""
    kx, ky, kz = k
    n0 = math.floor(dx / A_CG)
    span = int(math.ceil(r0 / A_CG)) + 1
    fx = fz = 0.0
    g2 = gap * gap
    for l in range(-span + 1, span):
        ry2 = (l * A_CG) ** 2 + g2
        if ry2 >= r0 * r0:
            continue
        for n in range(n0 - span + 1, n0 + span + 1):
            rx = dx - n * A_CG
            r2 = rx * rx + ry2
            if r2 >= r0 * r0 or r2 == 0.0:
                continue
            r = math.sqrt(r2)
            c = (r0 - r) / r            # -(r - r0) / r > 0: compressed, pushes apart
            fx += kx * c * rx
            fz += kz * c * gap
    return fx, fz


def interface_energy_x(dx, gap, r0, kx):
    """U = sum k_x (r0 - r)^2 / 2 over the sites within r0: at a fixed height the x force of
    eq. (6) is -dU/dx (its x component is that of a central spring of stiffness k_x)."""
    n0 = math.floor(dx / A_CG)
    span = int(math.ceil(r0 / A_CG)) + 1
    u = 0.0
    for l in range(-span + 1, span):
        for n in range(n0 - span + 1, n0 + span + 1):
            r = math.sqrt((dx - n * A_CG) ** 2 + (l * A_CG) ** 2 + gap * gap)
            if r < r0:
                u += 0.5 * kx * (r0 - r) ** 2
    return u


def slide(V=50.0, length=SLIDE, dt=DT, ks=1.0, r0=R0, gamma=GAMMA, kv=KV, K=None,
          pressure=PRESSURE, v0=None, gap=A_CG, drive="all", free_z=False, every=10):
    """Runs the slide; returns a dict with the samples (every `every` steps, as fix ave/time
    10 1 10 in the scene) and the totals.  K (nN/um) overrides kv / V."""
    K = kv / V if K is None else K
    v0 = V if v0 is None else v0
    k = (ks * KX, ks * KY, ks * KZ)
    M = N_SLIDER * MASS
    n_drive = N_SLIDER if drive == "all" else N_L4        # particles with a drive spring
    l4_drive = drive == "all"                             # do L4's particles have one?
    kzdrive = 0.0 if free_z else K
    fload = -pressure * (NX_SLIDER * A_CG) ** 2           # nN, on the top layer
    nsteps = int(round(length / (V * dt)))

    # state: X, Z the slider's displacement from its start, vx, vz its velocity
    X = Z = 0.0
    vx, vz = v0, 0.0

    def forces(step, X, Z, vx, vz):
        t = step * dt
        sx = K * (V * t - X)                  # one particle's drive spring, x
        sz = -kzdrive * Z                     # and z (anchor at the start height)
        fx1, fz1 = interface_force(X, gap + Z, r0, k)
        Fx = n_drive * sx + N_L4 * fx1 - M * gamma * (vx - V)
        Fz = n_drive * sz + N_L4 * fz1 - M * gamma * vz + fload
        ffri_spr = N_L4 * sx if l4_drive else 0.0
        fnor_spr = N_L4 * sz if l4_drive else 0.0
        ffri_int, fnor_int = N_L4 * fx1, N_L4 * fz1
        q = -(ffri_int * vx + fnor_int * vz)              # work rule: -F_int . v_rel
        pdrive = V * n_drive * sx                         # power of the moving anchors
        pdamp = -M * gamma * ((vx - V) * vx + vz * vz)    # power of the damping (< 0: removed)
        return Fx, Fz, (ffri_spr, ffri_int, fnor_spr, fnor_int), q, pdrive, pdamp

    def espring(step, X, Z):
        t = step * dt
        return 0.5 * n_drive * (K * (V * t - X) ** 2 + kzdrive * Z * Z)

    samples = []

    def sample(step, X, parts):
        ffri = parts[0] + parts[1]
        fnor = parts[2] + parts[3]
        mu = ffri / fnor if fnor != 0.0 else 0.0
        samples.append((step, step * dt * V, mu, ffri, fnor) + parts)

    Fx, Fz, parts, q, pdrive, pdamp = forces(0, X, Z, vx, vz)
    sample(0, X, parts)
    e0 = 0.5 * M * (vx * vx + vz * vz) + espring(0, X, Z)
    Q = W = Edis = 0.0
    for step in range(1, nsteps + 1):
        ax0, az0 = Fx / M, Fz / M
        X += dt * vx + 0.5 * dt * dt * ax0
        Z += dt * vz + 0.5 * dt * dt * az0
        vxp, vzp = vx + dt * ax0, vz + dt * az0           # predicted velocity
        Fx, Fz, parts, q1, pdrive1, pdamp1 = forces(step, X, Z, vxp, vzp)
        vx = vxp + 0.5 * dt * (Fx / M - ax0)
        vz = vzp + 0.5 * dt * (Fz / M - az0)
        Q += 0.5 * dt * (q + q1)
        W += 0.5 * dt * (pdrive + pdrive1)
        Edis -= 0.5 * dt * (pdamp + pdamp1)
        q, pdrive, pdamp = q1, pdrive1, pdamp1
        if step % every == 0:
            sample(step, X, parts)
        if not (gap + Z > 0.0 and Z < 10.0 * A_CG):
            raise RuntimeError("rigid_column: the slider %s at step %d (x = %.3f um, z offset "
                               "%.3g um): nothing holds it against the load" %
                               ("passed through the substrate's top layer" if gap + Z <= 0.0
                                else "left the contact", step, X, Z))
    e1 = 0.5 * M * (vx * vx + vz * vz) + espring(nsteps, X, Z)
    wload = fload * Z                                     # work of the load (constant force)
    return dict(samples=samples, nsteps=nsteps, V=V, dt=dt, K=K, Q_fri=Q, W_anchor=W,
                W_load=wload, E_dis=Edis, dE_mech=e1 - e0,
                budget_residual=W + wload - (e1 - e0) - Edis - Q, X=X, Z=Z, vx=vx, vz=vz)


def summary(res):
    """mean and std of mu over the steady part, the L4 z-spring peak, the friction heat."""
    s = res["samples"]
    dist = [r[1] for r in s]
    lo, hi = min(dist), max(dist)
    steady = [r for r in s if r[1] >= lo + STEADY_FROM * (hi - lo)]
    mus = [r[2] for r in steady]
    mean = sum(mus) / len(mus)
    std = math.sqrt(sum((m - mean) ** 2 for m in mus) / len(mus))
    peak = max(s, key=lambda r: r[7])
    ffri = [r[3] for r in steady]
    fnor = [r[4] for r in steady]
    return dict(mu_mean=mean, mu_std=std, mean_abs_mu=sum(abs(m) for m in mus) / len(mus),
                ratio_of_means=(sum(ffri) / len(ffri)) / (sum(fnor) / len(fnor)),
                fnor_spring_peak=peak[7], fnor_spring_peak_at=peak[1],
                fnor_interface_mean=sum(r[8] for r in s) / len(s),
                Q_fri=res["Q_fri"], W_anchor=res["W_anchor"], W_load=res["W_load"],
                E_dis=res["E_dis"], dE_mech=res["dE_mech"],
                budget_residual=res["budget_residual"], nsteps=res["nsteps"])


def write_mu(res, path):
    with open(path, "w") as f:
        f.write("# rigid_column.py: the columns of the scene's mu.dat (fix ave/time of "
                "compute tribo/friction)\n")
        f.write("# TimeStep v_dist c_mu[1] c_mu[2] c_mu[3] c_mu[4] c_mu[5] c_mu[6] c_mu[7]\n")
        for r in res["samples"]:
            f.write("%d %s\n" % (r[0], " ".join("%.10g" % v for v in r[1:])))


def bounds(r0s=(R0, 1.68 * A_CG, 2.0 * A_CG), gaps=(1.0, 0.9, 0.8, 0.7, 0.6),
           pressure=PRESSURE, kv=KV):
    """The numbers behind the bounds of doc/results.md, from the scene's parameters: per L4
    column (one L4 particle over the L3 lattice) at each cutoff r0 and gap (in a_CG; the
    slider of the paper's scene stays between 0.66 a and a at 10-100 m/s), over one period
    in x: the largest and the mean push F_z, the largest lateral force |F_x|, the barrier
    max U - min U of U = sum k_x (r0 - r)^2 / 2, and the steepest slope |dF_x/dx|."""
    load = pressure * (NX_SLIDER * A_CG) ** 2
    M = N_SLIDER * MASS
    k = (KX, KY, KZ)
    xs = [A_CG * i / 400.0 for i in range(400)]
    rows = []
    for r0 in r0s:
        for g in gaps:
            gap = g * A_CG
            f = [interface_force(x, gap, r0, k) for x in xs]
            fx, fz = [v[0] for v in f], [v[1] for v in f]
            u = [interface_energy_x(x, gap, r0, KX) for x in xs]
            h = 1e-6
            slope = max(abs(interface_force(x + h, gap, r0, k)[0] -
                            interface_force(x - h, gap, r0, k)[0]) / (2 * h) for x in xs)
            fz_mean = sum(fz) / len(fz)
            rows.append(dict(r0=r0 / A_CG, gap=g, fz_max=max(fz), fz_mean=fz_mean,
                             fx_max=max(abs(v) for v in fx), barrier=max(u) - min(u),
                             slope=slope))
    # the largest push per column at any height (0.05 a to a) for each r0
    push_any = {}
    for r0 in r0s:
        push_any["%.2f" % (r0 / A_CG)] = max(interface_force(x, A_CG * j / 100.0, r0, k)[1]
                                              for x in xs[::8] for j in range(5, 101))
    heat_l4 = N_L4 * MASS * CP * 12.7
    return dict(
        load=load, load_per_column=load / N_L4, M=M, rows=rows, push_any_gap=push_any,
        drive_total={V: N_SLIDER * kv / V for V in (10.0, 50.0, 100.0)},
        omega_slider={V: math.sqrt(kv / V / MASS) for V in (10.0, 50.0, 100.0)},
        omega_washboard={V: 2 * math.pi * V / A_CG for V in (10.0, 50.0, 100.0)},
        heat=dict(L4_12_7K=heat_l4, L2_2_7K=N_L2 * MASS * CP * 2.7,
                  L2_0_7K=N_L2 * MASS * CP * 0.7, paper_work=0.3 * load * SLIDE,
                  mu_needed_L4=heat_l4 / (load * SLIDE), kinetic=0.5 * M * 50.0 ** 2,
                  diffusion_length=math.sqrt(80.2e3 * SLIDE / 50.0 / (7.86 * CP))))


def print_bounds(b):
    load, n4 = b["load"], N_L4
    print("load %.0f nN, %.2f nN per L4 column; slider mass %.0f pg" %
          (load, b["load_per_column"], b["M"]))
    print(" r0/a gap/a  Fz max  Fz mean  x(k) to carry  |Fx| max  N4|Fx|/load  barrier dU "
          " N4 dU/a  N4 dU/(a N4 Fz mean)  N4 max|dFx/dx|  mu_s=|Fx|max/Fz mean")
    for r in b["rows"]:
        print(" %4.2f %5.2f  %6.3f  %7.3f  %13.1f  %8.3f  %11.4f  %10.4f  %7.1f  %20.3f  %14.0f  %6.3f"
              % (r["r0"], r["gap"], r["fz_max"], r["fz_mean"], b["load_per_column"] / r["fz_mean"],
                 r["fx_max"], n4 * r["fx_max"] / load, r["barrier"], n4 * r["barrier"] / A_CG,
                 r["barrier"] / (A_CG * r["fz_mean"]), n4 * r["slope"],
                 r["fx_max"] / r["fz_mean"]))
    print("largest push per column at any height:", ", ".join(
        "r0 = %s a: %.3f nN (%.1f %% of the load)" % (k, v, 100 * v / b["load_per_column"])
        for k, v in b["push_any_gap"].items()))
    for V in (10.0, 50.0, 100.0):
        print("V = %3.0f m/s: drive %.3g nN/um in all; slider %.2f /us, washboard %.1f /us"
              % (V, b["drive_total"][V], b["omega_slider"][V], b["omega_washboard"][V]))
    h = b["heat"]
    print("heat (fJ): L4 +12.7 K %.3g, L2 +2.7 K %.3g (+0.7 K: %.3g); the paper's mu 0.3 x "
          "load x slide %.3g; mu needed for L4 alone %.2f; slider's kinetic energy at 50 m/s "
          "%.3g; diffusion length over the slide %.1f um" %
          (h["L4_12_7K"], h["L2_2_7K"], h["L2_0_7K"], h["paper_work"], h["mu_needed_L4"],
           h["kinetic"], h["diffusion_length"]))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--V", type=float, default=50.0, help="sliding velocity, m/s (50)")
    p.add_argument("--length", type=float, default=SLIDE, help="slide, um (55.575)")
    p.add_argument("--dt", type=float, default=DT, help="time step, us (5e-5, the study's)")
    p.add_argument("--ks", type=float, default=1.0, help="scale of k_x, k_y, k_z (1)")
    p.add_argument("--r0", type=float, default=R0 / A_CG, help="interface r0 in a_CG (1.2)")
    p.add_argument("--gap", type=float, default=1.0, help="initial gap L4-L3 in a_CG (1)")
    p.add_argument("--gamma", type=float, default=GAMMA, help="damping, 1/us (1e-3)")
    p.add_argument("--kv", type=float, default=KV, help="K V of the drive, nN/us (5100)")
    p.add_argument("--K", type=float, default=None, help="drive stiffness, nN/um (kv/V)")
    p.add_argument("--pressure", type=float, default=PRESSURE, help="load, kPa (100)")
    p.add_argument("--v0", type=float, default=None, help="initial x velocity, m/s (V)")
    p.add_argument("--drive", choices=("all", "top"), default="all",
                   help="drive springs on every slider particle (eq. 5) or the top layer")
    p.add_argument("--free-z", action="store_true", help="drive springs in x (and y) only")
    p.add_argument("--out", help="write mu(x) in the columns of the scene's mu.dat")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--bounds", action="store_true", help="print the bounds' numbers and stop")
    a = p.parse_args(argv)
    if a.bounds:
        b = bounds(kv=a.kv, pressure=a.pressure)
        if a.json:
            print(json.dumps(b, indent=1))
        else:
            print_bounds(b)
        return 0
    if a.V <= 0 or a.length <= 0 or a.dt <= 0:
        p.error("--V, --length and --dt must be positive")
    try:
        res = slide(V=a.V, length=a.length, dt=a.dt, ks=a.ks, r0=a.r0 * A_CG, gamma=a.gamma,
                    kv=a.kv, K=a.K, pressure=a.pressure, v0=a.v0, gap=a.gap * A_CG,
                    drive=a.drive, free_z=a.free_z)
    except RuntimeError as e:
        print(e, file=sys.stderr)
        return 1
    s = summary(res)
    if a.out:
        write_mu(res, a.out)
    if a.json:
        print(json.dumps(s, indent=1))
        return 0
    print("rigid column: V %g m/s, %d steps of %g us, %g um; K %g nN/um, interface x %g, "
          "r0 %g a, gamma %g 1/us" % (a.V, s["nsteps"], a.dt, a.length, res["K"], a.ks, a.r0,
                                      a.gamma))
    print("mu (steady part, last 80 %%): %+.4g +- %.4g  (mean |mu| %.4g; <F_fri>/<F_nor> %.4g)"
          % (s["mu_mean"], s["mu_std"], s["mean_abs_mu"], s["ratio_of_means"]))
    print("L4 z-spring force: peak %.1f nN at x = %.3f um; interface F_nor mean %.1f nN"
          % (s["fnor_spring_peak"], s["fnor_spring_peak_at"], s["fnor_interface_mean"]))
    print("friction heat (work rule) %.4g fJ" % s["Q_fri"])
    print("energy (fJ): anchors %.6g + load %.6g = mechanical %.6g + damping %.6g + heat "
          "%.4g; residual %.2g" % (s["W_anchor"], s["W_load"], s["dE_mech"], s["E_dis"],
                                   s["Q_fri"], s["budget_residual"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
