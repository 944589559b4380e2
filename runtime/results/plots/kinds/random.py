"""Figures of a random-culture study (the paper's section 5).

local_global        l_SL (left) and the objective global loss K / pairs (right) against the
                    budget, 99% bands: the paper's figure "local_global"
local_objective     the local objective loss l_OL against the budget
privacy_efficiency  ECDF of the privacy cost z_max an unrestricted dialogue needs, the larger
                    of the two players' spending (so the smallest budget g, given to both, that
                    leaves it unchanged): the paper's figure "privacy-efficiency-random". The
                    boat simulator's figure "privacy-efficiency" draws z, the two boats'
                    spending together (what its activation radius reads): another quantity, so
                    another name.
"""
import os

import matplotlib.pyplot as plt
from matplotlib.ticker import MaxNLocator

from common import band, by, legend_beside, read_csv, save, style

LABELS = {
    "l_SL": "subjective local loss $l_{SL}$",
    "l_OL": "objective local loss $l_{OL}$",
    "global": "objective global loss (DAG dissimilarity / pairs)",
    "flips": "share of dialogues whose winner flips",
}


# The ECDF's steps cross: a line style per strategy besides its colour and marker.
LINES = ["-", "--", "-.", ":"]


def curves(data_dir):
    rows = [r for r in read_csv(os.path.join(data_dir, "curves.csv")) if r["budget"] >= 0]
    return rows


def metric_panel(ax, rows, metric):
    rows = [r for r in rows if r["metric"] == metric]
    for i, (strategy, group) in enumerate(by(rows, "strategy").items()):
        group.sort(key=lambda r: r["budget"])
        band(ax, group, "budget", "mean", "low", "high", strategy, i)
    ax.set_xlabel("privacy budget $g$")
    ax.xaxis.set_major_locator(MaxNLocator(integer=True, steps=[1, 2, 5, 10]))  # whole budgets
    ax.set_ylabel(LABELS.get(metric, metric))
    ax.grid(alpha=0.3)
    ax.set_ylim(bottom=0)


def budget_figures(data_dir, out_dir):
    path = os.path.join(data_dir, "curves.csv")
    rows = curves(data_dir) if os.path.exists(path) else []
    if not rows:
        return
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2))
    metric_panel(axes[0], rows, "l_SL")
    metric_panel(axes[1], rows, "global")
    legend_beside(axes[1])  # one legend for both panels, beside them
    axes[0].set_title("subjective local fairness loss")
    axes[1].set_title("objective global fairness loss")
    save(fig, out_dir, "local_global")
    fig, ax = plt.subplots(figsize=(7, 4.2))
    metric_panel(ax, rows, "l_OL")
    legend_beside(ax)
    ax.set_title("objective local fairness loss")
    save(fig, out_dir, "local_objective")


def privacy_figure(data_dir, out_dir):
    path = os.path.join(data_dir, "privacy.csv")
    if not os.path.exists(path):
        return
    rows = read_csv(path)
    if not rows:
        return
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for i, (strategy, group) in enumerate(by(rows, "strategy").items()):
        colour, marker = style(strategy, i)
        group.sort(key=lambda r: r["cost"])
        xs = [0] + [r["cost"] for r in group]
        ys = [0] + [r["cdf"] for r in group]
        ax.step(xs, ys, where="post", color=colour, label=strategy, linewidth=1.5,
                linestyle=LINES[i % len(LINES)], marker=marker, markevery=max(1, len(xs) // 8),
                markersize=4)
    ax.set_xlabel("privacy cost $z_{\\max}$ the unrestricted dialogue needs\n"
                  "(the larger of the two players' spending: the budget it needs)")
    ax.set_ylabel("share of dialogues with cost $\\leq z_{\\max}$")
    ax.set_ylim(0, 1.01)
    ax.set_xlim(left=0)
    ax.grid(alpha=0.3)
    legend_beside(ax)
    ax.set_title("privacy efficiency (ECDF)")
    save(fig, out_dir, "privacy_efficiency")


def plot(data_dir, out_dir):
    budget_figures(data_dir, out_dir)
    privacy_figure(data_dir, out_dir)
