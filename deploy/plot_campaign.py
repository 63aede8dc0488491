#!/usr/bin/env -S /usr/bin/python3
"""Plot a certification campaign of stt-campaign (docs/CAMPAIGN.md).

Usage: /usr/bin/python3 deploy/plot_campaign.py DIR [DIR ...] [--out FILE.png] [--gap FILE.png]

Reads DIR/runs.csv of each campaign folder and writes
  --out  (default: DIR/reach_times.png of the first folder): a histogram of the reach times of
         the reached runs, one colour per folder (labelled by its plant and run count), with the
         median and p90 marked;
  --gap  (optional): the peak funnel ratio max |e_v,i| / rho_v,i of every run against its
         sampled-data index (a figure the certificate does not check), with the funnel boundary
         at 1 and the index 1 marked: the runs above 1 on both axes are the funnel exits.
Needs matplotlib (Debian python3-matplotlib, headless: Agg backend). Call it with /usr/bin/python3
(the shebang does) when another python3 comes first on PATH.
"""

import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_runs(folder):
    path = os.path.join(folder, "runs.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_campaign.py: {path} has no runs")
    return rows


def label_of(folder, rows):
    name = os.path.basename(os.path.normpath(folder))
    return f"{name} ({len(rows)} runs)"


def quantile(values, q):
    if not values:
        return math.nan
    position = q * (len(values) - 1)
    below = math.floor(position)
    above = min(below + 1, len(values) - 1)
    return values[below] + (position - below) * (values[above] - values[below])


def save(fig, ax, out, xlabel, ylabel, title):
    """Labels, legend and the PNG every figure of this script gets."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def plot_reach_times(campaigns, out):
    fig, ax = plt.subplots(figsize=(8, 4.5))
    all_times = sorted(
        float(r["reach_time"]) for _, rows in campaigns for r in rows if r["reached"] == "1"
    )
    if not all_times:
        sys.exit("plot_campaign.py: no run reached its target")
    bins = 40
    top = all_times[-1]
    edges = [top * k / bins for k in range(bins + 1)]
    for folder, rows in campaigns:
        times = sorted(float(r["reach_time"]) for r in rows if r["reached"] == "1")
        ax.hist(times, bins=edges, alpha=0.6, label=label_of(folder, rows) +
                f": median {quantile(times, 0.5):.1f} s, p90 {quantile(times, 0.9):.1f} s")
    for q, style in ((0.5, "--"), (0.9, ":")):
        ax.axvline(quantile(all_times, q), color="k", linestyle=style, linewidth=1,
                   label=f"all: {'median' if q == 0.5 else 'p90'} {quantile(all_times, q):.1f} s")
    save(fig, ax, out, "reach time [s] (first entry into T that lasted to the end of the run)",
         "runs",
         "stt-campaign: reach times of the reached runs")


def plot_gap(campaigns, out):
    fig, ax = plt.subplots(figsize=(7, 5))
    for folder, rows in campaigns:
        index = [float(r["sampled_data_index"]) for r in rows]
        funnel = [max(float(r["max_funnel_ratio"]), 1e-3) for r in rows]
        ax.scatter(index, funnel, s=8, alpha=0.6, label=label_of(folder, rows))
    ax.axhline(1.0, color="r", linewidth=1, label="funnel boundary |eps_v| = 1")
    ax.axvline(1.0, color="k", linestyle="--", linewidth=1, label="sampled-data index 1")
    ax.set_xscale("log")
    ax.set_yscale("log")
    save(fig, ax, out, "sampled-data index  max_i sup_s (K_i Psi(s) - s) + D_i",
         "max_i |e_v,i| / rho_v,i over the run",
         "Funnel exits of certified designs against the sampled-data index")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="+", help="campaign output folders (with runs.csv)")
    parser.add_argument("--out", help="reach-time histogram PNG (default: DIR/reach_times.png)")
    parser.add_argument("--gap", help="also write the funnel-ratio vs sampled-data-index PNG")
    args = parser.parse_args()
    campaigns = [(folder, read_runs(folder)) for folder in args.folders]
    out = args.out or os.path.join(args.folders[0], "reach_times.png")
    plot_reach_times(campaigns, out)
    print(out)
    if args.gap:
        plot_gap(campaigns, args.gap)
        print(args.gap)


if __name__ == "__main__":
    main()
