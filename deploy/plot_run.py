#!/usr/bin/env -S /usr/bin/python3
"""Plot one run of stt-sim (or of the DDS stack) into a single PNG.

Usage: /usr/bin/python3 deploy/plot_run.py RUN_DIR|BAG_DIR [--out FILE.png]
                                           [--scenario FILE.yaml] [--points N] [--circles N]

Needs only numpy and matplotlib (Debian python3-matplotlib 3.6, headless: Agg backend). Call it
with /usr/bin/python3 (the shebang does) when another python3 comes first on PATH.

Reads the run folder (contract: docs/RUN.md "Output folder"):
  trace.csv      t, x0.., v0.., c0.., r, tau0.., e1, clearance, crowded, clamped (per step or decimated)
  obstacles.csv  t, id, o0.., radius (true obstacles at a decimation)
  summary.json   tau_max, reached, reach_time, max_tau_ratio, min_clearance, ...
Panels:
  (a) n = 2: the trajectory in the plane, the tube (circles B(c, r) every few seconds), obstacle
      tracks and final positions, S and T when known; n = 3: the three coordinate projections.
  (b) |tau_i| / tau_max_i against time with the bound at 1.
  (c) e1 = ||x - c|| / r against time with the bound at 1, and r(t) on a second axis.
  (d) clearance min_j ||x - o_j|| - r_o_j against time with 0 marked.
A ROS 2 bag folder (metadata.yaml and .db3, docs/MESSAGES.md) is read instead of a run folder when
given: the steps are the sequence numbers with a plant state, a tube and a command; the obstacles
are the measured ones (/stt/obstacle_measurements), so the clearance is to the measured centres;
tau_max comes from --scenario (else the largest |tau_i| of the bag, said in the title). The plot
goes to BAG_DIR/plot.png unless --out says otherwise.
S and T are not in the run files: they are taken from summary.json when it has them
("initial_set"/"target_set" or "initial"/"target" as {center, radius}), else from --scenario, else
from deploy/scenarios/<summary.scenario>.yaml next to this script, else left out.
Large traces are streamed and reduced to about --points bins: the time series panels show the
per-bin envelope (max of |tau|/tau_max and e1, min of clearance), so no peak is lost to the
subsampling; the trajectory uses the first row of each bin.
"""

import argparse
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

BLOCK_BYTES = 16 << 20
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
import stt_bag  # noqa: E402


def read_header(path):
    with open(path, "r") as f:
        return f.readline().strip().split(",")


def parse_block(text, ncols):
    values = np.fromstring(text.replace("\n", ",").rstrip(","), sep=",")
    rows = values.size // ncols
    return values[: rows * ncols].reshape(rows, ncols)


def reduce_trace(path, cols, points):
    """Streams trace.csv; returns (rows of the trajectory sample, per-bin envelopes)."""
    header = read_header(path)
    ncols = len(header)
    size = os.path.getsize(path)
    idx = {name: i for i, name in enumerate(header)}
    sample, env_tau, env_e1, env_cl, env_t = [], [], [], [], []
    tau_cols = cols["tau"]
    tau_max = cols["tau_max"]
    binrows = None
    with open(path, "r") as f:
        f.readline()
        rest = ""
        while True:
            chunk = f.read(BLOCK_BYTES)
            if not chunk and not rest:
                break
            text = rest + chunk
            if chunk:
                cut = text.rfind("\n")
                if cut < 0:
                    rest = text
                    continue
                text, rest = text[: cut + 1], text[cut + 1:]
            else:
                rest = ""
            block = parse_block(text, ncols)
            if block.shape[0] == 0:
                continue
            if binrows is None:
                bytes_per_row = max(1.0, len(text) / block.shape[0])
                est_rows = size / bytes_per_row
                binrows = max(1, int(math.ceil(est_rows / points)))
            nb = int(math.ceil(block.shape[0] / binrows))
            for b in range(nb):
                part = block[b * binrows:(b + 1) * binrows]
                sample.append(part[0])
                env_t.append(part[0, idx["t"]])
                env_tau.append(np.max(np.abs(part[:, tau_cols]) / tau_max, axis=0))
                env_e1.append(np.max(part[:, idx["e1"]]))
                env_cl.append(np.min(part[:, idx["clearance"]]))
            last = block[-1]
    sample.append(last)
    env = {
        "t": np.array(env_t),
        "tau": np.array(env_tau),
        "e1": np.array(env_e1),
        "clearance": np.array(env_cl),
    }
    return header, np.array(sample), env, binrows


def read_obstacles(path):
    if not os.path.exists(path):
        return None, None
    header = read_header(path)
    with open(path, "r") as f:
        f.readline()
        data = parse_block(f.read(), len(header))
    return header, data


def ball_from(obj):
    if isinstance(obj, dict) and "center" in obj and "radius" in obj:
        return np.array(obj["center"], dtype=float), float(obj["radius"])
    return None


def sets_from_yaml(path):
    """(S, T) as (center, radius) from a scenario file's task section, or None."""
    try:
        with open(path, "r") as f:
            text = f.read()
    except OSError:
        return None, None
    try:
        import yaml  # optional

        doc = yaml.safe_load(text)
        task = doc.get("task", {})
        return ball_from(task.get("initial")), ball_from(task.get("target"))
    except Exception:  # no PyYAML or an odd file: the flow-style lines the shipped files use
        out = []
        for key in ("initial", "target"):
            m = re.search(key + r":\s*\{\s*center:\s*\[([^\]]*)\],\s*radius:\s*([0-9.eE+-]+)", text)
            out.append((np.array([float(v) for v in m.group(1).split(",")]), float(m.group(2)))
                       if m else None)
        return out[0], out[1]


def find_sets(summary, scenario_arg):
    s_set = None
    t_set = None
    for key in ("initial_set", "initial"):
        s_set = s_set or ball_from(summary.get(key))
    for key in ("target_set", "target"):
        t_set = t_set or ball_from(summary.get(key))
    if s_set and t_set:
        return s_set, t_set
    candidates = []
    if scenario_arg:
        candidates.append(scenario_arg)
    name = summary.get("scenario")
    if name:
        here = os.path.dirname(os.path.abspath(__file__))
        candidates.append(os.path.join(here, "scenarios", name + ".yaml"))
    for path in candidates:
        if os.path.exists(path):
            ys, yt = sets_from_yaml(path)
            return s_set or ys, t_set or yt
    return s_set, t_set


def draw_plane(ax, i, j, sample, idx, n, obst, obst_idx, sets, circles, labels):
    xs = sample[:, [idx["x%d" % k] for k in range(n)]]
    cs = sample[:, [idx["c%d" % k] for k in range(n)]]
    rs = sample[:, idx["r"]]
    ts = sample[:, idx["t"]]
    # Tube: circles at evenly spaced times.
    times = np.linspace(ts[0], ts[-1], circles)
    for tc in times:
        k = min(int(np.searchsorted(ts, tc)), len(ts) - 1)
        ax.add_patch(Circle((cs[k, i], cs[k, j]), rs[k], fill=True, lw=0.6, ec="tab:blue",
                            fc="tab:blue", alpha=0.12))
    ax.plot(cs[:, i], cs[:, j], "--", color="tab:blue", lw=0.8, label="tube centre c(t)")
    ax.plot(xs[:, i], xs[:, j], "-", color="k", lw=1.2, label="state x(t)")
    ax.plot(xs[0, i], xs[0, j], "o", color="k", ms=4)
    if obst is not None and obst.shape[0]:
        ids = obst[:, obst_idx["id"]].astype(int)
        oi, oj = obst_idx["o%d" % i], obst_idx["o%d" % j]
        first = True
        for oid in np.unique(ids):
            rows = obst[ids == oid]
            ax.plot(rows[:, oi], rows[:, oj], "-", color="tab:red", lw=0.7, alpha=0.6,
                    label="obstacle tracks" if first else None)
            ax.add_patch(Circle((rows[-1, oi], rows[-1, oj]), rows[-1, obst_idx["radius"]],
                                fc="tab:red", ec="darkred", alpha=0.45,
                                label="obstacles at end" if first else None))
            first = False
    s_set, t_set = sets
    if s_set is not None and len(s_set[0]) == n:
        ax.add_patch(Circle((s_set[0][i], s_set[0][j]), s_set[1], fill=False, ls=":",
                            ec="tab:green", lw=1.2, label="S"))
    if t_set is not None and len(t_set[0]) == n:
        ax.add_patch(Circle((t_set[0][i], t_set[0][j]), t_set[1], fill=True, fc="gold",
                            alpha=0.35, ec="darkgoldenrod", lw=1.2, label="T"))
    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
    ax.set_xlabel(labels[i])
    ax.set_ylabel(labels[j])
    ax.grid(True, lw=0.3, alpha=0.5)


def tau_max_from_yaml(path):
    try:
        with open(path, "r") as f:
            m = re.search(r"tau_max:\s*\[([^\]]*)\]", f.read())
    except OSError:
        return None
    return [float(v) for v in m.group(1).split(",")] if m else None


def bag_to_run(bag_dir, run_dir, scenario):
    """Writes the run-folder files (trace.csv, obstacles.csv, summary.json) of a bag."""
    topics = stt_bag.read_bag(bag_dir)
    by_seq = {}
    for name, key in (("/stt/plant_state", "state"), ("/stt/tube", "tube"),
                      ("/stt/command", "command"), ("/stt/obstacle_measurements", "obst")):
        for _, m in topics.get(name, []):
            by_seq.setdefault(m["seq"], {})[key] = m
    steps = [k for k in sorted(by_seq) if {"state", "tube", "command"} <= set(by_seq[k])]
    if not steps:
        raise stt_bag.BagError("%s holds no step with a plant state, a tube and a command"
                               % bag_dir)
    n = len(by_seq[steps[0]]["state"]["x"])
    tau_max = tau_max_from_yaml(scenario) if scenario else None
    tau_max_known = tau_max is not None and len(tau_max) == n
    if not tau_max_known:
        tau_max = [max(max(abs(by_seq[k]["command"]["tau"][i]) for k in steps), 1e-12)
                   for i in range(n)]
    header = (["t"] + ["x%d" % i for i in range(n)] + ["v%d" % i for i in range(n)] +
              ["c%d" % i for i in range(n)] + ["r"] + ["tau%d" % i for i in range(n)] +
              ["e1", "clearance", "crowded", "clamped"])
    min_clearance = math.inf
    max_tau_ratio = 0.0
    with open(os.path.join(run_dir, "trace.csv"), "w") as trace, \
            open(os.path.join(run_dir, "obstacles.csv"), "w") as obstacles:
        trace.write(",".join(header) + "\n")
        obstacles.write(",".join(["t", "id"] + ["o%d" % i for i in range(n)] + ["radius"]) +
                        "\n")
        for k in steps:
            s, tube, u = by_seq[k]["state"], by_seq[k]["tube"], by_seq[k]["command"]
            clearance = math.inf
            for z in by_seq[k].get("obst", {}).get("measurements", []):
                d = math.dist(s["x"], z["position"]) - z["radius"]
                clearance = min(clearance, d)
                obstacles.write(",".join(repr(v) for v in [s["t"], z["id"]] + z["position"] +
                                         [z["radius"]]) + "\n")
            min_clearance = min(min_clearance, clearance)
            max_tau_ratio = max([max_tau_ratio] + [abs(u["tau"][i]) / tau_max[i]
                                                   for i in range(n)])
            row = ([s["t"]] + s["x"] + s["v"] + tube["center"] + [tube["radius"]] + u["tau"] +
                   [u["e1"], clearance if math.isfinite(clearance) else 1e300,
                    tube["crowded"], int(tube["lambda_clamped"])])
            trace.write(",".join(repr(float(v)) for v in row) + "\n")
    last_tube = by_seq[steps[-1]]["tube"]
    reach_time = next((by_seq[k]["tube"]["t"] for k in steps if by_seq[k]["tube"]["reached"]),
                      None)
    summary = {
        "scenario": os.path.basename(os.path.normpath(bag_dir)) + " (bag" +
                    ("" if tau_max_known else ", tau_max unknown: scaled to the peak |tau_i|") +
                    ")",
        "method": "recorded",
        "tau_max": tau_max,
        "reached": bool(last_tube["reached"]),
        "reach_time": reach_time,
        "steps": len(steps),
        "max_tau_ratio": max_tau_ratio,
    }
    if math.isfinite(min_clearance):
        summary["min_clearance"] = min_clearance
    with open(os.path.join(run_dir, "summary.json"), "w") as f:
        json.dump(summary, f)
    return summary


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run_dir", help="run folder, or a ROS 2 bag folder of the stack's topics")
    ap.add_argument("--out", help="PNG to write (default RUN_DIR/plot.png)")
    ap.add_argument("--scenario", help="scenario YAML for S and T (optional)")
    ap.add_argument("--points", type=int, default=4000, help="bins of the reduced trace")
    ap.add_argument("--circles", type=int, default=30, help="tube circles drawn in (a)")
    args = ap.parse_args()

    run = args.run_dir
    out = args.out or os.path.join(run, "plot.png")
    if stt_bag.is_bag(run):
        import tempfile

        with tempfile.TemporaryDirectory() as converted:
            try:
                bag_to_run(run, converted, args.scenario)
            except stt_bag.BagError as e:
                print("plot_run.py: %s" % e, file=sys.stderr)
                return 2
            return plot(converted, out, args)
    return plot(run, out, args)


def plot(run, out, args):
    with open(os.path.join(run, "summary.json")) as f:
        summary = json.load(f)
    trace_path = os.path.join(run, "trace.csv")
    header = read_header(trace_path)
    idx = {name: k for k, name in enumerate(header)}
    n = sum(1 for h in header if re.fullmatch(r"x\d+", h))
    tau_cols = [idx["tau%d" % k] for k in range(n)]
    tau_max = np.array(summary.get("tau_max", [1.0] * n), dtype=float)
    _, sample, env, binrows = reduce_trace(trace_path, {"tau": tau_cols, "tau_max": tau_max},
                                           max(10, args.points))
    obst_header, obst = read_obstacles(os.path.join(run, "obstacles.csv"))
    obst_idx = {name: k for k, name in enumerate(obst_header)} if obst_header else {}
    sets = find_sets(summary, args.scenario)
    circles = max(2, args.circles)

    labels = ["x%d" % k for k in range(n)]
    if n == 2:
        fig = plt.figure(figsize=(14, 9))
        gs = fig.add_gridspec(3, 2, width_ratios=[1.25, 1.0])
        ax_a = fig.add_subplot(gs[:, 0])
        draw_plane(ax_a, 0, 1, sample, idx, n, obst, obst_idx, sets, circles, labels)
        ax_a.legend(loc="best", fontsize=8)
        ax_a.set_title("(a) trajectory, tube B(c, r) (every %.0f s), obstacles"
                       % ((sample[-1, idx["t"]] - sample[0, idx["t"]]) / (circles - 1)))
        ax_b, ax_c, ax_d = (fig.add_subplot(gs[k, 1]) for k in range(3))
    else:
        fig = plt.figure(figsize=(16, 10))
        gs = fig.add_gridspec(2, 3)
        for p, (i, j) in enumerate([(0, 1), (0, 2), (1, 2)]):
            ax = fig.add_subplot(gs[0, p])
            draw_plane(ax, i, j, sample, idx, n, obst, obst_idx, sets, circles, labels)
            ax.set_title("(a%d) projection %s-%s" % (p + 1, labels[i], labels[j]))
            if p == 0:
                ax.legend(loc="best", fontsize=7)
        ax_b, ax_c, ax_d = (fig.add_subplot(gs[1, k]) for k in range(3))

    t = env["t"]
    reach = summary.get("reach_time") if summary.get("reached") else None
    for k in range(n):
        ax_b.plot(t, env["tau"][:, k], lw=0.9, label="|tau%d|/tau_max%d" % (k, k))
    ax_b.axhline(1.0, color="r", ls="--", lw=1.0, label="bound")
    ax_b.set_title("(b) input use |tau_i|/tau_max_i (peak %.3g)"
                   % summary.get("max_tau_ratio", float(np.max(env["tau"]))))
    peak = float(np.max(env["tau"]))
    if peak < 0.2:  # a small input use would be a flat line on a 0..1 scale
        ax_b.set_yscale("log")
        ax_b.set_ylim(bottom=max(1e-5, 0.5 * float(np.min(env["tau"][env["tau"] > 0]))
                                 if np.any(env["tau"] > 0) else 1e-5), top=2.0)
        ax_b.set_ylabel("log scale")
    else:
        ax_b.set_ylim(bottom=0.0, top=max(1.1, 1.05 * peak))
    ax_b.legend(loc="best", fontsize=8)

    ax_c.plot(t, env["e1"], color="k", lw=0.9, label="e1 = ||x-c||/r")
    ax_c.axhline(1.0, color="r", ls="--", lw=1.0, label="tube boundary")
    ax_c.set_ylim(bottom=0.0, top=max(1.1, 1.05 * float(np.max(env["e1"]))))
    ax_c.set_title("(c) tube error e1 and radius r(t)")
    ax_r = ax_c.twinx()
    ax_r.plot(sample[:, idx["t"]], sample[:, idx["r"]], color="tab:blue", lw=0.9, label="r(t)")
    ax_r.set_ylabel("r", color="tab:blue")
    ax_r.set_ylim(bottom=0.0, top=1.25 * float(np.max(sample[:, idx["r"]])))
    h1, l1 = ax_c.get_legend_handles_labels()
    h2, l2 = ax_r.get_legend_handles_labels()
    ax_c.legend(h1 + h2, l1 + l2, loc="best", fontsize=8)

    ax_d.plot(t, env["clearance"], color="tab:purple", lw=0.9, label="clearance")
    ax_d.axhline(0.0, color="r", ls="--", lw=1.0, label="contact")
    ax_d.set_title("(d) clearance min_j ||x-o_j|| - r_o_j (min %.3g)"
                   % summary.get("min_clearance", float(np.min(env["clearance"]))))
    ax_d.legend(loc="best", fontsize=8)

    for ax in (ax_b, ax_c, ax_d):
        ax.set_xlabel("t [s]")
        ax.grid(True, lw=0.3, alpha=0.5)
        if reach is not None:
            ax.axvline(reach, color="tab:green", ls=":", lw=1.0)

    title = "%s (%s): reached %s%s, steps %s" % (
        summary.get("scenario", os.path.basename(os.path.normpath(run))),
        summary.get("method", "?"), "yes" if summary.get("reached") else "no",
        " at %.2f s" % reach if reach is not None else "", summary.get("steps", "?"))
    if binrows > 1:
        title += "  [time series: envelope over bins of %d rows]" % binrows
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
