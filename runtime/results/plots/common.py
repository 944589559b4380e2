"""Helpers shared by the per-kind figure modules: CSV reading, the project's colours and
line styles per strategy, the heat maps' colour map, legends beside their panel, and saving a
figure as PNG and SVG."""
import csv
import os

import matplotlib.pyplot as plt

# One colour and marker per strategy, the same in every figure: the Okabe-Ito palette, which
# stays apart under the common colour-vision deficiencies (offensive vermillion and defensive
# bluish green, not red and green), and a marker each, so no curve is told by colour alone.
STYLE = {
    "random": ("#7f7f7f", "o"),
    "min_cost": ("#0072B2", "s"),
    "offensive": ("#D55E00", "^"),
    "defensive": ("#009E73", "D"),
    "cornering": ("#CC79A7", "v"),
    "prudent": ("#E69F00", "P"),
    "assured": ("#56B4E9", "X"),
}


# Every heat map: cividis (Nuñez, Anderton and Renslow 2018) is perceptually uniform and reads
# the same with the common colour-vision deficiencies; reversed, so that low values are light.
HEAT = "cividis_r"


def legend_beside(ax, **kwargs):
    """The strategies' legend just right of the panel it explains, never over its curves."""
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0, frameon=False,
              **kwargs)


def style(name, index=0):
    fallback = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    return STYLE.get(name, (fallback[index % len(fallback)], "o"))


def read_csv(path):
    """Rows of a CSV file as dicts; numbers converted where they parse."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        for key, value in row.items():
            try:
                row[key] = int(value)
            except ValueError:
                try:
                    row[key] = float(value)
                except ValueError:
                    pass
    return rows


def by(rows, key):
    """Groups rows by a column, keeping first-seen order."""
    groups = {}
    for row in rows:
        groups.setdefault(row[key], []).append(row)
    return groups


def save(fig, out_dir, name):
    """Writes NAME.png and NAME.svg, each to a temporary renamed over the target once complete,
    so that a failed write (a full disk) leaves no partial figure for `culture report` to take."""
    if not fig.get_constrained_layout():
        fig.tight_layout()
    for ext in ("png", "svg"):
        target = os.path.join(out_dir, f"{name}.{ext}")
        temporary = f"{target}.tmp"
        try:
            with open(temporary, "wb") as out:
                # "tight": a legend or label outside the axes is kept whole, never cut at the edge.
                fig.savefig(out, format=ext, dpi=150, bbox_inches="tight")
                out.flush()
                os.fsync(out.fileno())
            os.replace(temporary, target)
        finally:
            if os.path.exists(temporary):
                os.remove(temporary)
    plt.close(fig)


def band(ax, rows, x, mean, low, high, label, index=0):
    """A mean curve with its confidence band."""
    colour, marker = style(label, index)
    xs = [r[x] for r in rows]
    ax.plot(xs, [r[mean] for r in rows], color=colour, label=label, linewidth=1.5,
            marker=marker, markevery=max(1, len(xs) // 10), markersize=4)
    # Rates live in [0, 1]: the t interval of a few trials can overshoot, the band is clipped.
    ax.fill_between(xs, [max(0.0, r[low]) for r in rows], [min(1.0, r[high]) for r in rows],
                    color=colour, alpha=0.25, linewidth=0)
