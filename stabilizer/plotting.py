"""Plots of finished results. The only module that imports matplotlib."""

from __future__ import annotations

import numpy as np

__all__ = ["plot_response"]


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
