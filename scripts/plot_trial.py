#!/usr/bin/python3
"""Draw one replayed trial like the paper's Figures 4-6.

Reads a trial folder written by `rad run` / `rad paper` (DIR/SET/TRIAL/ with timeseries.csv,
events.jsonl and scenario.resolved.yaml) and draws, against trial time:
  - the filtered end-effector force [N] with the potential-snag and hazardous thresholds (read
    from scenario.resolved.yaml, else from the events' text), the controller's snag, pain and
    abort states shaded behind it;
  - the end-effector speed [m/s] and the speed factor;
  - vertical markers for snag detected, 35 N crossed, compliance on, recovery attempt, timeout,
    abort, safe pose, home, emergency stop, and the waypoints;
  - the conversation (robot and participant), in a lower panel (by default for pain trials and
    `rad chat` sessions; --chat always|never to choose).

Usage: plot_trial.py TRIAL_DIR [-o OUT.png] [--pdf] [--title TEXT] [--chat auto|always|never]
Writes OUT.png (default TRIAL_DIR/plot.png) and, with --pdf, OUT.pdf beside it.
Exit codes: 0 written, 2 missing or malformed input (the message says which file), 3 no matplotlib.

Needs Debian's python3-matplotlib, importable from /usr/bin/python3.
"""

import argparse
import csv
import json
import math
import os
import re
import sys
import textwrap

EXIT_INPUT = 2
EXIT_NO_MATPLOTLIB = 3

# Event type -> (label in the legend, colour, line style, line width). Order is legend order.
MARKERS = {
    "snag_started": ("snag detected", "#e69f00", ":", 1.2),
    "snag_escalated": ("hazardous crossed", "#d62728", "-", 1.0),
    "compliance_on": ("compliance on", "#9467bd", "--", 1.2),
    "recovery_attempt": ("recovery attempt", "#1f77b4", "-.", 1.2),
    "recovery_timeout": ("recovery timeout", "#000000", "-", 2.0),
    "abort_started": ("abort", "#8c564b", "-", 2.0),
    "safe_pose_reached": ("safe pose", "#2ca02c", "--", 1.5),
    "home_reached": ("home", "#006d2c", "-", 1.5),
    "emergency_stop": ("emergency stop", "#ff00ff", "-", 2.5),
}
# A copy of kWaypointNames in controller/include/rad/controller/waypoints.h (index = waypoint).
WAYPOINT_NAMES = ["HAND", "LWRS", "LELB", "LSHO"]

# Controller states shaded behind the force trace: (label, colour).
STATE_SHADES = {
    "snag": ("snag handling", "#fdd0a2"),
    "pain": ("pain / speed check", "#c6dbef"),
    "abort": ("abort", "#d9d9d9"),
}
STATE_GROUP = {
    "snag_hold": "snag",
    "snag_prompt": "snag",
    "snag_assisting": "snag",
    "snag_follow_up": "snag",
    "recovery_compliance": "snag",
    "retracting": "snag",
    "reapproaching": "snag",
    "pain_prompt": "pain",
    "speed_check": "pain",
    "abort_opening": "abort",
    "abort_safe": "abort",
    "abort_home": "abort",
}


# The force on the person beside the robot's: summed over the body regions, from the simulation.
PERSON_LABEL = "force on the person"


class InputError(Exception):
    """A missing or malformed input file; the message names it."""


def read_timeseries(path):
    """Columns of timeseries.csv as lists: time_s, force_n, ee_speed_mps, speed_factor, state,
    and person_n (the force on the person summed over the body regions, empty when not logged)."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: missing (is this a trial folder written by rad run?)")
    cols = {"time_s": [], "force_n": [], "ee_speed_mps": [], "speed_factor": [], "state": []}
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        missing = [c for c in cols if c not in (reader.fieldnames or [])]
        if missing:
            raise InputError(f"{path}: no column {', '.join(missing)} in the header")
        person = [c for c in (reader.fieldnames or [])
                  if c.startswith("person_") and c.endswith("_force_n")]
        cols["person_n"] = []
        for line, row in enumerate(reader, start=2):
            try:
                cols["time_s"].append(float(row["time_s"]))
                cols["force_n"].append(float(row["force_n"]))
                cols["ee_speed_mps"].append(float(row["ee_speed_mps"]))
                cols["speed_factor"].append(float(row["speed_factor"]))
                cols["state"].append(row["state"])
                if person:
                    cols["person_n"].append(sum(float(row[c]) for c in person))
            except (TypeError, ValueError) as e:
                raise InputError(f"{path}:{line}: malformed row ({e})") from None
    if not cols["time_s"]:
        raise InputError(f"{path}: no samples")
    return cols


def read_events(path):
    """events.jsonl as a list of dicts (controller events and chat lines)."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: missing (is this a trial folder written by rad run?)")
    events = []
    with open(path, encoding="utf-8") as f:
        for line, text in enumerate(f, start=1):
            if not text.strip():
                continue
            try:
                e = json.loads(text)
                float(e["time_s"])
                str(e["type"])
            except (ValueError, KeyError, TypeError) as err:
                raise InputError(f"{path}:{line}: malformed event ({err})") from None
            events.append(e)
    return events


def read_thresholds(trial_dir, events):
    """(potential_n, hazardous_n, mode, set name, trial id) from scenario.resolved.yaml."""
    potential = hazardous = None
    mode = set_name = trial_id = None
    path = os.path.join(trial_dir, "scenario.resolved.yaml")
    if os.path.isfile(path):
        with open(path, encoding="utf-8") as f:
            text = f.read()
        try:
            import yaml  # python3-yaml; optional, the regexes below cover its absence

            doc = yaml.safe_load(text)
            force = doc.get("controller", {}).get("force", {})
            potential = force.get("potential_snag_n")
            hazardous = force.get("hazardous_n")
            set_name = doc.get("set")
            trial = (doc.get("trials") or [{}])[0]
            mode, trial_id = trial.get("mode"), trial.get("id")
        except Exception:  # pylint: disable=broad-except
            pass
        if potential is None:
            m = re.search(r"^\s+potential_snag_n:\s*([0-9.eE+-]+)", text, re.M)
            potential = float(m.group(1)) if m else None
        if hazardous is None:
            m = re.search(r"^\s+hazardous_n:\s*([0-9.eE+-]+)", text, re.M)
            hazardous = float(m.group(1)) if m else None
        if mode is None:
            m = re.search(r"^\s+mode:\s*(\w+)", text, re.M)
            mode = m.group(1) if m else None
    # The events quote the thresholds in their text: "(15 N)" and "35 N crossed".
    for e in events:
        text = e.get("text", "")
        if potential is None and e["type"] == "snag_started":
            m = re.search(r"\(([0-9.]+) N\)", text)
            potential = float(m.group(1)) if m else None
        if hazardous is None and e["type"] in ("band_crossed", "snag_escalated"):
            m = re.search(r"([0-9.]+) N crossed|above ([0-9.]+) N", text)
            if m:
                hazardous = float(m.group(1) or m.group(2))
    if potential is None or hazardous is None:
        raise InputError(
            f"{path}: no force thresholds (controller.force.potential_snag_n, hazardous_n)"
        )
    return float(potential), float(hazardous), mode, set_name, trial_id


def state_spans(times, states):
    """[(group, t0, t1)] for runs of consecutive samples in a shaded state group."""
    spans = []
    current, start = None, None
    for t, s in zip(times, states):
        g = STATE_GROUP.get(s)
        if g != current:
            if current is not None:
                spans.append((current, start, t))
            current, start = g, t
    if current is not None:
        spans.append((current, start, times[-1]))
    return spans


def merge_turns(chat):
    """Joins consecutive lines of one speaker less than 1 s apart into one turn."""
    turns = []
    for e in chat:
        last = turns[-1] if turns else None
        if last and last.get("speaker") == e.get("speaker") and e["time_s"] - last["end_s"] < 1.0:
            last["text"] += " " + e.get("text", "")
            last["end_s"] = e["time_s"]
        else:
            turns.append(dict(e, end_s=e["time_s"]))
    return turns


def wrap(text, width, max_lines=0):
    """Wrapped to `width` characters, at most `max_lines` lines (0: all) ending in an ellipsis."""
    lines = textwrap.wrap(text, width) or [text]
    if max_lines and len(lines) > max_lines:
        lines = lines[:max_lines]
        lines[-1] = lines[-1][: width - 1].rstrip() + "\u2026"
    return "\n".join(lines)


def draw(trial_dir, out_png, pdf, title, chat_mode):
    ts = read_timeseries(os.path.join(trial_dir, "timeseries.csv"))
    events = read_events(os.path.join(trial_dir, "events.jsonl"))
    potential, hazardous, mode, set_name, trial_id = read_thresholds(trial_dir, events)
    chat = [e for e in events if e["type"] == "chat"]
    marks = [e for e in events if e["type"] in MARKERS]
    waypoints = [e for e in events if e["type"] == "waypoint_reached"]
    if chat_mode == "auto":
        show_chat = bool(chat) and (mode == "pain" or set_name == "chat")
    else:
        show_chat = chat_mode == "always" and bool(chat)

    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.lines import Line2D
        from matplotlib.patches import Patch
    except ImportError:
        print("plot_trial.py: matplotlib is not importable (apt-get install python3-matplotlib; "
              "run with /usr/bin/python3)", file=sys.stderr)
        return EXIT_NO_MATPLOTLIB

    t = ts["time_s"]
    t_end = t[-1]
    # Start the plot a little before the garment is grasped: the wait for the person is dull.
    grasp = [e["time_s"] for e in events if e["type"] == "gripper"]
    t0 = max(0.0, min(grasp) - 2.0) if grasp else 0.0

    rows = 3 if show_chat else 2
    ratios = [3.0, 1.4, 2.8] if show_chat else [3.0, 1.4]
    fig, axes = plt.subplots(rows, 1, sharex=True, figsize=(13, 8.5 if show_chat else 6),
                             gridspec_kw={"height_ratios": ratios, "hspace": 0.08})
    ax_f, ax_v = axes[0], axes[1]

    # Shaded controller states behind the force and speed.
    present_groups = set()
    for group, a, b in state_spans(t, ts["state"]):
        for ax in (ax_f, ax_v):
            ax.axvspan(a, b, color=STATE_SHADES[group][1], alpha=0.6, lw=0, zorder=0)
        present_groups.add(group)

    ax_f.plot(t, ts["force_n"], color="#222222", lw=1.0, zorder=3, label="force (filtered)")
    if ts["person_n"]:
        ax_f.plot(t, ts["person_n"], color="#9467bd", lw=1.0, zorder=3, label=PERSON_LABEL)
    ax_f.axhline(potential, color="#e69f00", lw=1.2, ls="--", zorder=2)
    ax_f.axhline(hazardous, color="#d62728", lw=1.2, ls="--", zorder=2)
    f_max = max(max(ts["force_n"]), max(ts["person_n"], default=0.0), hazardous)
    ax_f.set_ylim(0, f_max * 1.18)
    ax_f.text(t0, potential, f" {potential:g} N potential snag", va="bottom", ha="left",
              color="#b07800", fontsize=8.5)
    ax_f.text(t0, hazardous, f" {hazardous:g} N hazardous", va="bottom", ha="left",
              color="#d62728", fontsize=8.5)
    ax_f.set_ylabel("force (N)")
    ax_f.grid(True, axis="y", alpha=0.3)

    ax_v.plot(t, ts["ee_speed_mps"], color="#1f77b4", lw=1.0, label="end-effector speed")
    ax_v.set_ylabel("speed (m/s)")
    ax_v.set_ylim(bottom=0)
    ax_v.grid(True, axis="y", alpha=0.3)
    ax_sf = ax_v.twinx()
    ax_sf.plot(t, [100.0 * s for s in ts["speed_factor"]], color="#7f7f7f", lw=1.0, ls="--",
               label="speed factor")
    ax_sf.set_ylabel("speed factor (%)", color="#7f7f7f")
    ax_sf.set_ylim(0, 110)
    ax_sf.tick_params(axis="y", colors="#7f7f7f")

    # Waypoints: thin grey lines, named along the top of the force panel.
    for e in waypoints:
        i = int(e.get("waypoint", -1))
        name = WAYPOINT_NAMES[i] if 0 <= i < len(WAYPOINT_NAMES) else f"wp{i}"
        for ax in axes:
            ax.axvline(e["time_s"], color="#9e9e9e", lw=0.8, ls="-", zorder=1)
        ax_f.text(e["time_s"], f_max * 1.16, name, rotation=0, ha="center", va="top",
                  fontsize=8, color="#555555",
                  bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "#bbbbbb", "lw": 0.5})

    used = []
    for e in marks:
        label, colour, style, width = MARKERS[e["type"]]
        for ax in (ax_f, ax_v):
            ax.axvline(e["time_s"], color=colour, ls=style, lw=width, zorder=2)
        if e["type"] not in used:
            used.append(e["type"])

    handles = [Line2D([], [], color="#222222", lw=1.0, label="force (filtered)")]
    if ts["person_n"]:
        handles.append(Line2D([], [], color="#9467bd", lw=1.0, label=PERSON_LABEL))
    handles += [Line2D([], [], color=MARKERS[k][1], ls=MARKERS[k][2], lw=MARKERS[k][3],
                       label=MARKERS[k][0]) for k in MARKERS if k in used]
    if waypoints:
        handles.append(Line2D([], [], color="#9e9e9e", lw=0.8, label="waypoint"))
    handles += [Patch(color=STATE_SHADES[g][1], label=STATE_SHADES[g][0])
                for g in STATE_SHADES if g in present_groups]
    ax_f.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8.5,
                frameon=False)
    v_handles = [Line2D([], [], color="#1f77b4", lw=1.0, label="end-effector speed"),
                 Line2D([], [], color="#7f7f7f", lw=1.0, ls="--", label="speed factor")]
    ax_v.legend(handles=v_handles, loc="upper left", bbox_to_anchor=(1.06, 1.0), fontsize=8.5,
                frameon=False)

    if show_chat:
        ax_c = axes[2]
        ax_c.set_ylim(0, 1)
        ax_c.axhline(0.5, color="#cccccc", lw=0.6)
        ax_c.set_yticks([0.75, 0.25])
        ax_c.set_yticklabels(["robot", "participant"])
        ax_c.tick_params(axis="y", length=0)
        for side in ("top", "right"):
            ax_c.spines[side].set_visible(False)
        shown = merge_turns([e for e in chat if e["time_s"] >= t0])
        span = max(t_end - t0, 1e-6)
        # Greedy rows: each box goes in the highest row of its speaker's half that is free at
        # its time; a box's width is estimated from its longest line (7 pt text).
        per_char = span * 0.058 / (13 * 0.73)  # [s of plot per character]
        free_from = {"robot": [-1e9] * 3, "participant": [-1e9] * 3}
        levels = {"robot": [0.985, 0.81, 0.635], "participant": [0.43, 0.255, 0.08]}
        for e in shown:
            key = "robot" if e.get("speaker") == "robot" else "participant"
            text = wrap(e.get("text", ""), 40, max_lines=3)
            width = per_char * max(len(line) for line in text.split("\n")) + 0.012 * span
            x = e["time_s"]
            ha = "left"
            if x + width > t_end:
                ha, x0 = "right", x - width
            else:
                x0 = x
            row = next((i for i, f in enumerate(free_from[key]) if f <= x0), None)
            if row is None:
                row = min(range(3), key=lambda i: free_from[key][i])
            free_from[key][row] = x0 + width
            y = levels[key][row]
            colour = "#1f4e79" if key == "robot" else "#7a3b00"
            ax_c.text(e["time_s"], y, text, fontsize=7, va="top", ha=ha, color=colour,
                      bbox={"boxstyle": "round,pad=0.2",
                            "fc": "#eef4fa" if key == "robot" else "#fbf1e6",
                            "ec": colour, "lw": 0.4, "alpha": 0.95})
        for e in waypoints:
            ax_c.axvline(e["time_s"], color="#9e9e9e", lw=0.8, zorder=0)
        ax_c.set_xlabel("time (s)")
    else:
        ax_v.set_xlabel("time (s)")
    ax_f.set_xlim(t0, t_end + 0.01 * (t_end - t0))

    if not title:
        parts = [p for p in (set_name, trial_id) if p]
        title = " / ".join(parts) if parts else os.path.basename(os.path.abspath(trial_dir))
        if mode:
            title += f"  ({mode})"
    fig.suptitle(title, x=0.07, ha="left", fontsize=12, fontweight="bold")
    fig.subplots_adjust(left=0.07, right=0.80, top=0.93, bottom=0.08)

    out_dir = os.path.dirname(os.path.abspath(out_png))
    os.makedirs(out_dir, exist_ok=True)
    # No timestamps in the files: the same trial gives the same bytes.
    fig.savefig(out_png, dpi=110, metadata={"Software": None})
    if pdf:
        fig.savefig(os.path.splitext(out_png)[0] + ".pdf",
                    metadata={"Creator": None, "Producer": None, "CreationDate": None})
    plt.close(fig)
    return 0


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("trial_dir", help="a trial folder: DIR/SET/TRIAL")
    p.add_argument("-o", "--out", help="output PNG (default TRIAL_DIR/plot.png)")
    p.add_argument("--pdf", action="store_true", help="also write a PDF beside the PNG")
    p.add_argument("--title", default="", help="figure title (default SET / TRIAL (mode))")
    p.add_argument("--chat", choices=["auto", "always", "never"], default="auto",
                   help="conversation panel: auto (pain trials and rad chat sessions)")
    args = p.parse_args(argv)
    if not os.path.isdir(args.trial_dir):
        print(f"plot_trial.py: {args.trial_dir}: no such folder", file=sys.stderr)
        return EXIT_INPUT
    out = args.out or os.path.join(args.trial_dir, "plot.png")
    try:
        return draw(args.trial_dir, out, args.pdf, args.title, args.chat)
    except InputError as e:
        print(f"plot_trial.py: {e}", file=sys.stderr)
        return EXIT_INPUT


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
