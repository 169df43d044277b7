#!/usr/bin/env python3
"""The cross-tier comparison of the E2 experiments (docs/tiers.md).

    tools/compare_tiers.py SWEEP_FOLDER [--swarmsim PROGRAM] [--out DIR]

Reads every finished run of a sweep over `tier` (abstract, physics) and
`robots` (scenarios/abstract/tiers.yaml), asks `swarmsim model --json` for
tier 1 at each scenario and N (on the runs' own scenario.resolved.yaml), and
writes into DIR (default SWEEP_FOLDER/report/tiers):
  - tiers.csv: one row per scenario, N and tier: runs, P mean and 95 % CI,
    settled r mean and CI, storer share, median convergence time and how
    many runs converged, r_t;
  - tiers.md: the same side by side, a row per scenario and N;
  - tiers.png / tiers.svg: P and r against N, one line per tier, per arena.
Exit status 2 on bad input, 3 when matplotlib is missing (the tables are
still written).
"""
import argparse
import csv
import glob
import json
import math
import os
import subprocess
import sys

# Student t quantiles t(0.975, df) for the 95 % interval of a mean.
T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
        2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086]
TIERS = ["model", "abstract", "physics"]


def mean_ci(values):
    values = [v for v in values if v is not None]
    n = len(values)
    if n == 0:
        return None, None, 0
    mean = sum(values) / n
    if n == 1:
        return mean, None, 1
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    t = T975[min(n - 1, len(T975)) - 1] if n - 1 <= len(T975) else 1.96
    return mean, t * sd / math.sqrt(n), n


def median(values):
    values = sorted(v for v in values if v is not None)
    if not values:
        return None
    mid = len(values) // 2
    return values[mid] if len(values) % 2 else (values[mid - 1] + values[mid]) / 2


def read_runs(folder):
    runs = []
    for path in sorted(glob.glob(os.path.join(folder, "runs", "*", "*", "rep-*", "metrics.json"))):
        with open(path) as f:
            m = json.load(f)
        params = m.get("parameters", {})
        if "robots" not in params:
            sys.exit(f"compare_tiers: {path}: the sweep has no `robots` parameter")
        m["_folder"] = os.path.dirname(path)
        m["_robots"] = int(params["robots"])
        runs.append(m)
    if not runs:
        sys.exit(f"compare_tiers: {folder}: no finished runs (runs/*/*/rep-*/metrics.json)")
    return runs


def model_prediction(swarmsim, resolved):
    done = subprocess.run([swarmsim, "model", resolved, "--json"], capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"compare_tiers: swarmsim model {resolved} failed:\n{done.stderr}")
    return json.loads(done.stdout)


def fmt(value, digits=3, ci=None):
    if value is None:
        return "-"
    text = f"{value:.{digits}g}" if abs(value) < 10 else f"{value:.0f}"
    if ci is not None:
        text += f" ± {ci:.{digits}g}" if abs(ci) < 10 else f" ± {ci:.0f}"
    return text


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("folder")
    parser.add_argument("--swarmsim", default=os.path.join(os.path.dirname(__file__), "..", "build",
                                                           "tools", "swarmsim"))
    parser.add_argument("--out")
    args = parser.parse_args()
    out = args.out or os.path.join(args.folder, "report", "tiers")
    runs = read_runs(args.folder)
    rows = {}  # (scenario, robots, tier) -> row
    resolved = {}
    # Runs compared side by side must differ in tier and N only.
    others = {}
    for m in runs:
        rest = tuple(sorted((k, v) for k, v in m["parameters"].items() if k not in ("tier", "robots")))
        others.setdefault(m["scenario"], set()).add(rest)
    for scenario, variants in others.items():
        if len(variants) > 1:
            sys.exit(f"compare_tiers: the runs of {scenario} differ in more than tier and robots: "
                     f"{sorted(variants)}")
    for m in runs:
        key = (m["scenario"], m["_robots"], m.get("tier", "physics"))
        rows.setdefault(key, []).append(m)
        resolved.setdefault((m["scenario"], m["_robots"]),
                            os.path.join(m["_folder"], "scenario.resolved.yaml"))
    table = []
    for (scenario, robots), path in sorted(resolved.items()):
        p = model_prediction(args.swarmsim, path)
        table.append({"scenario": scenario, "robots": robots, "tier": "model", "runs": 1,
                      "prey": p.get("prey_delivered"), "prey_ci": None,
                      "ratio": p.get("ratio"), "ratio_ci": None,
                      "share": p.get("storer_share"), "convergence": p.get("convergence_time"),
                      "converged": 1 if p.get("convergence_time") is not None else 0,
                      "optimal_ratio": p["optimal_ratio"], "prey_bound": p["prey_bound"]})
        for tier in TIERS[1:]:
            ms = rows.get((scenario, robots, tier), [])
            if not ms:
                continue
            prey, prey_ci, n = mean_ci([m["prey_delivered"] for m in ms])
            ratio, ratio_ci, _ = mean_ci([m.get("ratio") for m in ms])
            share, _, _ = mean_ci([m.get("storer_share") for m in ms])
            times = [m.get("convergence_time") for m in ms]
            table.append({"scenario": scenario, "robots": robots, "tier": tier, "runs": n,
                          "prey": prey, "prey_ci": prey_ci, "ratio": ratio, "ratio_ci": ratio_ci,
                          "share": share, "convergence": median(times),
                          "converged": sum(t is not None for t in times),
                          "optimal_ratio": p["optimal_ratio"], "prey_bound": p["prey_bound"]})
    os.makedirs(out, exist_ok=True)
    columns = ["scenario", "robots", "tier", "runs", "prey", "prey_ci", "ratio", "ratio_ci", "share",
               "convergence", "converged", "optimal_ratio", "prey_bound"]
    with open(os.path.join(out, "tiers.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns)
        writer.writeheader()
        for row in table:
            writer.writerow({k: ("" if row[k] is None else row[k]) for k in columns})
    by_key = {(r["scenario"], r["robots"], r["tier"]): r for r in table}
    lines = ["| arena | N | r_t | r model | r abstract | r physics | P bound | P model | P abstract | "
             "P physics | converged (abstract, physics) |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for (scenario, robots) in sorted(resolved):
        r = {t: by_key.get((scenario, robots, t)) for t in TIERS}
        get = lambda t, k: r[t][k] if r[t] else None
        conv = ", ".join(f"{fmt(get(t, 'convergence'))} s ({get(t, 'converged')}/{get(t, 'runs')})"
                         if r[t] else "-" for t in TIERS[1:])
        lines.append(f"| {scenario} | {robots} | {fmt(r['model']['optimal_ratio'])} | "
                     f"{fmt(get('model', 'ratio'))} | {fmt(get('abstract', 'ratio'), ci=get('abstract', 'ratio_ci'))} | "
                     f"{fmt(get('physics', 'ratio'), ci=get('physics', 'ratio_ci'))} | "
                     f"{fmt(r['model']['prey_bound'])} | {fmt(get('model', 'prey'))} | "
                     f"{fmt(get('abstract', 'prey'), ci=get('abstract', 'prey_ci'))} | "
                     f"{fmt(get('physics', 'prey'), ci=get('physics', 'prey_ci'))} | {conv} |")
    with open(os.path.join(out, "tiers.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        print(f"compare_tiers: {e}: no figure", file=sys.stderr)
        return 3
    scenarios = sorted({s for s, _ in resolved})
    fig, axes = plt.subplots(2, len(scenarios), figsize=(5 * len(scenarios), 7), squeeze=False)
    for column, scenario in enumerate(scenarios):
        for tier, style in zip(TIERS, ["k--", "C0o-", "C3s-"]):
            rs = sorted((r for r in table if r["scenario"] == scenario and r["tier"] == tier),
                        key=lambda r: r["robots"])
            if not rs:
                continue
            n = [r["robots"] for r in rs]
            for row, (value, ci) in enumerate([("prey", "prey_ci"), ("ratio", "ratio_ci")]):
                ax = axes[row][column]
                ys = [r[value] if r[value] is not None else float("nan") for r in rs]
                es = [r[ci] or 0 for r in rs]
                ax.errorbar(n, ys, yerr=es, fmt=style, capsize=3, label=tier)
        rt = next(r["optimal_ratio"] for r in table if r["scenario"] == scenario)
        axes[1][column].axhline(rt, color="grey", linestyle=":", label="r_t")
        axes[0][column].set_title(scenario)
        axes[0][column].set_ylabel("P: prey delivered in the run")
        axes[1][column].set_ylabel("r: settled storers / harvesters")
        for row in range(2):
            axes[row][column].set_xlabel("N: robots")
            axes[row][column].legend()
            axes[row][column].grid(alpha=0.3)
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"tiers.{ext}"), dpi=120)
    print(f"compare_tiers: {out}/tiers.csv, tiers.md, tiers.png", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
