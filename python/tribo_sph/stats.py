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


def integrated_autocorrelation(x, c=5.0):
    """The integrated autocorrelation time of the series x, in samples, with Sokal's
    automatic window (A. D. Sokal, "Monte Carlo methods in statistical mechanics", 1996):
    tau(M) = 1/2 + sum_{k=1..M} rho(k), M the smallest lag with M >= c tau(M).  rho from the
    FFT of the series less its mean.  Returns (tau, M); tau = 1/2 for white noise."""
    x = np.asarray(x, dtype=float)
    n = x.size
    if n < 2:
        return float("nan"), 0
    y = x - x.mean()
    var = np.dot(y, y) / n
    if not var > 0:
        return 0.5, 0
    f = np.fft.rfft(y, 2 * n)
    acf = np.fft.irfft(f * np.conj(f))[:n] / (n * var)
    tau = 0.5
    for m in range(1, n):
        tau += acf[m]
        if m >= c * tau:
            return float(tau), m
    return float(tau), n - 1


def mean_se(x, c=5.0):
    """The mean of a correlated series and its standard error from the integrated
    autocorrelation time, se = sqrt(2 tau var / N) (not from fixed blocks, which understate it
    when a block is not much longer than the correlation).  Returns a dict: mean, se, tau
    (samples), neff = N / (2 tau) (the effectively independent samples) and reliable (neff >=
    10 and the window M below N / 4: else the series is too short for its own correlation and
    the se is a lower bound)."""
    x = np.asarray(x, dtype=float)
    n = x.size
    tau, m = integrated_autocorrelation(x, c)
    if n < 2 or not np.isfinite(tau):
        return {"mean": float(np.mean(x)) if n else float("nan"), "se": float("nan"),
                "tau": tau, "neff": float(n), "reliable": False}
    tau = max(tau, 0.5)
    var = float(np.var(x))
    neff = n / (2.0 * tau)
    return {"mean": float(np.mean(x)), "se": float(np.sqrt(var / neff)), "tau": tau,
            "neff": neff, "reliable": bool(neff >= 10.0 and m < n / 4)}
