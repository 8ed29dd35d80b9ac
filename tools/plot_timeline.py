#!/usr/bin/python3
"""Draws a run report's timeline.png from its timeline.json (tools/report: RunReportWriter).

usage: plot_timeline.py TIMELINE_JSON OUT_PNG

Like the paper's Fig. 6: per adaptive task of the run, the limiting joint's effort over the
trial's attempts against the active strategy's safe limit (a step per attempt), each attempt
shaded and annotated with its strategy and the condition (or outcome) that ended it. Uses
Debian's matplotlib without a display (Agg). Exit status: 0 written, 1 bad input.
"""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the backend)

STRATEGY_COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink", "tab:olive"]


def finite(values):
    return [v if v is not None and math.isfinite(v) else float("nan") for v in values]


def draw_trial(ax, trial):
    joint = trial.get("joint") or "(no joint)"
    colours = {}
    peak = 0.0
    for attempt in trial["attempts"]:
        strategy = attempt["strategy"] or "(setup)"
        colour = colours.setdefault(strategy, STRATEGY_COLOURS[len(colours) % len(STRATEGY_COLOURS)])
        start = attempt["start_s"] or 0.0
        times = attempt["t_s"]
        end = max([start + (attempt["duration_s"] or 0.0)] + times)
        ax.axvspan(start, end, color=colour, alpha=0.08, linewidth=0)
        efforts = finite(attempt["effort_nm"])
        if times:
            ax.plot(times, efforts, color=colour, linewidth=1.2,
                    label=strategy if strategy not in ax.get_legend_handles_labels()[1] else None)
            peak = max([peak] + [abs(e) for e in efforts if not math.isnan(e)])
        limit = attempt["limit_nm"]
        if limit is not None:
            ax.hlines([limit, -limit], start, end, colors="tab:red", linestyles="--", linewidth=1.0,
                      label="safe limit" if "safe limit" not in ax.get_legend_handles_labels()[1] else None)
            peak = max(peak, limit)
        ended = attempt["ended_by"] or attempt["outcome"]
        counted = {True: "", False: " (not counted)", None: ""}[attempt["counted"]]
        ax.annotate("%d: %s\n%s%s" % (attempt["attempt"], strategy, ended, counted),
                    xy=(start, 1.0), xycoords=("data", "axes fraction"), xytext=(2, -2),
                    textcoords="offset points", va="top", fontsize=6, rotation=90)
    ax.set_ylim(-1.15 * peak if peak > 0 else -1.0, 1.35 * peak if peak > 0 else 1.0)
    result = {True: "succeeded", False: "failed", None: "no result"}[trial["success"]]
    ax.set_title("task %s, trial %d: %s" % (trial["task"], trial["trial"], result), fontsize=9)
    ax.set_ylabel("%s effort (N·m)" % joint)
    ax.grid(True, alpha=0.3)
    if ax.get_legend_handles_labels()[1]:
        ax.legend(loc="lower left", fontsize=7)


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 1
    try:
        with open(argv[1], encoding="utf-8") as f:
            timeline = json.load(f)
        trials = timeline["trials"]
    except (OSError, ValueError, KeyError) as e:
        sys.stderr.write("plot_timeline: %s: not a timeline export: %s\n" % (argv[1], e))
        return 1
    rows = max(1, len(trials))
    fig, axes = plt.subplots(rows, 1, figsize=(10, 3.6 * rows), squeeze=False)
    for ax, trial in zip(axes[:, 0], trials):
        draw_trial(ax, trial)
    if not trials:
        axes[0, 0].text(0.5, 0.5, "no adaptive task ran", ha="center", va="center")
        axes[0, 0].set_axis_off()
    axes[-1, 0].set_xlabel("time since the trial's first attempt (s)")
    fig.suptitle(timeline.get("title", ""), fontsize=10)
    fig.tight_layout()
    fig.savefig(argv[2], dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
