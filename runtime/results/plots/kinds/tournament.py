"""Figure of a strategy tournament: heat maps (proponent strategy x opponent strategy) of the
proponent's win rate, the objective local loss l_OL and the subjective local loss l_SL.

Each panel's colour scale spans its own values (a win rate between 0.49 and 0.62 on a 0..1
scale is one flat colour), in the project's heat map colours. In each row the opponent's best
reply is boxed: the lowest proponent win rate, and in the loss panels the lowest loss. The
report's one-line takeaway (data/takeaway.txt) is printed under the panels."""
import os
import textwrap

import matplotlib.pyplot as plt
from matplotlib.patches import Rectangle

from common import HEAT, read_csv, save

TITLES = {"pro_wins": "proponent win rate", "l_OL": "objective local loss $l_{OL}$",
          "l_SL": "subjective local loss $l_{SL}$"}


def plot(data_dir, out_dir):
    rows = read_csv(os.path.join(data_dir, "matrix.csv"))
    strategies = list(dict.fromkeys(r["pro"] for r in rows))
    n = len(strategies)
    fig, axes = plt.subplots(1, 3, figsize=(4.3 * 3 + 1, 4.6), layout="constrained")
    for ax, metric in zip(axes, ["pro_wins", "l_OL", "l_SL"]):
        grid = [[0.0] * n for _ in range(n)]
        for r in rows:
            if r["metric"] == metric:
                grid[strategies.index(r["pro"])][strategies.index(r["opp"])] = r["mean"]
        values = [v for row in grid for v in row]
        lo, hi = min(values), max(values)
        if hi - lo < 1e-9:  # one value everywhere: a scale around it
            lo, hi = lo - 0.005, hi + 0.005
        image = ax.imshow(grid, cmap=HEAT, vmin=lo, vmax=hi)
        for i in range(n):
            for j in range(n):
                dark = (grid[i][j] - lo) / (hi - lo) > 0.55  # dark cells of the reversed map
                ax.text(j, i, f"{grid[i][j]:.2f}", ha="center", va="center", fontsize=9,
                        color="white" if dark else "black")
            best = min(range(n), key=lambda j: grid[i][j])
            ax.add_patch(Rectangle((best - 0.5, i - 0.5), 1, 1, fill=False, edgecolor="#D55E00",
                                   linewidth=2.2))
        ax.set_xticks(range(n))
        ax.set_xticklabels(strategies, rotation=30, ha="right", fontsize=9)
        ax.set_yticks(range(n))
        ax.set_yticklabels(strategies, fontsize=9)
        ax.set_xlabel("opponent's strategy")
        ax.set_ylabel("proponent's strategy")
        ax.set_title(TITLES[metric])
        fig.colorbar(image, ax=ax, shrink=0.85)
    takeaway = os.path.join(data_dir, "takeaway.txt")
    if os.path.exists(takeaway):
        with open(takeaway) as f:
            text = f.read().strip()
        fig.suptitle("boxed: per row, the opponent's best reply (lowest win rate / lowest loss)",
                     fontsize=10)
        if text:
            fig.supxlabel(textwrap.fill(text, 130), fontsize=10)
    save(fig, out_dir, "tournament")
