"""Figures of a culture study: the budget curves and privacy ECDF of the random kind, plus

audit   per strategy (columns), heat maps argument x budget of two shares of ALL dialogues
        (both role orders of every pair): top, the share in which the argument was a reason the
        loser of a conceded dialogue could not afford; bottom, the share it decided (it was the
        unanswered last move). Each row of panels lists only the arguments that are ever
        non-zero there, ranked as summary.md ranks them; white cells are exactly zero.
flips   the share of dialogues whose winner flips from budget g - 1 to g
"""
import os

import matplotlib.pyplot as plt
import numpy as np

from common import HEAT, by, legend_beside, read_csv, save
from kinds import random as random_kind

PANELS = [
    ("unaffordable_of_dialogues", "a reason the loser\ncould not afford"),
    ("decided_of_dialogues", "the argument that\ndecided the dialogue"),
]


def ranked(rows, metric):
    """Arguments ever non-zero for `metric`, ranked as summary.md ranks them: by the share over
    all finite budgets together (the mean over budgets: each has the same dialogues), here the
    largest over strategies."""
    total = {}
    for r in rows:
        key = (r["argument"], r["strategy"])
        total[key] = total.get(key, 0.0) + r[metric]
    best = {}
    for (name, _), value in total.items():
        best[name] = max(best.get(name, 0.0), value)
    return sorted((n for n, v in best.items() if v > 0), key=lambda n: -best[n])


def audit_figure(data_dir, out_dir):
    rows = [r for r in read_csv(os.path.join(data_dir, "audit.csv")) if r["budget"] >= 0]
    if not rows:
        return
    groups = by(rows, "strategy")
    budgets = sorted({r["budget"] for r in rows})
    names = {metric: ranked(rows, metric) for metric, _ in PANELS}
    heights = [max(1, len(names[m])) for m, _ in PANELS]
    fig, axes = plt.subplots(
        2, len(groups), figsize=(3.4 * len(groups) + 2.4, max(5.0, 0.24 * sum(heights) + 2.6)),
        squeeze=False, sharex=True, gridspec_kw={"height_ratios": heights}, layout="constrained")
    cmap = plt.get_cmap(HEAT).copy()
    cmap.set_bad("white")
    for row, (metric, label) in enumerate(PANELS):
        shown = names[metric]
        vmax = 100 * max([r[metric] for r in rows] + [1e-9])
        image = None
        for col, (strategy, group) in enumerate(groups.items()):
            ax = axes[row][col]
            grid = np.zeros((max(1, len(shown)), len(budgets)))
            for r in group:
                if r["argument"] in shown:
                    grid[shown.index(r["argument"])][budgets.index(r["budget"])] = 100 * r[metric]
            image = ax.imshow(np.ma.masked_equal(grid, 0.0), aspect="auto", cmap=cmap, vmin=0,
                              vmax=vmax, interpolation="nearest",
                              extent=(budgets[0] - 0.5, budgets[-1] + 0.5, len(grid) - 0.5, -0.5))
            ax.set_yticks(range(len(shown)))
            ax.set_yticklabels(shown if col == 0 else [], fontsize=8)
            if not shown:
                ax.text(0.5, 0.5, "never", transform=ax.transAxes, ha="center", va="center")
            if row == 0:
                ax.set_title(strategy)
            if row == len(PANELS) - 1:
                ax.set_xlabel("privacy budget $g$")
        fig.colorbar(image, ax=axes[row].tolist(), label=f"% of dialogues:\n{label}",
                     shrink=0.95, pad=0.01)
    fig.suptitle("which arguments decide, and which the loser could not afford")
    save(fig, out_dir, "audit")


def flips_figure(data_dir, out_dir):
    rows = random_kind.curves(data_dir)
    fig, ax = plt.subplots(figsize=(7, 4.2))
    random_kind.metric_panel(ax, [r for r in rows if r["budget"] >= 1], "flips")
    legend_beside(ax)
    ax.set_title("outcome flips from budget $g-1$ to $g$")
    save(fig, out_dir, "flips")


def plot(data_dir, out_dir):
    random_kind.plot(data_dir, out_dir)
    if os.path.exists(os.path.join(data_dir, "audit.csv")):
        audit_figure(data_dir, out_dir)
        flips_figure(data_dir, out_dir)
