#!/usr/bin/python3
"""A weak-scaling estimate for TRIBO-SPH scenes on 64-1024 MPI ranks, from what one rank moves
per step (doc/performance.md, "Communication per step") and what it computes.

The model, per rank and step, for a cubic subdomain of n particles on a simple cubic lattice
inside a large brick decomposition (3-D, every neighbour another rank):
  ghosts      g(n) = (n^(1/3) + 2 r)^3 - n, r = the ghost cut-off in lattice spacings
              (checked against LAMMPS's count, bench/parallel/in.ghosts on 8 ranks);
  compute     t_c = n / s, s the one-rank speed (atom-steps per second) measured here;
  messages    each forward or reverse communication: 6 messages (two per dimension) of
              g/6 ghosts on average, w values of 8 bytes each, so
              t_m = 6 alpha + 8 g w / beta per communication;
  reductions  k allreduces of a few values per step (the load's fix aveforce, the thermo and
              the ave/time output on their steps, the hub's adaptive step): 2 log2(P) alpha each;
  efficiency  t_c / (t_c + sum t_m + k 2 log2(P) alpha).
It leaves out: load imbalance (measured separately: bench/parallel/run-contact.sh), the
reneighbouring steps' exchange and borders (every 10-50 steps here), contention for memory
bandwidth between the ranks of one node (which lowers s, not the efficiency as defined here),
and overlap of communication with computation (LAMMPS has none in these paths).
Two bandwidths by default: 0.4 GB/s per rank (every message off the node, a 25 GB/s network
card shared by 64 ranks) and 4 GB/s (most neighbours on the same node, through shared memory).
usage: weak_scaling.py [alpha_us (2)] [beta_GB_per_s_per_rank (0.4 and 4)]"""
import math
import sys

alpha = float(sys.argv[1]) * 1e-6 if len(sys.argv) > 1 else 2e-6
betas = [float(sys.argv[2]) * 1e9] if len(sys.argv) > 2 else [0.4e9, 4e9]

# ghost cut-off / lattice spacing: the support 3h (h = 1.2 a) plus the skin (0.3 a in the
# scenes; the bench block's 0.1 um = 0.117 a)
R = 3.6 + 0.3
# values per ghost atom moved per step (forward, reverse), per scene, from the table of
# doc/performance.md; the counts of communications are those of newton on
SCENES = {
    # the reference block: x, v; the hub (rho, S, T, kappa); f; the sums (drho, du, L)
    "reference block (stress, conduction)": {"forward": [6, 9], "reverse": [3, 11],
                                              "speed": 6.6e5},
    # the rough scene: the block's, plus the plastic state, heat dissipated, and the
    # contact's count (one back, one out) and its heat and pressure
    "rough contact (plastic, line of centres)": {"forward": [6, 11, 1],
                                                  "reverse": [3, 12, 1, 2], "speed": 3.9e5},
}
ALLREDUCES = 4


def ghosts(n):
    return (n ** (1.0 / 3.0) + 2.0 * R) ** 3 - n


def efficiency(n, scene, ranks, beta):
    tc = n / scene["speed"]
    g = ghosts(n)
    tm = sum(6 * alpha + 8.0 * g * w / beta for w in scene["forward"] + scene["reverse"])
    tr = ALLREDUCES * 2.0 * math.log2(ranks) * alpha
    return tc / (tc + tm + tr), tm / tc, g / n


for beta, (name, scene) in ((b, sc) for b in betas for sc in SCENES.items()):
    print(f"\nalpha {alpha * 1e6:g} us per message, beta {beta / 1e9:g} GB/s per rank, "
          f"ghost cut-off {R} a")
    print(f"{name}: {len(scene['forward'])} forward, {len(scene['reverse'])} reverse "
          f"communications per step, {sum(scene['forward']) + sum(scene['reverse'])} values "
          f"per ghost; one rank {scene['speed'] / 1e3:.0f} katom-step/s")
    print("| particles per rank | ghosts / owned | messages / compute | " +
          " | ".join(f"efficiency at {p} ranks" for p in (64, 256, 1024)) + " |")
    print("| --- | --- | --- |" + " --- |" * 3)
    for n in (1e4, 1e5, 1e6):
        row = [efficiency(n, scene, p, beta) for p in (64, 256, 1024)]
        print(f"| {n:.0e} | {row[0][2]:.2f} | {row[0][1]:.3f} | " +
              " | ".join(f"{e[0]:.3f}" for e in row) + " |")
