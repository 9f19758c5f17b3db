"""A dimensioned cross-section of a tank in its hull section, as SVG (the design report's drawing).

It is drawn from a finished design's ``physical.tank`` (and the row's KG, KM, beam and depth): the
keel, G and M, the hull section's outline, the tank's walls (a U-tube's reservoirs and duct, or the
free-surface tank's box), the liquid at its fill, and the envelope of the level change at the
design wave height. Every element carries its quantity and value in metres as ``data-*``
attributes, and the drawing its scale (``data-scale``, pixels per metre) and origin (``data-x0``,
``data-y0``: the keel's centre), so a test can read the numbers back from the picture. Only numbers
reach the SVG (formatted by this module): no text of the input file.
"""

from __future__ import annotations

import math

__all__ = ["tank_section_svg"]

WIDTH, HEIGHT, MARGIN = 640.0, 420.0, 56.0


def _f(x: float) -> str:
    return f"{x:.3f}"


def _m(x: float) -> str:
    """A length for a label [m]."""
    return f"{x:.3g} m" if abs(x) < 100 else f"{x:.4g} m"


def tank_section_svg(tank: dict, *, KG: float, KM: float, beam: float | None, depth: float | None) -> str:
    """The cross-section of ``tank`` (a ``physical.tank`` dict) in a hull section; see the module docstring."""
    g = tank["geometry"]
    o = tank["outline"]
    half = beam / 2.0 if beam else 1.15 * o["outer"]
    top = depth if depth else 1.1 * max(KM, o["top"], KG)
    scale = min((WIDTH - 2 * MARGIN) / (2 * half), (HEIGHT - 2 * MARGIN) / top)
    x0, y0 = WIDTH / 2.0, HEIGHT - MARGIN

    def X(y):  # athwartships [m] -> px
        return x0 + y * scale

    def Y(z):  # above the keel [m] -> px
        return y0 - z * scale

    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {WIDTH:.0f} {HEIGHT:.0f}" width="{WIDTH:.0f}" '
             f'height="{HEIGHT:.0f}" class="tank-section" data-scale="{scale!r}" data-x0="{x0!r}" data-y0="{y0!r}" '
             'font-family="DejaVu Sans, sans-serif" font-size="11">']

    def rect(kind, y1, z1, y2, z2, style):
        parts.append(f'<rect data-kind="{kind}" data-y1="{y1!r}" data-z1="{z1!r}" data-y2="{y2!r}" data-z2="{z2!r}" '
                     f'x="{_f(X(min(y1, y2)))}" y="{_f(Y(max(z1, z2)))}" width="{_f(abs(y2 - y1) * scale)}" '
                     f'height="{_f(abs(z2 - z1) * scale)}" {style}/>')

    def line(kind, y1, z1, y2, z2, style, value=None):
        data = f' data-value="{value!r}"' if value is not None else ""
        parts.append(f'<line data-kind="{kind}"{data} x1="{_f(X(y1))}" y1="{_f(Y(z1))}" x2="{_f(X(y2))}" '
                     f'y2="{_f(Y(z2))}" {style}/>')

    def text(y, z, label, anchor="start", dx=0.0, dy=0.0):
        parts.append(f'<text x="{_f(X(y) + dx)}" y="{_f(Y(z) + dy)}" text-anchor="{anchor}">{label}</text>')

    def vdim(kind, y, z1, z2, label, side=1):
        """A vertical dimension at athwartships y from z1 to z2, labelled."""
        line(kind, y, z1, y, z2, 'stroke="#333" stroke-width="0.8" marker-start="url(#a)" marker-end="url(#a)"',
             value=z2 - z1)
        text(y, (z1 + z2) / 2, label, "start" if side > 0 else "end", dx=4 * side, dy=4)

    def hdim(kind, y1, y2, z, label):
        line(kind, y1, z, y2, z, 'stroke="#333" stroke-width="0.8" marker-start="url(#a)" marker-end="url(#a)"',
             value=y2 - y1)
        text((y1 + y2) / 2, z, label, "middle", dy=-4)

    parts.append('<defs><marker id="a" viewBox="0 0 10 10" refX="5" refY="5" markerWidth="5" markerHeight="5" '
                 'orient="auto-start-reverse"><path d="M 0 0 L 10 5 L 0 10 z" fill="#333"/></marker></defs>')
    # the hull section, the keel, G and M
    rect("hull", -half, 0.0, half, top, 'fill="none" stroke="#555" stroke-width="1.5"')
    line("keel", -half, 0.0, half, 0.0, 'stroke="#000" stroke-width="2.5"', value=0.0)
    text(-half, 0.0, "keel", "end", dx=-4, dy=4)
    for kind, z in (("G", KG), ("M", KM)):
        parts.append(f'<circle data-kind="{kind}" data-z="{z!r}" cx="{_f(X(0.0))}" cy="{_f(Y(z))}" r="3.5" '
                     f'fill="{"#c00" if kind == "G" else "#06c"}"/>')
        text(0.0, z, f"{kind} {_m(z)}", dx=6, dy=-3)
    liquid = 'fill="#9cc9ef" stroke="none"'
    wall = 'fill="none" stroke="#000" stroke-width="1.6"'
    envelope = 'stroke="#d35400" stroke-width="1.2" stroke-dasharray="5,3" fill="none"'
    fill, level = tank["fill"], tank["level_band"]
    if g["type"] == "u_tube":
        W, wr, hd, dKG, H = g["spacing"], g["reservoir_width"], g["duct_height"], g["duct_KG"], g["height"]
        bottom, surface = dKG - hd / 2, dKG + fill
        for side in (-1.0, 1.0):  # the reservoirs' liquid, walls and level envelope
            c = side * W / 2
            rect("liquid", c - wr / 2, bottom, c + wr / 2, surface, liquid)
            rect("reservoir", c - wr / 2, bottom, c + wr / 2, dKG + H, wall)
            for k, z in (("level_high", surface + level), ("level_low", surface - level)):
                line(k, c - wr / 2, z, c + wr / 2, z, envelope, value=z)
        rect("duct_liquid", -W / 2 + wr / 2, bottom, W / 2 - wr / 2, dKG + hd / 2, liquid)
        rect("duct", -W / 2 + wr / 2, bottom, W / 2 - wr / 2, dKG + hd / 2, wall)
        line("duct_centreline", -W / 2, dKG, W / 2, dKG, 'stroke="#777" stroke-width="0.6" stroke-dasharray="2,2"',
             value=dKG)
        hdim("spacing", -W / 2, W / 2, dKG + H + 0.35 * (top - dKG - H) if top > dKG + H else dKG + H,
             f"W = {_m(W)}")
        hdim("reservoir_width", W / 2 - wr / 2, W / 2 + wr / 2, bottom - 0.06 * top, f"w_r = {_m(wr)}")
        vdim("duct_KG", -W / 2 + wr / 2 + 0.15 * (W - wr), 0.0, dKG, f"duct {_m(dKG)}")
        vdim("duct_height", W / 2 - wr / 2 - 0.1 * (W - wr), dKG - hd / 2, dKG + hd / 2, f"h_d = {_m(hd)}", side=-1)
        vdim("height", W / 2 + wr / 2 + 0.02 * half, dKG, dKG + H, f"height {_m(H)}")
        vdim("fill", -W / 2 - wr / 2 - 0.02 * half, dKG, surface, f"fill {_m(fill)}", side=-1)
    else:
        b, bKG, H = g["breadth"], g["bottom_KG"], g["height"]
        surface = bKG + fill
        rect("liquid", -b / 2, bKG, b / 2, surface, liquid)
        rect("box", -b / 2, bKG, b / 2, bKG + H, wall)
        n = 24  # the first mode's surface, η(y) = level·sin(πy/b), at its two extremes
        for k, sign in (("level_high", 1.0), ("level_low", -1.0)):
            pts = " ".join(f"{_f(X(-b / 2 + b * i / n))},{_f(Y(surface + sign * level * math.sin(math.pi * (-0.5 + i / n))))}"
                           for i in range(n + 1))
            parts.append(f'<polyline data-kind="{k}" data-value="{surface + sign * level!r}" points="{pts}" {envelope}/>')
        hdim("breadth", -b / 2, b / 2, bKG + H + 0.04 * top, f"b = {_m(b)}")
        vdim("bottom_KG", -b / 2 + 0.1 * b, 0.0, bKG, f"bottom {_m(bKG)}")
        vdim("height", b / 2 + 0.02 * half, bKG, bKG + H, f"height {_m(H)}")
        vdim("fill", -b / 2 - 0.02 * half, bKG, surface, f"fill {_m(fill)}", side=-1)
    parts.append(f'<text x="{_f(MARGIN / 2)}" y="{_f(MARGIN / 2)}">dashed: the level envelope, ±{_m(level)} at the '
                 'design wave height</text>')
    parts.append("</svg>")
    return "".join(parts)
