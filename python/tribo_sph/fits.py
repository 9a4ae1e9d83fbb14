"""Fits: the sigmoid T(t) of a layer's heating, and the friction coefficient over the
velocity, mu(V), in the exponential form and the paper's tanh form."""

import math

import numpy as np

from .constants import PAPER_TANH


def sigmoid(t, T0, dT, t0, w):
    z = np.clip(-(np.asarray(t, dtype=float) - t0) / w, -700, 700)
    return T0 + dT / (1.0 + np.exp(z))


def _sigmoid_jac(t, T0, dT, t0, w):
    s = sigmoid(t, 0.0, 1.0, t0, w)
    g = -dT * s * (1.0 - s) / w
    return np.column_stack([np.ones_like(s), s, g, g * (np.asarray(t, dtype=float) - t0) / w])


def fit_sigmoid(t, T):
    """Fit T(t) = T0 + dT / (1 + exp(-(t - t0)/w)); returns numpy array (T0, dT, t0, w).
    Raises RuntimeError where no fit is possible (a flat curve, too few points)."""
    from scipy.optimize import curve_fit
    t = np.asarray(t, dtype=float)
    T = np.asarray(T, dtype=float)
    ok = np.isfinite(t) & np.isfinite(T)
    t, T = t[ok], T[ok]
    if t.size < 5:
        raise RuntimeError("fit_sigmoid: fewer than 5 points")
    order = np.argsort(t)
    t, T = t[order], T[order]
    span = t[-1] - t[0]
    scale = np.ptp(T)
    if not span > 0 or not scale > 1e-9 * max(1.0, abs(T[0])):
        raise RuntimeError("fit_sigmoid: flat curve")
    # initial guesses: start value, plateau, half-rise time, 25-75 % width
    T0 = T[0]
    tail = t >= t[0] + 0.8 * span
    dT = T[tail].mean() - T0
    if abs(dT) < 0.05 * scale:
        dT = (T.max() - T0) if abs(T.max() - T0) > abs(T.min() - T0) else (T.min() - T0)
    frac = (T - T0) / dT

    def crossing(level):
        above = np.nonzero(frac >= level)[0]
        return t[above[0]] if above.size else t[0] + 0.5 * span
    t0 = crossing(0.5)
    w = (crossing(0.75) - crossing(0.25)) / (2 * math.log(3))
    if not w > 0:
        w = span / 20
    wmin = 1e-6 * span
    p0 = [T0, dT, t0, max(w, 2 * wmin)]
    lo = [-np.inf, -np.inf, t[0] - span, wmin]
    hi = [np.inf, np.inf, t[-1] + span, 10 * span]
    try:
        popt, _ = curve_fit(sigmoid, t, T, p0=p0, bounds=(lo, hi), jac=_sigmoid_jac,
                            max_nfev=2000, x_scale=[scale, scale, span, span])
    except (RuntimeError, ValueError) as e:
        raise RuntimeError("fit_sigmoid: %s" % e)
    return popt


def exponential(V, a, b, c):
    return a * (1.0 - np.exp(-b * np.asarray(V, dtype=float))) + c


def tanh_form(V, a, b, c, d):
    V = np.asarray(V, dtype=float)
    return a * np.tanh(b * V) + c * V ** 0.1 + d


def paper_tanh(V):
    """The paper's fit mu(V) = 0.1492 tanh(0.0781 V) + 0.0398 V^0.1 + 0.0931."""
    p = PAPER_TANH
    return tanh_form(V, p["a"], p["b"], p["c"], p["d"])


def _fit_separable(model, columns, V, mu):
    """Least squares of a model that is linear in all its parameters but b: scan b on a log
    grid (the linear ones by lstsq), then refine all of them with curve_fit."""
    from scipy.optimize import curve_fit
    V = np.asarray(V, dtype=float)
    mu = np.asarray(mu, dtype=float)
    ok = np.isfinite(V) & np.isfinite(mu)
    V, mu = V[ok], mu[ok]
    nlin = columns(V, 1.0).shape[1]
    if V.size < nlin + 1:
        raise RuntimeError("too few points (%d) for %d parameters" % (V.size, nlin + 1))
    vmin = max(np.min(np.abs(V[V != 0])) if np.any(V != 0) else 1.0, 1e-12)
    vmax = max(np.max(np.abs(V)), vmin)
    best = None
    for b in np.geomspace(0.01 / vmax, 20.0 / vmin, 300):
        A = columns(V, b)
        coef, *_ = np.linalg.lstsq(A, mu, rcond=None)
        r = float(np.sum((A @ coef - mu) ** 2))
        if best is None or r < best[0]:
            best = (r, b, coef)
    _, b, coef = best
    p0 = [coef[0], b] + list(coef[1:])
    try:
        popt, _ = curve_fit(model, V, mu, p0=p0, maxfev=20000, xtol=1e-14, ftol=1e-14, gtol=1e-14)
    except (RuntimeError, ValueError):
        popt = np.array(p0)
    return np.asarray(popt)


def fit_exponential(V, mu):
    """Fit mu(V) = a (1 - exp(-b V)) + c; returns numpy array (a, b, c)."""
    return _fit_separable(exponential,
                          lambda V, b: np.column_stack([1 - np.exp(-b * V), np.ones_like(V)]),
                          V, mu)


def fit_tanh(V, mu):
    """Fit the paper's form mu(V) = a tanh(b V) + c V^0.1 + d; returns (a, b, c, d)."""
    return _fit_separable(tanh_form,
                          lambda V, b: np.column_stack([np.tanh(b * V), V ** 0.1,
                                                        np.ones_like(V)]),
                          V, mu)
