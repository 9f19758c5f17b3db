"""The ship-consistent model against the paper's analogy on three realistic vessels (docs/theory.md §6.5).

For each row of vessels/ships.csv (j = 39–50, effective tank mass μj = 0.15) the tank is tuned
minimax over η 0.8–1.2 by each model; the paper-model tank is then installed on the ship (its
period, damping coefficient and height, evaluated by the ship model). Prints the Markdown table
of docs/theory.md §6.5.

Run:  python examples/ship_vs_paper.py [vessel file]
"""

from __future__ import annotations

import sys
from pathlib import Path

from stabilizer.io import read_vessels
from stabilizer.pipelines.design import design_vessel, physical_design
from stabilizer.vessel import map_vessel

DEFAULT = Path(__file__).resolve().parents[1] / "vessels" / "ships.csv"


def compare(path) -> list[dict]:
    """Per row: the ship-model and paper-model designs and the paper tank on the ship."""
    out = []
    for row in read_vessels(path):
        ship_map, paper_map = map_vessel(row, "ship"), map_vessel(row, "paper")
        ship, paper = design_vessel(ship_map, detune=False), design_vessel(paper_map, detune=False)
        p = paper.result.params
        installed = ship.result.params.replace(Q=p.Q, kappa=p.kappa)
        on_ship = physical_design(ship_map, installed, (0.8, 1.2))
        out.append({"name": row.name, "j": ship_map.inertia_ratio, "ship": ship, "paper": paper,
                    "on_ship": on_ship})
    return out


def table(rows) -> str:
    lines = ["| vessel | j | model | Q | κ | peak roll [rad per m wave] | reduction vs bare | GM loss |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        for label, d in (("ship-consistent", r["ship"]), ("paper (analogy)", r["paper"])):
            ph = d.physical
            loss = f"{100 * ph.gm_loss:.1f} %" if ph.gm_loss is not None else "–"
            lines.append(f"| {r['name']} | {r['j']:.1f} | {label} | {d.result.Q:.4f} | {d.result.kappa:.4f} | "
                         f"{d.result.certified_peak_R:.4f} | {ph.reduction_bare:.0f} % | {loss} |")
        on = r["on_ship"]
        ratio = on.roll_deg / r["ship"].physical.roll_deg
        lines.append(f"| {r['name']} | {r['j']:.1f} | paper tank on the ship | {r['paper'].result.Q:.4f} | "
                     f"{r['paper'].result.kappa:.4f} | {on.roll_deg / 57.29577951308232:.4f} | "
                     f"{on.reduction_bare:.0f} % ({ratio:.2f}× the ship-optimal roll) | {100 * on.gm_loss:.1f} % |")
    return "\n".join(lines)


if __name__ == "__main__":
    print(table(compare(sys.argv[1] if len(sys.argv) > 1 else DEFAULT)))
