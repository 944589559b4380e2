"""Figure of a strategy tournament: heat maps (proponent strategy x opponent strategy) of the
proponent's win rate, the objective local loss l_OL and the subjective local loss l_SL."""
import os

import matplotlib.pyplot as plt

from common import read_csv, save

TITLES = {"pro_wins": "proponent win rate", "l_OL": "objective local loss $l_{OL}$",
          "l_SL": "subjective local loss $l_{SL}$"}


def plot(data_dir, out_dir):
    rows = read_csv(os.path.join(data_dir, "matrix.csv"))
    strategies = list(dict.fromkeys(r["pro"] for r in rows))
    n = len(strategies)
    fig, axes = plt.subplots(1, 3, figsize=(4.0 * 3 + 1, 4.2))
    for ax, metric in zip(axes, ["pro_wins", "l_OL", "l_SL"]):
        grid = [[0.0] * n for _ in range(n)]
        for r in rows:
            if r["metric"] == metric:
                grid[strategies.index(r["pro"])][strategies.index(r["opp"])] = r["mean"]
        image = ax.imshow(grid, cmap="viridis", vmin=0, vmax=1)
        for i in range(n):
            for j in range(n):
                ax.text(j, i, f"{grid[i][j]:.2f}", ha="center", va="center", fontsize=8,
                        color="white" if grid[i][j] < 0.5 else "black")
        ax.set_xticks(range(n))
        ax.set_xticklabels(strategies, rotation=35, ha="right", fontsize=8)
        ax.set_yticks(range(n))
        ax.set_yticklabels(strategies, fontsize=8)
        ax.set_xlabel("opponent's strategy")
        ax.set_ylabel("proponent's strategy")
        ax.set_title(TITLES[metric])
        fig.colorbar(image, ax=ax, shrink=0.8)
    save(fig, out_dir, "tournament")
