#!/usr/bin/python3
"""Draw a study's answer: the per-arm distributions, the Pareto scatter and resolution times.

Reads a study folder written by `rad study` (DIR/study.json and DIR/ARM/tNNNN/summary.json) and
draws three panels:
  - the peak force on the person per trial, one box per arm, with the ISO/TS 15066 hand limit;
  - the Pareto scatter: mean peak force on the person against mean prompts per trial, the
    marker's area the completion rate, the arms on the Pareto front ringed;
  - the snag resolution time per trial, one box per arm.

Usage: plot_study.py STUDY_DIR [-o OUT.png]
Writes OUT.png (default STUDY_DIR/plots/study.png).
Exit codes: 0 written, 2 missing or malformed input (the message says which file), 3 no matplotlib.

Needs Debian's python3-matplotlib, importable from /usr/bin/python3.
"""

import argparse
import json
import os
import sys

EXIT_INPUT = 2
EXIT_NO_MATPLOTLIB = 3
HAND_LIMIT_N = 140.0  # ISO/TS 15066 quasi-static, hands (controller/.../body_regions.h)


class InputError(Exception):
    pass


def read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except FileNotFoundError:
        raise InputError(f"{path}: missing (is the study finished?)") from None
    except (OSError, ValueError) as e:
        raise InputError(f"{path}: unreadable ({e})") from None


def per_trial(study_dir, arm, trials):
    peaks, resolutions = [], []
    for i in range(1, trials + 1):
        s = read_json(os.path.join(study_dir, arm, f"t{i:04d}", "summary.json"))
        peaks.append(float(s.get("person_peak_n", 0.0)))
        durations = s.get("recovery_durations_s") or []
        if durations:
            resolutions.append(sum(durations) / len(durations))
    return peaks, resolutions


def draw(study_dir, out_png):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_study.py: matplotlib is missing (apt-get install python3-matplotlib)",
              file=sys.stderr)
        return EXIT_NO_MATPLOTLIB
    study = read_json(os.path.join(study_dir, "study.json"))
    arms = [a["name"] for a in study.get("arms", [])]
    if not arms:
        raise InputError(f"{study_dir}/study.json: no arms")
    trials = int(study["trials_per_arm"])
    data = {a: per_trial(study_dir, a, trials) for a in arms}
    front = set(study.get("pareto_front", []))

    fig, axes = plt.subplots(1, 3, figsize=(15, 4.8))
    ax = axes[0]
    ax.boxplot([data[a][0] for a in arms], labels=arms, showfliers=True)
    ax.axhline(HAND_LIMIT_N, color="#d62728", ls="--", lw=1, label="hand limit (ISO/TS 15066)")
    ax.set_ylabel("peak force on the person per trial [N]")
    ax.set_title("Force on the person")
    ax.legend(loc="upper left", fontsize=8)

    ax = axes[1]
    for idx, a in enumerate(study["arms"]):
        peaks = data[a["name"]][0]
        x = sum(peaks) / len(peaks)
        y = float(a["prompts_mean"])
        size = 60 + 540 * float(a["completion_rate"])
        ax.scatter([x], [y], s=size, alpha=0.6,
                   edgecolors="black" if a["name"] in front else "none", linewidths=2)
        ax.annotate(f"{a['name']}\n{100 * float(a['completion_rate']):.0f} % done", (x, y),
                    textcoords="offset points", xytext=(8, 6 + 22 * idx), fontsize=8,
                    arrowprops={"arrowstyle": "-", "lw": 0.5})
    ax.set_xlabel("mean peak force on the person [N] (lower is safer)")
    ax.set_ylabel("prompts per trial (lower is less burden)")
    ax.set_title("Safety, burden and completion (ringed: Pareto front)")

    ax = axes[2]
    ax.boxplot([data[a][1] if data[a][1] else [float("nan")] for a in arms], labels=arms)
    ax.set_ylabel("mean snag resolution time per trial [s]")
    ax.set_title("Resolution time by strategy")

    fig.suptitle(f"Study {study.get('study', '')}: {trials} paired trials per arm")
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(out_png)), exist_ok=True)
    # Through a temporary file: shards sharing a folder may draw the same picture at once.
    tmp = "%s.tmp.%d.png" % (out_png, os.getpid())
    fig.savefig(tmp, dpi=110, metadata={"Software": None})
    os.replace(tmp, out_png)
    plt.close(fig)
    return 0


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("study_dir", help="a study folder written by rad study")
    p.add_argument("-o", "--out", help="output PNG (default STUDY_DIR/plots/study.png)")
    args = p.parse_args(argv)
    if not os.path.isdir(args.study_dir):
        print(f"plot_study.py: {args.study_dir}: no such folder", file=sys.stderr)
        return EXIT_INPUT
    out = args.out or os.path.join(args.study_dir, "plots", "study.png")
    try:
        return draw(args.study_dir, out)
    except InputError as e:
        print(f"plot_study.py: {e}", file=sys.stderr)
        return EXIT_INPUT


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
