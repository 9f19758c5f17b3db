"""Plots of finished results. The only module that imports matplotlib."""

from __future__ import annotations

import numpy as np

__all__ = ["plot_response", "plot_tuning"]


def _segments(eta, values, mask):
    """Split a branch into runs where ``mask`` holds, so a plot line never bridges gaps."""
    idx = np.flatnonzero(mask)
    if idx.size == 0:
        return []
    breaks = np.flatnonzero(np.diff(idx) > 1) + 1
    return [(eta[run], values[run]) for run in np.split(idx, breaks)]


def plot_response(response, ax=None, quantities=None, label=None):
    """Plot a :class:`~stabilizer.response.FrequencyResponse`.

    Stable solutions are drawn solid, unstable ones dashed.

    Parameters
    ----------
    response : FrequencyResponse
    ax : matplotlib Axes or sequence of Axes, optional
        One axes per quantity; created if omitted.
    quantities : sequence of str, optional
        Any of "R", "r", "w0"; default R and r, plus w0 for System II.
    label : str, optional
        Legend label for the curves.

    Returns
    -------
    list of matplotlib Axes
    """
    import matplotlib.pyplot as plt

    if quantities is None:
        quantities = ["R", "r"] + (["w0"] if response.system.name == "II" else [])
    if ax is None:
        _, axes = plt.subplots(len(quantities), 1, sharex=True, figsize=(6, 2.4 * len(quantities)))
        axes = np.atleast_1d(axes).tolist()
    else:
        axes = np.atleast_1d(ax).tolist()
    ylabels = {"R": "R [rad]", "r": "r [-] (units of l)", "w0": "w0 [-] (units of l)"}
    for name, axis in zip(quantities, axes):
        values = getattr(response, name)
        colour = None
        for k in range(values.shape[1]):
            v = values[:, k]
            ok = ~np.isnan(v)
            for stable, style in ((True, "-"), (False, "--")):
                for x, y in _segments(response.eta, v, ok & (response.stable[:, k] == stable)):
                    (line,) = axis.plot(x, y, style, color=colour,
                                        label=label if colour is None else None)
                    colour = line.get_color()
        axis.set_ylabel(ylabels[name])
        axis.grid(True, alpha=0.3)
    axes[-1].set_xlabel("η = ω/ω0 [-]")
    if label:
        axes[0].legend()
    return axes


def plot_tuning(result, ax=None, eta=None, condition: int = 0):
    """R(η) of a tuned design against the bare pendulum, with the band shaded.

    Parameters
    ----------
    result : TuningResult
    ax : matplotlib Axes, optional
    eta : array_like, optional
        Frequencies to plot; default the band widened by half its width each side.
    condition : int
        Which loading condition (robust tuning).
    """
    import matplotlib.pyplot as plt

    from .response import frequency_response

    if ax is None:
        _, ax = plt.subplots(figsize=(6, 3.2))
    a, b = result.band
    if eta is None:
        width = b - a
        eta = np.linspace(max(1e-3, a - 0.5 * width), b + 0.5 * width, 1201)
    p = result.condition_params[condition]
    tuned = frequency_response(result.system, p, eta)
    bare = frequency_response(result.system, p.replace(mu=0.0), eta)
    plot_response(bare, ax=[ax], quantities=["R"], label="bare")
    plot_response(tuned, ax=[ax], quantities=["R"], label=f"tuned ({result.objective})")
    ax.axvspan(a, b, color="0.9", zorder=0)
    ax.plot([result.certified_peak_eta], [result.certified_peak_R], "kx", label="certified peak")
    ax.legend()
    return ax
