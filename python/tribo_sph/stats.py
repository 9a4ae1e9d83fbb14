"""Statistics of mu(x) (steady part, orientation, stick-slip peaks and their spacing) and the
temperature rises and plateaus of the layers and regions."""

import numpy as np


def steady_mask(x, start_fraction=0.2):
    """True for the samples after start_fraction of the span of x."""
    x = np.asarray(x, dtype=float)
    if x.size == 0:
        return np.zeros(0, dtype=bool)
    lo, hi = np.nanmin(x), np.nanmax(x)
    return x >= lo + start_fraction * (hi - lo)


def steady_stats(dist, mu, start_fraction=0.2):
    """(mean, standard deviation) of mu over the part of the slide after start_fraction."""
    mu = np.asarray(mu, dtype=float)
    m = steady_mask(dist, start_fraction)
    if not m.any():
        return float("nan"), float("nan")
    return float(np.mean(mu[m])), float(np.std(mu[m]))


def orientation(mu):
    """-1 when the mean of mu is negative (friction against +x), else +1."""
    mu = np.asarray(mu, dtype=float)
    return -1.0 if mu.size and np.nanmean(mu) < 0 else 1.0


def find_stick_slip_peaks(dist, mu, prominence_frac=0.3, start_fraction=0.0, orient=None):
    """Positions (sub-sample, by a parabola through each peak and its neighbours) of the
    stick-slip peaks of the friction magnitude orient*mu (orient: +1, -1, None = by the sign
    of the mean). A peak must stand out by prominence_frac times the signal's spread (the
    5-95 % percentile range), so noise is ignored."""
    from scipy.signal import find_peaks
    x = np.asarray(dist, dtype=float)
    y = np.asarray(mu, dtype=float)
    m = steady_mask(x, start_fraction)
    x, y = x[m], y[m]
    if x.size < 3:
        return np.zeros(0)
    if orient is None:
        orient = orientation(y)
    y = orient * y
    spread = np.percentile(y, 95) - np.percentile(y, 5)
    if not spread > 0:
        return np.zeros(0)
    idx, _ = find_peaks(y, prominence=prominence_frac * spread)
    pos = []
    for i in idx:
        xi = x[i]
        if 0 < i < len(y) - 1:
            y0, y1, y2 = y[i - 1], y[i], y[i + 1]
            den = y0 - 2 * y1 + y2
            h1, h2 = x[i] - x[i - 1], x[i + 1] - x[i]
            if den < 0 and abs(h1 - h2) <= 1e-6 * max(h1, h2):
                xi = x[i] + 0.5 * h1 * (y0 - y2) / den
        pos.append(xi)
    return np.array(pos)


def peak_spacing(dist, mu, prominence_frac=0.3, start_fraction=0.0, orient=None):
    """Stick-slip peak spacing of mu(x): (median spacing, list of spacings); the paper finds
    the spacing equal to a_CG = 0.855 um. (nan, []) with fewer than two peaks."""
    pos = find_stick_slip_peaks(dist, mu, prominence_frac, start_fraction, orient)
    sp = np.diff(pos)
    if sp.size == 0:
        return float("nan"), []
    return float(np.median(sp)), [float(s) for s in sp]


def layer_rises(time_or_dist, temps):
    """Temperature rise of each column of temps (rows = samples): mean over the last 20 % of
    the time (or distance) axis minus the first value."""
    t = np.asarray(time_or_dist, dtype=float)
    T = np.asarray(temps, dtype=float)
    if T.ndim == 1:
        T = T[:, None]
    if T.shape[0] == 0:
        return np.full(T.shape[1], np.nan)
    last = t >= t.min() + 0.8 * (t.max() - t.min())
    if not last.any():
        last = np.zeros(len(t), dtype=bool)
        last[-1] = True
    return T[last].mean(axis=0) - T[0]


def plateau(time_or_dist, temps):
    """Mean over the last 20 % of the axis for each column."""
    T = np.asarray(temps, dtype=float)
    if T.ndim == 1:
        T = T[:, None]
    return layer_rises(time_or_dist, temps) + T[0]
