"""Push recovery's outputs: the summary per condition, table.md, results.csv,
results.json and the plots, and --replot (all of them again from results.json)."""

import argparse
import json
import os
import statistics

from rc3d.experiments.push_episodes import (AFTER_PUSH_S, DIRECTIONS, GAIT_CYCLE_S, MODES,
                                            PHASES_PER_CYCLE, PUSH_AT_S, TILT_AT_NS,
                                            TILT_WINDOW_S, ExperimentError, balance_scale,
                                            bisection_step)
from rc3d.seeds import seeds_text


def summarise(rows):
    """Per (direction, mode, balance): median/min/max over the seeds of the
    largest push survived and of the lowest push that felled the robot."""
    groups = {}
    for r in rows:
        groups.setdefault((r["direction"], r["mode"], r["balance"]), []).append(r)
    table = []
    for (direction, mode, balance), rs in groups.items():
        rs = sorted(rs, key=lambda r: r["seed"])
        vals = [r["survived_ns"] for r in rs if r["survived_ns"] is not None]
        fells = [r["lowest_fell_ns"] for r in rs if r.get("lowest_fell_ns") is not None]
        table.append({"direction": direction, "mode": mode, "balance": balance,
                      "seeds": [r["seed"] for r in rs],
                      "survived_ns_per_seed": [r["survived_ns"] for r in rs],
                      "lowest_fell_ns_per_seed": [r.get("lowest_fell_ns") for r in rs],
                      "median_ns": round(statistics.median(vals), 3) if vals else None,
                      "min_ns": min(vals) if vals else None,
                      "max_ns": max(vals) if vals else None,
                      "lowest_fell_median_ns": (round(statistics.median(fells), 3)
                                                if fells else None),
                      "non_monotone_seeds": [r["seed"] for r in rs
                                             if not r.get("monotone", True)],
                      "fell_unpushed_seeds": [r["seed"] for r in rs
                                              if r["survived_ns"] is None],
                      "capped": any(r["fell_ns"] is None for r in rs)})
        tilts = [t for t in (tilt_at(r, TILT_AT_NS) for r in rs) if t is not None]
        table[-1]["tilt_at_ns"] = TILT_AT_NS
        table[-1]["tilt_median_rad"] = round(statistics.median(tilts), 4) if tilts else None
        table[-1]["tilt_seeds"] = len(tilts)
    return table


def tilt_at(row, impulse_ns):
    """Peak trunk tilt after a push of impulse_ns in one bisection, if it tried that
    impulse and the robot stayed up (JSON keys are strings)."""
    for j, tilt in (row.get("peak_tilt_rad") or {}).items():
        if abs(float(j) - impulse_ns) < 1e-6:
            return tilt
    return None


def paired(rows, direction, mode, balance="on", against="off"):
    """One balance setting against another on the same seeds (same noise, same
    push time): seeds where it survived more, less, the same (within the
    resolution), and the median of the per-seed differences."""
    by = {(r["balance"], r["seed"]): r for r in rows
          if r["direction"] == direction and r["mode"] == mode}
    diffs = []
    for (b, seed), r in sorted(by.items(), key=lambda kv: kv[0][1]):
        other = by.get((against, seed))
        if b != balance or other is None:
            continue
        if r["survived_ns"] is None or other["survived_ns"] is None:
            continue
        diffs.append(r["survived_ns"] - other["survived_ns"])
    if not diffs:
        return None
    eps = 1e-6
    return {"more": sum(d > eps for d in diffs), "less": sum(d < -eps for d in diffs),
            "equal": sum(abs(d) <= eps for d in diffs),
            "median_diff_ns": round(statistics.median(diffs), 3)}


def cell(v):
    return "-" if v is None else f"{v:.2f}"


def markdown(table, rows, args):
    lines = []
    if "on" in args.balance or "off" in args.balance:
        lines += main_table(table, rows, args)
    else:
        lines.append("(neither balance on nor off was run)")
    return more_tables(lines, table, rows, args)


def table_cells(args):
    """(direction, mode, its table label) for every row of a direction x mode table."""
    for direction in args.directions:
        for mode in args.modes:
            yield direction, mode, "stand" if mode == "stand" else f"walk {MODES[mode]:g} m/s"


def balance_columns_table(args, labels, cell_text, by):
    """A direction x mode table with one column per balance label; cell_text(direction,
    mode, label, its table entry or None) -> the cell."""
    lines = ["| direction | mode | " + " | ".join(labels) + " |",
             "|---|---|" + "---|" * len(labels)]
    for direction, mode, walk in table_cells(args):
        cells = [cell_text(direction, mode, b, by.get((direction, mode, b))) for b in labels]
        lines.append(f"| {direction} | {walk} | {' | '.join(cells)} |")
    return lines


def main_table(table, rows, args):
    lines = ["| direction | mode | balance ON: survived, median (min-max) N·s | ON: lowest "
             "fall | balance OFF: survived, median (min-max) N·s | OFF: lowest fall | "
             "ON - OFF, median of seeds | seeds ON more / less / same |",
             "|---|---|---|---|---|---|---|---|"]
    by = {(t["direction"], t["mode"], t["balance"]): t for t in table}
    for direction, mode, walk in table_cells(args):
        cells = []
        for balance in ("on", "off"):
            t = by.get((direction, mode, balance))
            if t is None:
                cells += ["not run", "-"]
                continue
            cap = " (≥ cap)" if t["capped"] else ""
            cells.append(f"{cell(t['median_ns'])} ({cell(t['min_ns'])}-"
                         f"{cell(t['max_ns'])}){cap}")
            cells.append(cell(t["lowest_fell_median_ns"]))
        p = paired(rows, direction, mode)
        diff = f"{p['median_diff_ns']:+.2f}" if p else "-"
        counts = f"{p['more']} / {p['less']} / {p['equal']}" if p else "-"
        lines.append(f"| {direction} | {walk} | {' | '.join(cells)} | {diff} | {counts} |")
    return lines


def more_tables(lines, table, rows, args):
    by = {(t["direction"], t["mode"], t["balance"]): t for t in table}
    notes = []
    lines.append("")
    lines.append(f"Largest impulse on the torso centre (N·s) after which the robot did not "
                 f"fall, bisection in [0, {args.max_impulse:g}] to "
                 f"{bisection_step(args.max_impulse, args.tolerance):.3g} N·s (--tolerance "
                 f"{args.tolerance:g}) "
                 f"plus {args.check} checks below, seeds {args.seeds_text}; \"lowest fall\": "
                 f"median over the seeds of the smallest impulse tried that felled it. Push "
                 f"at {PUSH_AT_S['stand']:g} s standing; walking at {PUSH_AT_S['walk']:g} s "
                 f"+ (seed-1 mod {PHASES_PER_CYCLE}) x {GAIT_CYCLE_S / PHASES_PER_CYCLE:g} s "
                 f"(the gait phase); watched for {AFTER_PUSH_S:g} s after.")
    if any(t.get("tilt_seeds") for t in table):
        labels = list(args.balance)
        lines += ["", f"Peak trunk tilt (ground truth, rad) in the {TILT_WINDOW_S:g} s after a "
                  f"{TILT_AT_NS:g} N·s push, median over the seeds that stayed up (their "
                  "number):", ""]
        lines += balance_columns_table(
            args, labels,
            lambda direction, mode, b, t: "-" if t is None or t.get("tilt_median_rad") is None
            else f"{t['tilt_median_rad']:.3f} ({t['tilt_seeds']})", by)
    others = [b for b in args.balance if b not in ("on", "off")]
    if others:
        lines += ["", "Balance gains scaled (xK: every gain of every set times K, P gains "
                  "capped at 2): largest push survived, median (min-max) N·s; lowest fall; "
                  "where OFF was run, against OFF per seed: median difference (seeds more / "
                  "less / same)", ""]

        def gain_cell(direction, mode, b, t):
            if t is None:
                return "not run"
            vs = paired(rows, direction, mode, b, "off")
            vs = (f"; vs OFF {vs['median_diff_ns']:+.2f} ({vs['more']}/{vs['less']}/"
                  f"{vs['equal']})" if vs else "")
            return (f"{cell(t['median_ns'])} ({cell(t['min_ns'])}-{cell(t['max_ns'])}); "
                    f"{cell(t['lowest_fell_median_ns'])}{vs}")

        lines += balance_columns_table(args, others, gain_cell, by)
    for t in table:
        what = f"{t['direction']} {t['mode']} balance {t['balance']}"
        if t["non_monotone_seeds"]:
            notes.append(f"{what}: a fall below a survived push on seed(s) "
                         f"{', '.join(map(str, t['non_monotone_seeds']))}")
        if t["fell_unpushed_seeds"]:
            notes.append(f"{what}: fell without a push on seed(s) "
                         f"{', '.join(map(str, t['fell_unpushed_seeds']))}")
    if notes:
        lines.append("")
        lines += [f"- {n}" for n in notes]
    return "\n".join(lines) + "\n"


def write_csv(path, rows):
    with open(path, "w") as f:
        f.write("direction,mode,balance,seed,push_t_s,survived_ns,fell_ns,lowest_fell_ns,"
                "monotone,episodes\n")
        blank = lambda v: "" if v is None else v  # noqa: E731
        for r in rows:
            f.write(f"{r['direction']},{r['mode']},{r['balance']},{r['seed']},"
                    f"{r.get('push_t_s', '')},{blank(r['survived_ns'])},{blank(r['fell_ns'])},"
                    f"{blank(r.get('lowest_fell_ns'))},{int(r.get('monotone', True))},"
                    f"{len(r['tried'])}\n")


def plot(path, table, args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(args.modes), figsize=(5.5 * len(args.modes), 4),
                             squeeze=False)
    by = {(t["direction"], t["mode"], t["balance"]): t for t in table}
    for ax, mode in zip(axes[0], args.modes):
        n = len(args.balance)
        width = 0.8 / n
        for k, balance in enumerate(args.balance):
            xs, ys, lo, hi = [], [], [], []
            for i, direction in enumerate(args.directions):
                t = by.get((direction, mode, balance))
                if not t or t["median_ns"] is None:
                    continue
                xs.append(i + (k - (n - 1) / 2) * width)
                ys.append(t["median_ns"])
                lo.append(max(0.0, t["median_ns"] - t["min_ns"]))
                hi.append(max(0.0, t["max_ns"] - t["median_ns"]))
            bars = ax.bar(xs, ys, width * 0.95, yerr=[lo, hi], capsize=3,
                          label=f"active balance {balance.upper()}: largest survived")
            fx, fy = [], []
            for x, direction in zip(xs, [d for d in args.directions
                                         if by.get((d, mode, balance)) and
                                         by[(d, mode, balance)]["median_ns"] is not None]):
                t = by[(direction, mode, balance)]
                per_seed = [float("nan") if v is None else v for v in t["survived_ns_per_seed"]]
                ax.plot([x] * len(per_seed), per_seed, ".", color="k", ms=3)
                if t["lowest_fell_median_ns"] is not None:
                    fx.append(x)
                    fy.append(t["lowest_fell_median_ns"])
            ax.plot(fx, fy, "v", color=bars.patches[0].get_facecolor() if bars.patches else None,
                    mec="k", ms=6, label=f"{balance.upper()}: lowest fall (median)")
        ax.set_xticks(range(len(args.directions)))
        ax.set_xticklabels(args.directions)
        ax.set_ylabel("largest push survived (N·s)")
        ax.set_title("standing" if mode == "stand" else f"walking {MODES[mode]:g} m/s")
        ax.grid(True, axis="y", alpha=0.3)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.0), fontsize=8,
               ncol=min(4, len(labels)))
    fig.suptitle("Push recovery: impulse on the torso (median over seeds, bars min-max, "
                 "dots per seed)")
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def plot_phase(path, rows, args):
    """Walking: the largest push survived against when in the gait it came (the
    seeds' push times), one panel per direction, a line per balance setting."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    walk = [r for r in rows if MODES.get(r["mode"], 0) > 0]
    if not walk:
        return False
    fig, axes = plt.subplots(1, len(args.directions), figsize=(3.6 * len(args.directions), 3.4),
                             squeeze=False, sharey=True)
    for ax, direction in zip(axes[0], args.directions):
        for balance in args.balance:
            pts = sorted((r["push_t_s"], r["survived_ns"]) for r in walk
                         if r["direction"] == direction and r["balance"] == balance and
                         r["survived_ns"] is not None)
            if pts:
                ax.plot([(t - PUSH_AT_S["walk"]) / GAIT_CYCLE_S for t, _ in pts],
                        [v for _, v in pts], "o-", ms=4, label=f"balance {balance.upper()}")
        ax.set_title(f"{direction}, walking {MODES['walk']:g} m/s")
        ax.set_xlabel(f"push time - {PUSH_AT_S['walk']:g} s, gait cycles ({GAIT_CYCLE_S:g} s)")
        ax.grid(True, alpha=0.3)
    axes[0][0].set_ylabel("largest push survived (N·s)")
    axes[0][0].legend(fontsize=8)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return True


def write_outputs(out_dir, rows, args):
    """table.md, results.csv, results.json and the plots; -> (markdown, file list)."""
    table = summarise(rows)
    md = markdown(table, rows, args)
    with open(os.path.join(out_dir, "table.md"), "w") as f:
        f.write(md)
    write_csv(os.path.join(out_dir, "results.csv"), rows)
    with open(os.path.join(out_dir, "results.json"), "w") as f:
        json.dump({"directions_deg_robot_frame": DIRECTIONS, "modes_vx_mps": MODES,
                   "push_at_s": PUSH_AT_S, "gait_cycle_s": GAIT_CYCLE_S,
                   "phases_per_cycle": PHASES_PER_CYCLE, "after_push_s": AFTER_PUSH_S,
                   "check": args.check, "command": getattr(args, "command", None),
                   "directions": args.directions, "modes": args.modes, "balance": args.balance,
                   "max_impulse_ns": args.max_impulse, "tolerance_ns": args.tolerance,
                   "seeds": args.seeds, "summary": table, "runs": rows}, f, indent=1,
                  default=str)
    plot(os.path.join(out_dir, "push_recovery.png"), table, args)
    files = "table.md, results.csv, results.json, push_recovery.png"
    if plot_phase(os.path.join(out_dir, "push_recovery_phase.png"), rows, args):
        files += ", push_recovery_phase.png"
    return md, files


def replot(out_dir, merge=()):
    """Table and plots again from out_dir/results.json (no episodes), with the runs
    of the results.json of each folder in `merge` added (runs of the same
    settings: same seeds, bisection and push times)."""
    with open(os.path.join(out_dir, "results.json")) as f:
        data = json.load(f)
    rows = data["runs"]
    for other in merge:
        with open(os.path.join(other, "results.json")) as f:
            more = json.load(f)
        for key in ("tolerance_ns", "max_impulse_ns", "check", "push_at_s", "gait_cycle_s"):
            if more.get(key) != data.get(key):
                raise ExperimentError(f"{other}: {key} {more.get(key)} differs from "
                                      f"{out_dir}'s {data.get(key)}")
        have = {(r["direction"], r["mode"], r["balance"], r["seed"]) for r in rows}
        rows = rows + [r for r in more["runs"]
                       if (r["direction"], r["mode"], r["balance"], r["seed"]) not in have]
        data["seeds"] = sorted(set(data["seeds"]) | set(more["seeds"]))
        data["command"] = f"{data.get('command')} + {more.get('command')}"

    def ordered(key, preferred):
        return sorted({r[key] for r in rows},
                      key=lambda v: (preferred.index(v) if v in preferred else 99, v))

    args = argparse.Namespace(
        directions=ordered("direction", list(DIRECTIONS)),
        modes=ordered("mode", list(MODES)),
        balance=sorted({r["balance"] for r in rows},
                       key=lambda b: ({"on": 0, "off": 1}.get(b, 2), balance_scale(b))),
        tolerance=data["tolerance_ns"], max_impulse=data["max_impulse_ns"],
        check=data.get("check", 0), seeds=data["seeds"], seeds_text=seeds_text(data["seeds"]),
        command=data.get("command"))
    return write_outputs(out_dir, rows, args)
