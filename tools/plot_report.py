#!/usr/bin/env python3
"""Figures of a sweep report (called by `swarmsim report`).

Reads REPORT/summary.csv, REPORT/maps/*.csv and REPORT/outlines/*.csv and
writes REPORT/figures/*.png and *.svg:
  - METRIC_SCENARIO: mean vs the first grid parameter (robots when there is
    one), one line per combination of the others, with its 95 % band, for
    prey_delivered and individual_efficiency;
  - strategy_cost_SCENARIO: interference_steps and partition_steps as
    stacked bars vs the same parameter;
  - interference_MAP: each summed interference map as a heat map over the
    arena outline.
Exit status 3 when matplotlib or numpy is missing.
"""
import csv
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm
    import numpy as np
except ImportError as e:
    print(f"plot_report: {e}", file=sys.stderr)
    sys.exit(3)

LABELS = {
    "prey_delivered": "P: prey delivered",
    "individual_efficiency": "P / N: prey per robot",
    "robots": "N: robots",
}


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def as_number(text):
    try:
        return float(text)
    except ValueError:
        return None


def save(fig, figures, name):
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(figures, f"{name}.{ext}"), dpi=120, bbox_inches="tight")
    plt.close(fig)


def curves(rows, x_param, others):
    """{label: sorted [(x, row)]} for each combination of the other parameters."""
    out = {}
    for row in rows:
        x = as_number(row[x_param])
        if x is None:
            continue
        label = ", ".join(f"{p[6:]}={row[p]}" for p in others) or "all"
        out.setdefault(label, []).append((x, row))
    return {k: sorted(v, key=lambda t: t[0]) for k, v in sorted(out.items())}


def line_figures(summary, figures):
    params = [c for c in summary[0].keys() if c.startswith("param_")]
    if not params:
        return
    x_param = "param_robots" if "param_robots" in params else params[0]
    others = [p for p in params if p != x_param]
    for scenario in sorted({r["scenario"] for r in summary}):
        rows = [r for r in summary if r["scenario"] == scenario]
        for metric in ("prey_delivered", "individual_efficiency"):
            if f"{metric}_mean" not in rows[0]:
                continue
            fig, ax = plt.subplots(figsize=(6.4, 4.2))
            for label, points in curves(rows, x_param, others).items():
                x = np.array([p[0] for p in points])
                mean = np.array([float(p[1][f"{metric}_mean"]) for p in points])
                low = np.array([float(p[1][f"{metric}_ci_low"]) for p in points])
                high = np.array([float(p[1][f"{metric}_ci_high"]) for p in points])
                ax.plot(x, mean, marker="o", markersize=3, label=label)
                ax.fill_between(x, low, high, alpha=0.25)
            ax.set_xlabel(LABELS.get(x_param[6:], x_param[6:]))
            ax.set_ylabel(LABELS.get(metric, metric))
            ax.set_title(f"{scenario}: mean and 95 % confidence band")
            ax.grid(alpha=0.3)
            ax.legend()
            save(fig, figures, f"{metric}_{scenario}")
        if "interference_steps_mean" in rows[0] and "partition_steps_mean" in rows[0]:
            groups = curves(rows, x_param, others)
            fig, ax = plt.subplots(figsize=(7.2, 4.2))
            width = 0.8 / max(1, len(groups))
            for i, (label, points) in enumerate(groups.items()):
                x = np.array([p[0] for p in points]) + (i - (len(groups) - 1) / 2) * width
                t_int = np.array([float(p[1]["interference_steps_mean"]) for p in points])
                t_part = np.array([float(p[1]["partition_steps_mean"]) for p in points])
                bars = ax.bar(x, t_int, width, label=f"T_int, {label}")
                ax.bar(x, t_part, width, bottom=t_int, label=f"T_part, {label}",
                       color=bars.patches[0].get_facecolor(), alpha=0.45, hatch="//")
            ax.set_xlabel(LABELS.get(x_param[6:], x_param[6:]))
            ax.set_ylabel("C = T_int + T_part (robot control steps)")
            ax.set_title(f"{scenario}: strategy cost")
            ax.legend(fontsize=8)
            save(fig, figures, f"strategy_cost_{scenario}")


def map_figures(report, figures):
    maps = os.path.join(report, "maps")
    for name in sorted(os.listdir(maps)) if os.path.isdir(maps) else []:
        if not name.endswith(".csv"):
            continue
        scenario = name.split("__")[0]
        cells = read_csv(os.path.join(maps, name))
        outline_file = os.path.join(report, "outlines", f"{scenario}.csv")
        outline = [(float(r["x"]), float(r["y"])) for r in read_csv(outline_file)] if os.path.exists(outline_file) else []
        fig, ax = plt.subplots(figsize=(7.2, 3.6))
        if cells:
            columns = np.array([int(c["column"]) for c in cells])
            rows = np.array([int(c["row"]) for c in cells])
            counts = np.array([float(c["count"]) for c in cells])
            xs = np.array([float(c["x"]) for c in cells])
            ys = np.array([float(c["y"]) for c in cells])
            # Cell size and origin from two cells' columns and corners.
            cell = 0.01
            if len(set(columns)) > 1:
                i, j = np.argmin(columns), np.argmax(columns)
                cell = (xs[j] - xs[i]) / (columns[j] - columns[i])
            # x, y are each cell's lower-left corner (docs/outputs.md).
            x0 = xs[0] - columns[0] * cell
            y0 = ys[0] - rows[0] * cell
            grid = np.full((rows.max() + 1, columns.max() + 1), np.nan)
            grid[rows, columns] = counts
            image = ax.imshow(grid, origin="lower", norm=LogNorm(vmin=1, vmax=max(1, counts.max())),
                              extent=(x0, x0 + grid.shape[1] * cell, y0, y0 + grid.shape[0] * cell),
                              cmap="inferno", interpolation="nearest")
            fig.colorbar(image, ax=ax, label="obstacle perceptions per cell")
        if outline:
            closed = outline + outline[:1]
            ax.plot([p[0] for p in closed], [p[1] for p in closed], color="black", linewidth=1)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title(name[:-4].replace("__", "  "), fontsize=9)
        save(fig, figures, "interference_" + name[:-4].replace("=", "-").replace(",", "_"))


def main():
    if len(sys.argv) != 2:
        print("usage: plot_report.py REPORT_FOLDER", file=sys.stderr)
        return 2
    report = sys.argv[1]
    figures = os.path.join(report, "figures")
    os.makedirs(figures, exist_ok=True)
    summary = read_csv(os.path.join(report, "summary.csv"))
    if summary:
        line_figures(summary, figures)
    map_figures(report, figures)
    return 0


if __name__ == "__main__":
    sys.exit(main())
