"""Figures of a culture study: the budget curves and privacy ECDF of the random kind, plus

audit   per strategy, a heat map argument x budget of the share of conceded dialogues in which
        the argument was a reason the loser could not afford
flips   the share of dialogues whose winner flips from budget g - 1 to g
"""
import os

import matplotlib.pyplot as plt

from common import by, read_csv, save
from kinds import random as random_kind


def audit_figure(data_dir, out_dir):
    rows = [r for r in read_csv(os.path.join(data_dir, "audit.csv")) if r["budget"] >= 0]
    groups = by(rows, "strategy")
    fig, axes = plt.subplots(1, len(groups), figsize=(4.2 * len(groups) + 1.5, 4.8),
                             squeeze=False, sharey=True)
    image = None
    for ax, (strategy, group) in zip(axes[0], groups.items()):
        names = list(dict.fromkeys(r["argument"] for r in group))
        budgets = sorted({r["budget"] for r in group})
        grid = [[0.0] * len(budgets) for _ in names]
        for r in group:
            grid[names.index(r["argument"])][budgets.index(r["budget"])] = r["unaffordable_share"]
        image = ax.imshow(grid, aspect="auto", cmap="magma_r", vmin=0, vmax=1,
                          extent=(budgets[0] - 0.5, budgets[-1] + 0.5, len(names) - 0.5, -0.5))
        ax.set_yticks(range(len(names)))
        ax.set_yticklabels(names, fontsize=7)
        ax.set_xlabel("privacy budget $g$")
        ax.set_title(strategy)
    fig.colorbar(image, ax=axes[0].tolist(), label="share of conceded dialogues it could not "
                 "afford", shrink=0.9)
    fig.suptitle("unaffordable reasons of conceded dialogues")
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out_dir, f"audit.{ext}"), dpi=150)
    plt.close(fig)


def flips_figure(data_dir, out_dir):
    rows = random_kind.curves(data_dir)
    fig, ax = plt.subplots(figsize=(6, 4.2))
    random_kind.metric_panel(ax, [r for r in rows if r["budget"] >= 1], "flips")
    ax.legend()
    ax.set_title("outcome flips from budget $g-1$ to $g$")
    save(fig, out_dir, "flips")


def plot(data_dir, out_dir):
    random_kind.plot(data_dir, out_dir)
    if os.path.exists(os.path.join(data_dir, "audit.csv")):
        audit_figure(data_dir, out_dir)
        flips_figure(data_dir, out_dir)
