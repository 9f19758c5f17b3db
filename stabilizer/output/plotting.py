"""Plots of finished results (they compute nothing). The only module that imports matplotlib."""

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


def plain(text) -> str:
    """User text (a vessel name) as literal figure text: matplotlib would read ``$…$`` as mathtext
    (and fail on bad TeX); control characters are shown as escapes."""
    out = str(text).replace("$", r"\$")
    return "".join(c if c.isprintable() else f"\\x{ord(c):02x}" for c in out)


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
        quantities = ["R", "r"] + (["w0"] if response.model.has_offset else [])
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

    if ax is None:
        _, ax = plt.subplots(figsize=(6, 3.2))
    a, b = result.band
    if eta is None:
        width = b - a
        eta = np.linspace(max(1e-3, a - 0.5 * width), b + 0.5 * width, 1201)
    tuned = result.response(eta, condition)
    bare = result.bare_response(eta, condition)
    plot_response(bare, ax=[ax], quantities=["R"], label="bare")
    plot_response(tuned, ax=[ax], quantities=["R"], label=f"tuned ({result.objective})")
    ax.axvspan(a, b, color="0.9", zorder=0)
    ax.plot([result.certified_peak_eta], [result.certified_peak_R], "kx", label="certified peak")
    ax.legend()
    return ax


def plot_simulation(result, ax=None):
    """Steady-state extremes [φ] and [w] of a :class:`~stabilizer.nonlinear.SimulationResult`:
    dots, hollow where the response is not periodic."""
    import matplotlib.pyplot as plt

    if ax is None:
        _, axes = plt.subplots(2, 1, sharex=True, figsize=(6, 4.8))
    else:
        axes = np.atleast_1d(ax).tolist()
    periodic = result.periodic
    for axis, (hi, lo, label) in zip(axes, ((result.phi_max, result.phi_min, "[φ] [rad]"),
                                           (result.w_max, result.w_min, "[w] [-] (units of l)"))):
        for values in (hi, lo):
            axis.plot(result.eta[periodic], values[periodic], ".", color="C0", ms=3)
            if (~periodic).any():
                axis.plot(result.eta[~periodic], values[~periodic], "o", mfc="none", color="C3", ms=3)
        axis.set_ylabel(label)
        axis.grid(True, alpha=0.3)
    axes[-1].set_xlabel("η = ω/ω0 [-]")
    axes[0].set_title(f"{result.model.label}, simulation ({result.sweep})", fontsize=9)
    return axes


def plot_periodic(result, ax=None):
    """max |φ| and the extremes of w of the periodic orbits; unstable ones dashed."""
    import matplotlib.pyplot as plt

    if ax is None:
        _, axes = plt.subplots(2, 1, sharex=True, figsize=(6, 4.8))
    else:
        axes = np.atleast_1d(ax).tolist()
    for b in np.unique(result.branch):
        sel = result.branch == b
        order = np.argsort(result.eta[sel])
        for stable, style in ((True, "-"), (False, "--")):
            mask = (result.stable[sel] == stable)[order]
            for values, axis in ((result.R, axes[0]), (result.w_max, axes[1]), (result.w_min, axes[1])):
                x = np.where(mask, result.eta[sel][order], np.nan)
                axis.plot(x, np.where(mask, values[sel][order], np.nan), style, color=f"C{b % 10}")
    axes[0].set_ylabel("R = max|φ| [rad]")
    axes[1].set_ylabel("[w] [-] (units of l)")
    axes[-1].set_xlabel("η = ω/ω0 [-]")
    for axis in axes:
        axis.grid(True, alpha=0.3)
    return axes


def plot_comparison(comparison, axes=None):
    """R(η) and [w](η) by every model against the exact periodic orbits, and the errors."""
    import matplotlib.pyplot as plt

    if axes is None:
        _, axes = plt.subplots(3, 1, sharex=True, figsize=(6.4, 7.5))
    c = comparison
    low, high = c.harmonics
    style = {
        "paper": ("-", "C1", "paper's harmonic balance"),
        "improved": ("-.", "C2", f"{low}-harmonic balance, full equations"),
        "multiharmonic": (":", "C4", f"{high}-harmonic balance"),
        "simulation": (".", "k", "simulation (dots)"),
    }
    axes[0].plot(c.eta, c.exact["R"], "-", color="C0", lw=2.5, alpha=0.5, label="exact periodic orbit")
    axes[1].plot(c.eta, c.exact["w_max"], "-", color="C0", lw=2.5, alpha=0.5)
    axes[1].plot(c.eta, c.exact["w_min"], "-", color="C0", lw=2.5, alpha=0.5)
    for m, v in c.values.items():
        ls, col, label = style[m]
        kw = dict(ms=3) if ls == "." else {}
        axes[0].plot(c.eta, v["R"], ls, color=col, label=label, **kw)
        axes[1].plot(c.eta, v["w_max"], ls, color=col, **kw)
        axes[1].plot(c.eta, v["w_min"], ls, color=col, **kw)
        err = np.abs(c.errors[m]["R"])
        axes[2].semilogy(c.eta, np.where(err > 0, err, np.nan), ls, color=col, **kw)
    axes[0].set_ylabel("[φ] = max|φ| [rad]")
    axes[1].set_ylabel("[w] [-] (units of l)")
    axes[2].set_ylabel("|error in [φ]| [rad]")
    axes[2].set_xlabel("η = ω/ω0 [-]")
    p = c.params
    axes[0].set_title(f"{c.model.label}: ε = {p.eps:g}, μ = {p.mu:g}, α = {p.alpha:g}, κ0 = {p.kappa0:g}, "
                      f"κ = {p.kappa:g}, Q = {p.Q:g}", fontsize=9)
    axes[0].legend(fontsize=7)
    for axis in axes:
        axis.grid(True, alpha=0.3, which="both")
    return axes


# ---------------------------------------------------------------------------------------
# report figures
# ---------------------------------------------------------------------------------------
def figure_to_svg(fig) -> str:
    """A figure as an inline SVG element (text kept as text: ``svg.fonttype: none``)."""
    import io

    import matplotlib
    import matplotlib.pyplot as plt

    buffer = io.StringIO()
    with matplotlib.rc_context({"svg.fonttype": "none", "font.family": "DejaVu Sans"}):
        fig.savefig(buffer, format="svg", bbox_inches="tight")
    plt.close(fig)
    text = buffer.getvalue()
    return text[text.index("<svg"):]


def plot_design_curves(row):
    """Roll, stroke (and offset, where the model has one) against η for the bare vessel, the
    reference and tuned absorbers, ±5 % detuning and the exact response of the full equations."""
    import matplotlib.pyplot as plt

    model = row.mapping.model
    GM, H = row.mapping.GM, row.mapping.vessel.wave_height
    panels = 3 if model.has_offset else 2
    fig, axes = plt.subplots(panels, 1, sharex=True, figsize=(7.0, 2.5 * panels + 0.6))
    styles = {"bare": dict(color="0.45", lw=1.2, label="bare vessel"),
              "reference": dict(color="C2", lw=1.0, ls=":", label="reference absorber"),
              "Q -5 %": dict(color="C1", lw=0.9, alpha=0.8, label="tuned, Q −5 %"),
              "Q +5 %": dict(color="C3", lw=0.9, alpha=0.8, label="tuned, Q +5 %"),
              "tuned": dict(color="C0", lw=2.0, label="tuned absorber")}
    scale = {"R": np.degrees(1.0), "r": GM, "w0": GM}
    for name, style in styles.items():
        resp = row.curves.get(name)
        if resp is None:
            continue
        for axis, q in zip(axes, ("R", "r", "w0")):
            if name == "bare" and q != "R":
                continue
            values = getattr(resp, q) * scale[q]
            first = True
            for k in range(values.shape[1]):
                v = values[:, k]
                for stable, ls in ((True, style.get("ls", "-")), (False, "--")):
                    mask = ~np.isnan(v) & (resp.stable[:, k] == stable)
                    for x, y in _segments(resp.eta, v, mask):
                        kw = dict(style, ls=ls)
                        if not first:
                            kw.pop("label", None)
                        axis.plot(x, y, **kw)
                        first = False
    if row.nonlinear is not None:
        nl = row.nonlinear
        for axis, (values, label) in zip(axes[:2], ((nl.R * scale["R"], "full equations (exact periodic)"),
                                                    (0.5 * (nl.w_max - nl.w_min) * GM, None))):
            axis.plot(nl.eta[nl.stable], values[nl.stable], "o", ms=3, color="k", label=label)
            if (~nl.stable).any():
                axis.plot(nl.eta[~nl.stable], values[~nl.stable], "o", ms=3, mfc="none", color="k",
                          label="full equations, unstable" if label else None)
    a, b = row.result.band if row.result is not None else (np.nan, np.nan)
    for axis in axes:
        if a < b:
            axis.axvspan(a, b, color="0.92", zorder=0)
        axis.grid(True, alpha=0.3)
    per = " per m wave height" if model.linear else f" (H = {H:g} m)"
    axes[0].set_ylabel(f"roll amplitude [deg]{per if H == 1 or not model.linear else ''}")
    axes[1].set_ylabel("absorber stroke [m]")
    if panels == 3:
        axes[2].set_ylabel("absorber offset w0·GM [m]")
    axes[-1].set_xlabel("η = ω/ω0 [-] (shaded: tuning band)")
    handles, labels = [], []
    for axis in axes:
        for h, lab in zip(*axis.get_legend_handles_labels()):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=8, frameon=False)
    axes[0].set_title(f"{plain(row.name)}: response curves (harmonic balance; wave height {H:g} m)", fontsize=10)
    fig.tight_layout(rect=(0, 0.07 if panels == 3 else 0.09, 1, 1))
    return fig


def plot_qk_map(row):
    """Peak roll over the band on a (Q, κ) map around the optimum."""
    import matplotlib.pyplot as plt

    m = row.qk_map
    Q, k, peak = np.array(m["Q"]), np.array(m["kappa"]), np.degrees(np.array(m["peak_R"]))
    fig, ax = plt.subplots(figsize=(6.2, 4.4))
    levels = np.linspace(peak.min(), np.percentile(peak, 95), 16)
    cs = ax.contourf(Q, k, peak, levels=levels, cmap="viridis", extend="max")
    ax.contour(Q, k, peak, levels=levels[::3], colors="w", linewidths=0.5)
    ax.set_yscale("log")
    from matplotlib.ticker import FormatStrFormatter

    ax.yaxis.set_major_formatter(FormatStrFormatter("%.3g"))
    ax.yaxis.set_minor_formatter(FormatStrFormatter("%.3g"))
    bar = fig.colorbar(cs, ax=ax)
    bar.set_label("peak roll over the band [deg]")
    r = row.result
    ax.plot([r.Q], [r.kappa], "r*", ms=12, label=f"optimum: Q = {r.Q:.4g}, κ = {r.kappa:.4g}")
    ax.set_xlabel("absorber frequency ratio Q [-]")
    ax.set_ylabel("absorber damping κ [-] (log scale)")
    ax.legend(fontsize=8, loc="upper right")
    ax.set_title(f"{plain(row.name)}: peak roll around the optimum ({m['grid_points']}-point band grid)", fontsize=10)
    fig.tight_layout()
    return fig


def plot_paper_figure(figure):
    """One of the paper's Figures 3–12 as recomputed by :mod:`stabilizer.pipelines.paper`."""
    import matplotlib.pyplot as plt

    symbol = {"alpha": "α", "kappa": "κ", "Q": "Q"}[figure.varied]
    if figure.comparisons:
        fig, axes = plt.subplots(2, 1, sharex=True, figsize=(7.0, 5.6))
        for i, (value, c) in enumerate(zip(figure.values, figure.comparisons)):
            col = f"C{i}"
            axes[0].plot(c.eta, c.values["paper"]["R"], "-", color=col, label=f"{symbol} = {value:g}: harmonic balance")
            axes[0].plot(c.eta, c.exact["R"], "-", color=col, lw=0.8, alpha=0.6,
                         label=f"{symbol} = {value:g}: exact periodic orbit")
            sim = c.values["simulation"]
            axes[0].plot(c.eta[::4], sim["R"][::4], ".", color="k", ms=3,
                         label="simulation of the full equations" if i == 0 else None)
            for key in ("w_max", "w_min"):
                axes[1].plot(c.eta, c.values["paper"][key], "-", color=col)
                axes[1].plot(c.eta, c.exact[key], "-", color=col, lw=0.8, alpha=0.6)
                axes[1].plot(c.eta[::4], sim[key][::4], ".", color="k", ms=3)
        axes[0].set_ylabel("[φ] = max|φ| [rad]")
        axes[1].set_ylabel("[w] extremes [-] (units of l)")
    else:
        quantities = ["R", "r"] + (["w0"] if figure.curves[0].model.has_offset else [])
        fig, axes = plt.subplots(len(quantities), 1, sharex=True, figsize=(7.0, 2.3 * len(quantities) + 0.5))
        for i, (value, resp) in enumerate(zip(figure.values, figure.curves)):
            plot_response(resp, ax=axes, quantities=quantities, label=f"{symbol} = {value:g}")
        labels = {"R": "R [rad]", "r": "r [-] (units of l)", "w0": "w0 [-] (units of l)"}
        for axis, q in zip(axes, quantities):
            axis.set_ylabel(labels[q])
    for axis in axes:
        axis.grid(True, alpha=0.3)
    axes[-1].set_xlabel("η = ω/ω0 [-]")
    axes[0].legend(fontsize=7)
    axes[0].set_title(f"Figure {figure.number} (recomputed), System {figure.system}", fontsize=10)
    fig.tight_layout()
    return fig


def plot_study(frame, ax=None, max_lines: int = 12):
    """Roll reduction [%] against mass ratio μ per vessel, one panel per objective.

    ``frame`` is a study's tidy table (:meth:`stabilizer.study.StudyResult.to_frame`); the
    reduction is the certified peak roll against the bare vessel's. Without mass-ratio
    variants each vessel is one point at its own μ. Up to ``max_lines`` vessels get a line
    each; a larger fleet shows every vessel as a thin grey line with the median and the
    10–90 % range over the fleet.
    """
    import matplotlib.pyplot as plt

    data = frame[frame["status"] == "optimal"].drop_duplicates(["row", "mass_ratio", "objective"])
    objectives = list(dict.fromkeys(data["objective"])) or ["minimax"]
    if ax is None:
        fig, axes = plt.subplots(1, len(objectives), figsize=(6.2 * len(objectives), 3.6), squeeze=False)
        axes = list(axes[0])
    else:
        axes = [ax] if not isinstance(ax, (list, tuple, np.ndarray)) else list(ax)
    for axis, objective in zip(axes, objectives):
        part = data[data["objective"] == objective]
        names = list(dict.fromkeys(part["vessel"]))
        one_each = part.empty or part.groupby("row").size().max() <= 1
        if one_each:  # no mass-ratio variants: each vessel is one point at its own μ
            axis.scatter(part["mass_ratio"], part["reduction_pct"], s=8 if len(part) > max_lines else 20,
                         alpha=0.6 if len(part) > max_lines else 1.0, label=f"{len(part)} vessels, each its own μ")
            axis.legend(fontsize=7, loc="lower right")
        elif len(names) <= max_lines:
            table = part.pivot_table(index="mass_ratio", columns="vessel", values="reduction_pct")
            for name in names:
                series = table[name].dropna()
                axis.plot(series.index, series.values, marker="o", ms=3, label=plain(name))
            if names:
                axis.legend(fontsize=7, loc="lower right")
        else:
            from matplotlib.collections import LineCollection

            table = part.pivot_table(index="mass_ratio", columns="vessel", values="reduction_pct")
            lines = [np.column_stack([table[name].dropna().index, table[name].dropna().values]) for name in names]
            axis.add_collection(LineCollection(lines, colors="0.75", linewidths=0.5, zorder=1))
            q = table.quantile([0.1, 0.5, 0.9], axis=1).T
            axis.fill_between(q.index, q[0.1], q[0.9], color="C0", alpha=0.25, zorder=2,
                              label="10–90 % of the fleet")
            axis.plot(q.index, q[0.5], color="C0", lw=2, marker="o", ms=3, zorder=3,
                      label=f"median of {len(names)} vessels")
            axis.legend(fontsize=7, loc="lower right")
        axis.set_xlabel("mass ratio μ = m/M [-]")
        axis.set_ylabel("peak roll reduction vs bare [%]")
        axis.set_title(f"{objective} tuning", fontsize=10)
        axis.grid(True, alpha=0.3)
    return axes


def plot_gm_tradeoff(row):
    """Roll reduction against the accepted free-surface GM loss (the row's ``tradeoff``), with
    the row's own design marked: what more roll reduction costs in GM."""
    import matplotlib.pyplot as plt

    t = row.tradeoff
    fig, ax = plt.subplots(figsize=(6.0, 3.4))
    pairs = [(100 * g, r) for g, r in zip(t["gm_loss"], t["reduction_bare"]) if r is not None]
    if pairs:
        x, y = zip(*pairs)
        ax.plot(x, y, "o-", color="C0", lw=1.5, ms=4, label="best design for the accepted GM loss")
    if row.physical and row.physical.gm_loss is not None:
        ax.plot([100 * row.physical.gm_loss], [row.physical.reduction_bare], "*", ms=11, color="C3",
                label="this design")
    ax.set_xlim(0, 100 * max(t["gm_loss"]) * 1.05)
    ax.set_xlabel("accepted free-surface GM loss ΔGM/GM = μj/Q² [%]")
    ax.set_ylabel("peak roll reduction vs bare [%]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, frameon=False, loc="lower right")
    ax.set_title(f"{plain(row.name)}: roll reduction against GM loss ({row.mapping.model.family} model)", fontsize=10)
    fig.tight_layout()
    return fig


def plot_fill_chart(row):
    """The tank-tuning chart (the row's ``fill_chart``): the fill that tunes the tank against the solid
    GM, and the roll reduction it gives; points where the tuning fill lies beyond the tank's range
    (the tank cannot follow) and where the level leaves the tank are marked."""
    import matplotlib.pyplot as plt

    points = [p for p in row.fill_chart if "error" not in p]
    fig, ax = plt.subplots(figsize=(6.0, 3.4))
    ax2 = None
    if points:
        gm = [p["GM"] for p in points]
        ax.plot(gm, [p["fill"] for p in points], "o-", color="C0", lw=1.5, ms=3.5, label="fill that tunes the tank")
        stuck = [(p["GM"], p["fill"]) for p in points if p["at_limit"]]
        if stuck:
            ax.plot(*zip(*stuck), "s", ms=7, mfc="none", color="C3", label="fill at its limit (cannot follow)")
        spill = [(p["GM"], p["fill"]) for p in points if not p["level_ok"]]
        if spill:
            ax.plot(*zip(*spill), "x", ms=8, color="C1", label="level beyond the tank")
        ax2 = ax.twinx()
        ax2.plot(gm, [p["reduction_bare"] for p in points], "--", color="C2", lw=1.2, label="roll reduction")
        ax2.set_ylabel("peak roll reduction vs bare [%]", color="C2")
    if row.physical and row.physical.tank:
        t = row.physical.tank
        ax.plot([t["GM_solid"]], [t["fill"]], "*", ms=11, color="C3", label="this design")
    ax.set_xlabel("solid GM of the loading condition [m]")
    ax.set_ylabel("tank fill [m]")
    ax.grid(True, alpha=0.3)
    handles, labels = ax.get_legend_handles_labels()
    if ax2 is not None:
        more = ax2.get_legend_handles_labels()
        handles, labels = handles + more[0], labels + more[1]
    ax.legend(handles, labels, fontsize=8, frameon=False, loc="best")
    ax.set_title(f"{plain(row.name)}: tank-tuning chart", fontsize=10)
    fig.tight_layout()
    return fig


def plot_roll_vs_wave_height(row):
    """The roll against wave height of the tank with its quadratic damping (the row's
    ``damping.roll_vs_wave_height``), beside the linear tank re-tuned at each height; heights where
    the level leaves the tank are marked, with the time domain's roll with end stops where computed."""
    import matplotlib.pyplot as plt

    d = row.damping
    points = d["roll_vs_wave_height"]
    fig, ax = plt.subplots(figsize=(6.0, 3.4))
    H = [p["wave_height"] for p in points]
    ax.plot(H, [p["roll_deg"] for p in points], "o-", color="C0", lw=1.5, ms=4,
            label="this tank (equivalent linearisation)")
    lin = [(p["wave_height"], p["linear_roll_deg"]) for p in points if p.get("linear_roll_deg") is not None]
    if lin:
        ax.plot(*zip(*lin), "s--", color="C2", lw=1.2, ms=3.5, label="linear tank re-tuned at each height")
    spill = [(p["wave_height"], p["roll_deg"]) for p in points if p["overflow"] or p["dry"]]
    if spill:
        ax.plot(*zip(*spill), "x", ms=9, color="C1", label="level beyond the tank (answer does not hold)")
    sat = [(p["wave_height"], p["roll_deg_saturated"]) for p in points if p.get("roll_deg_saturated") is not None]
    if sat:
        ax.plot(*zip(*sat), "v", ms=8, color="C3", label="time domain with end stops")
    ax.axvline(d["wave_height"], color="0.5", lw=0.8, ls=":")
    ax.set_xlabel("wave height H [m]")
    ax.set_ylabel("peak roll over the band [deg]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, frameon=False, loc="upper left")
    ax.set_title(f"{plain(row.name)}: roll against wave height (design height {d['wave_height']:g} m)", fontsize=10)
    fig.tight_layout()
    return fig
