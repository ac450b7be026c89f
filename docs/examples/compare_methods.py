#!/usr/bin/env python3
"""Compares the avoidance methods on the four-robot ring-to-ring swap, in Python.

Runs a small study in process with mrcov.sweep (every method, with and without sensing noise),
then draws two panels from the statistics it returns: the mean number of steps in which two
robots' swept discs overlap, and the smallest gap between robots, each with its 95% confidence
interval. The runs' own columns give the fraction of runs in which every robot arrived.

    PYTHONPATH=build/release/python python3 docs/examples/compare_methods.py --out methods.png
"""

import argparse
import json
import os

import matplotlib

matplotlib.use("Agg")  # no display needed: the figure goes to a file
import matplotlib.pyplot as plt
import numpy as np

import mrcov

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
METHODS = ["vo", "rvo", "hrvo", "orca", "apf"]
NOISES = [0.0, 0.2]


def study(seeds):
    with open(os.path.join(ROOT, "studies", "scenarios", "ring_to_ring_4.json")) as f:
        scenario = json.load(f)
    return {
        "name": "compare_methods",
        "scenario": scenario,
        "algorithms": ["modified"],
        "seeds": {"count": seeds},
        "grid": [
            {"avoidance.method": METHODS},
            {"sensing.robot_position_noise": NOISES, "sensing.robot_velocity_noise": NOISES},
        ],
    }


def statistic(summary, point, name):
    """(mean, ci95 low, ci95 high) of a whole-run metric at one grid point."""
    for result in summary["results"]:
        if result["point"] != point:
            continue
        for metric in result["metrics"]:
            if metric["name"] == name and metric.get("robot") is None:
                return metric["mean"], metric["ci95"][0], metric["ci95"][1]
    raise KeyError(name)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=100)
    parser.add_argument("--out", default="compare_methods.png")
    args = parser.parse_args()

    result = mrcov.sweep(study(args.seeds))
    summary, runs = result["summary"], result["runs"]

    figure, panels = plt.subplots(1, 2, figsize=(10, 4))
    width = 0.38
    x = np.arange(len(METHODS))
    for n, noise in enumerate(NOISES):
        points = [p["index"] for p in summary["points"]
                  if p["values"]["sensing.robot_position_noise"] == noise]
        label = "perfect sensing" if noise == 0 else f"noise {noise}"
        for panel, name in zip(panels, ["total_swept_robot_contacts", "robot_min_gap"]):
            stats = np.array([statistic(summary, p, name) for p in points])
            error = [stats[:, 0] - stats[:, 1], stats[:, 2] - stats[:, 0]]
            panel.bar(x + (n - 0.5) * width, stats[:, 0], width, yerr=error, capsize=3, label=label)
        for p, method in zip(points, METHODS):
            here = runs["point"] == p
            arrived = np.mean(runs["all_arrived_iteration"][here] >= 0)
            print(f"{method:5s} {label:16s} all robots arrived in {100 * arrived:5.1f}% of runs")
    panels[0].set_title("steps with two robots' swept discs overlapping")
    panels[1].set_title("smallest gap between robots (< 0: overlap)")
    for panel in panels:
        panel.set_xticks(x, METHODS)
        panel.axhline(0, color="black", linewidth=0.5)
    panels[0].legend()
    figure.suptitle(f"ring-to-ring swap, 4 robots, {args.seeds} seeds per setting (95% CI)")
    figure.tight_layout()
    figure.savefig(args.out, dpi=120)
    print(f"figure written to {args.out}")


if __name__ == "__main__":
    main()
