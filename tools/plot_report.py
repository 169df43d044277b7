#!/usr/bin/env python3
"""Figures of a sweep report (called by `swarmsim report`).

Reads REPORT/summary.csv, REPORT/timeseries/*.csv, REPORT/maps/*.csv and
REPORT/outlines/*.csv and writes REPORT/figures/*.png and *.svg:
  - METRIC_SCENARIO: mean vs the first grid parameter (robots when there is
    one), one line per combination of the others, with its 95 % band, for
    prey_delivered and individual_efficiency;
  - strategy_cost_SCENARIO: interference_steps and partition_steps as
    stacked bars vs the same parameter;
  - interference_MAP: each summed interference map as a heat map over the
    arena outline;
  - allocation_SCENARIO__COMBINATION: the storer/harvester ratio r(t) and the
    share of prey gathered over time, means with their 95 % bands, and r_t;
  - allocation_SCENARIO: every combination's mean r(t) on one axes (2 to
    MAX_LINES combinations).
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

MAX_LINES = 8  # more mean lines than this on one axes cannot be told apart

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


def value(text):
    """A CSV field as a number, NaN when it is empty."""
    number = as_number(text)
    return np.nan if number is None else number


def figure_name(stem):
    """A file name from a CSV's: '=' written '-', ',' written '_'."""
    return stem.replace("=", "-").replace(",", "_")


def save(fig, figures, name):
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(figures, f"{name}.{ext}"), dpi=120, bbox_inches="tight")
    plt.close(fig)


def has_values(rows, column):
    """Whether some row has a number in the column (a metric no run has is empty)."""
    return any(as_number(r.get(column) or "") is not None for r in rows)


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
            if not has_values(rows, f"{metric}_mean"):
                continue
            fig, ax = plt.subplots(figsize=(6.4, 4.2))
            for label, points in curves(rows, x_param, others).items():
                x = np.array([p[0] for p in points])
                mean = np.array([value(p[1][f"{metric}_mean"]) for p in points])
                low = np.array([value(p[1][f"{metric}_ci_low"]) for p in points])
                high = np.array([value(p[1][f"{metric}_ci_high"]) for p in points])
                ax.plot(x, mean, marker="o", markersize=3, label=label)
                ax.fill_between(x, low, high, alpha=0.25)
            ax.set_xlabel(LABELS.get(x_param[6:], x_param[6:]))
            ax.set_ylabel(LABELS.get(metric, metric))
            ax.set_title(f"{scenario}: mean and 95 % confidence band")
            ax.grid(alpha=0.3)
            ax.legend()
            save(fig, figures, f"{metric}_{scenario}")
        if has_values(rows, "interference_steps_mean") and has_values(rows, "partition_steps_mean"):
            groups = curves(rows, x_param, others)
            fig, ax = plt.subplots(figsize=(7.2, 4.2))
            width = 0.8 / max(1, len(groups))
            for i, (label, points) in enumerate(groups.items()):
                x = np.array([p[0] for p in points]) + (i - (len(groups) - 1) / 2) * width
                t_int = np.array([value(p[1]["interference_steps_mean"]) for p in points])
                t_part = np.array([value(p[1]["partition_steps_mean"]) for p in points])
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
        save(fig, figures, "interference_" + figure_name(name[:-4]))


def band(ax, time, series, name, **style):
    """The mean of a timeseries column as a line, its 95 % band shaded."""
    line, = ax.plot(time, np.array([value(r[f"{name}_mean"]) for r in series]), **style)
    ax.fill_between(time, np.array([value(r[f"{name}_ci_low"]) for r in series]),
                    np.array([value(r[f"{name}_ci_high"]) for r in series]),
                    color=line.get_color(), alpha=0.25, linewidth=0)
    return line


def allocation_figures(report, summary, figures):
    params = [c for c in summary[0].keys() if c.startswith("param_")]
    by_scenario = {}
    for row in summary:
        if row.get("timeseries"):
            series = read_csv(os.path.join(report, row["timeseries"]))
            if series:
                by_scenario.setdefault(row["scenario"], []).append((row, series))
    for scenario, combinations in sorted(by_scenario.items()):
        for row, series in combinations:
            time = np.array([value(r["time"]) for r in series])
            r_t = value(row.get("optimal_ratio_mean", ""))
            fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(6.4, 5.6))
            band(top, time, series, "ratio", label="r(t), mean and 95 % band")
            if not np.isnan(r_t):
                top.axhline(r_t, color="black", linestyle="--", linewidth=1, label="r_t")
            for k, at in enumerate(t for t in row.get("population_changes", "").split(";") if t):
                for ax in (top, bottom):
                    ax.axvline(float(at), color="tab:red", linestyle=":", linewidth=1,
                               label="robots left or joined" if ax is top and k == 0 else None)
            top.set_ylim(bottom=0)  # a band below 0 is the normal approximation's, not a ratio
            top.set_ylabel("r: storers / harvesters")
            top.legend(fontsize=8)
            top.grid(alpha=0.3)
            band(bottom, time, series, "gathered_share", color="tab:green")
            bottom.set_ylim(0, 1.02)
            bottom.set_ylabel("share of the run's prey gathered")
            bottom.set_xlabel("time (s)")
            bottom.grid(alpha=0.3)
            top.set_title(", ".join([scenario] + [f"{p[6:]}={row[p]}" for p in params]))
            stem = os.path.splitext(os.path.basename(row["timeseries"]))[0]
            save(fig, figures, "allocation_" + figure_name(stem))
        if len(combinations) > MAX_LINES:
            print(f"plot_report: no allocation_{scenario}: {len(combinations)} combinations, "
                  f"more than {MAX_LINES} lines on one axes", file=sys.stderr)
        elif len(combinations) > 1:
            comparison_figure(scenario, combinations, params, figures)


def comparison_figure(scenario, combinations, params, figures):
    """Every combination's mean r(t); r_t dashed, in the line's colour when it differs."""
    varying = [p for p in params if len({row[p] for row, _ in combinations}) > 1]
    targets = {round(value(row.get("optimal_ratio_mean", "")), 9) for row, _ in combinations}
    targets = {t for t in targets if not np.isnan(t)}
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for row, series in combinations:
        time = np.array([value(r["time"]) for r in series])
        line, = ax.plot(time, np.array([value(r["ratio_mean"]) for r in series]),
                        label=", ".join(f"{p[6:]}={row[p]}" for p in varying))
        r_t = value(row.get("optimal_ratio_mean", ""))
        if len(targets) > 1 and not np.isnan(r_t):
            ax.axhline(r_t, color=line.get_color(), linestyle="--", linewidth=1)
    if len(targets) == 1:
        ax.axhline(targets.pop(), color="black", linestyle="--", linewidth=1, label="r_t")
    elif len(targets) > 1:
        ax.plot([], [], color="gray", linestyle="--", linewidth=1, label="r_t (each its colour)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("r: storers / harvesters (mean)")
    ax.set_title(f"{scenario}: mean r(t) per combination")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, figures, f"allocation_{scenario}")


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
        allocation_figures(report, summary, figures)
    map_figures(report, figures)
    return 0


if __name__ == "__main__":
    sys.exit(main())
