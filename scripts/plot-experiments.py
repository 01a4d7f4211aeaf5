#!/usr/bin/env python3
"""Plots of the paper's Section 6 experiments (Tang & Yu, Figs. 11-13 and the
Section 6.1 bad case) from the JSON-lines rows of `crp experiment`
(docs/experiments.md). One PNG and one SVG per experiment found in the rows.

A point (experiment, setting, solver, n) is the mean over its cases. As in the
paper ("if one of the 20 cases exceeds the limit, no data point for that
setting is included"), a point whose case failed (a limit hit, no plan,
skipped, a generator error) has no data, and neither has any larger n of the
same setting and solver; the plots mark where a line stops.

usage: plot-experiments.py ROWS.jsonl [MORE.jsonl ...] -o OUTDIR [--table]
"""
import argparse
import collections
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def failed(r):
    """As row_failed in bench/src/experiment.cpp: a proven optimum never fails."""
    if r["status"] == "optimal":
        return r["cost"] is None
    return r["status"] != "feasible" or r["stop_reason"] != "" or r["cost"] is None


def read_rows(paths):
    rows, seen = [], set()
    for path in paths:
        with open(path, encoding="utf-8") as f:
            for i, line in enumerate(f, 1):
                try:
                    r = json.loads(line)
                except json.JSONDecodeError as e:
                    sys.exit(f"{path}:{i}: not a JSON row ({e})")
                key = (r["experiment"], r["setting"], r["n"], r["repeat"], r["seed"], r["exits"],
                       r["exit_placement"], r["solver"])
                if key not in seen:
                    seen.add(key)
                    rows.append(r)
    return rows


def points(rows):
    """{(setting, solver): [(n, mean time, mean cost, cases)]} under the paper's rule."""
    by = collections.defaultdict(lambda: collections.defaultdict(list))
    for r in rows:
        by[(r["setting"], r["solver"])][r["n"]].append(r)
    out, stops = {}, {}
    for line, per_n in by.items():
        pts = []
        for n in sorted(per_n):
            cases = per_n[n]
            if any(failed(r) for r in cases):
                stops[line] = n
                break  # no data here, nor at any larger n
            t = sum(r["time_s"] for r in cases) / len(cases)
            c = sum(r["cost"] for r in cases) / len(cases)
            pts.append((n, t, c, len(cases)))
        out[line] = pts
    return out, stops


def table(rows):
    """Markdown: one line per (setting, solver, n) with the point's status under the paper's rule."""
    by = collections.defaultdict(lambda: collections.defaultdict(list))
    for r in rows:
        by[(r["experiment"], r["setting"], r["solver"])][r["n"]].append(r)
    out = ["| experiment | setting | solver | n | cases | failed / skipped | mean time s | max time s | "
           "mean cost | mean gap to optimum |",
           "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    opt = {}
    for r in rows:
        if r["status"] == "optimal":
            opt[(r["experiment"], r["setting"], r["n"], r["repeat"], r["seed"])] = r["cost"]
    for line in sorted(by):
        stopped = False
        for n in sorted(by[line]):
            cases = by[line][n]
            bad = [r for r in cases if failed(r)]
            skipped = [r for r in bad if r["status"] == "skipped"]
            ok = [r for r in cases if not failed(r)]
            stopped = stopped or bool(bad)
            gaps = [r["cost"] / opt[k] - 1 for r in ok
                    if (k := (r["experiment"], r["setting"], r["n"], r["repeat"], r["seed"])) in opt and opt[k] > 0]
            mt = sum(r["time_s"] for r in ok) / len(ok) if ok else float("nan")
            xt = max((r["time_s"] for r in ok), default=float("nan"))
            mc = sum(r["cost"] for r in ok) / len(ok) if ok else float("nan")
            gap = f"{100 * sum(gaps) / len(gaps):.3f} %" if gaps else ""
            status = f"{len(bad) - len(skipped)} / {len(skipped)}" + (" (no data)" if stopped else "")
            out.append(f"| {line[0]} | {line[1]} | {line[2]} | {n} | {len(cases)} | {status} | {mt:.3g} | {xt:.3g} | "
                       f"{mc:.6g} | {gap} |")
    return "\n".join(out) + "\n"


def save(fig, outdir, name):
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(outdir, f"{name}.{ext}"), dpi=110, bbox_inches="tight")
    plt.close(fig)


def optima(rows):
    """{case without solver: proven optimum}."""
    return {(r["setting"], r["n"], r["repeat"], r["seed"], r["exits"]): r["cost"]
            for r in rows if r["status"] == "optimal" and r["cost"]}


def gap_points(rows, line, ns):
    """Mean percent over the proven optimum of the solver's cases, per n (cases with an optimum only)."""
    opt = optima(rows)
    out = []
    for n in ns:
        g = [100 * (r["cost"] / opt[k] - 1) for r in rows
             if (r["setting"], r["solver"], r["n"]) == (line[0], line[1], n) and not failed(r)
             and (k := (r["setting"], r["n"], r["repeat"], r["seed"], r["exits"])) in opt]
        out.append(sum(g) / len(g) if g else float("nan"))
    return out


def time_cost_figure(rows, title, label_of, outdir, name, gap=False):
    pts, stops = points(rows)
    fig, axes = plt.subplots(1, 3 if gap else 2, figsize=(16 if gap else 11, 4.4), constrained_layout=True)
    ax_t, ax_c = axes[0], axes[1]
    for line in sorted(pts, key=lambda k: (k[0], k[1])):
        p = pts[line]
        if not p:
            continue
        ns = [x[0] for x in p]
        drawn = ax_t.plot(ns, [max(x[1], 1e-4) for x in p], marker="o", label=label_of(line))
        if line in stops:  # the first n without data: a case failed there
            ax_t.plot([stops[line]], [max(p[-1][1], 1e-4)], marker="x", ms=10, mew=2, ls="",
                      color=drawn[0].get_color())
        ax_c.plot(ns, [x[2] for x in p], marker="o", label=label_of(line))
        if gap:
            axes[2].plot(ns, gap_points(rows, line, ns), marker="o", label=label_of(line))
    if gap:
        axes[2].set_xlabel("number of objects n")
        axes[2].set_ylabel("cost over the proven optimum, % (mean)")
        axes[2].grid(True, alpha=0.3)
        axes[2].legend(fontsize=8)
    ax_t.set_yscale("log")
    ax_t.set_xlabel("number of objects n")
    ax_t.set_ylabel("solver time per case, s (mean, log scale)")
    ax_c.set_xlabel("number of objects n")
    ax_c.set_ylabel("total travel cost (mean)")
    for ax in (ax_t, ax_c):
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    seeds = sorted({r["seed"] for r in rows})
    limit = sorted({r["time_limit"] for r in rows})
    fig.suptitle(f"{title} ({len(seeds)} seeds per point, limit {', '.join(f'{x:g}' for x in limit)} s; "
                 "x: the first n where a case failed, no data from there)", fontsize=10)
    save(fig, outdir, name)


def badcase_figure(rows, outdir):
    by = collections.defaultdict(dict)
    for r in rows:
        if not failed(r):
            by[r["repeat"]][r["solver_name"]] = r
    ks = [k for k in sorted(by) if "greedy" in by[k] and "astar" in by[k]]
    dist = [by[k]["greedy"]["cost"] / by[k]["astar"]["cost"] for k in ks]
    exe = [by[k]["greedy"]["execution_time_s"] / by[k]["astar"]["execution_time_s"] for k in ks]
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    w = 0.38
    ax.bar([k - w / 2 for k in ks], dist, w, label="travel distance, greedy / optimal")
    ax.bar([k + w / 2 for k in ks], exe, w, label="execution time, greedy / optimal")
    ax.axhline(2.1, color="C0", ls="--", lw=1, label="paper: distance 2.1x")
    ax.axhline(1.4, color="C1", ls="--", lw=1, label="paper: execution time 1.4x")
    for k, d, e in zip(ks, dist, exe):
        ax.text(k - w / 2, d + 0.02, f"{d:.2f}", ha="center", fontsize=8)
        ax.text(k + w / 2, e + 0.02, f"{e:.2f}", ha="center", fontsize=8)
    ax.set_xticks(ks)
    ax.set_xlabel("copies k of the bad-case pattern (2k objects, k exits)")
    ax.set_ylabel("ratio")
    ax.set_ylim(0, 2.4)
    ax.legend(fontsize=8, loc="lower right")
    ax.set_title("Section 6.1 bad case: greedy against the optimum (astar)", fontsize=10)
    save(fig, outdir, "badcase")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("rows", nargs="+")
    ap.add_argument("-o", "--outdir", required=True)
    ap.add_argument("--table", action="store_true", help="also write OUTDIR/table.md (one line per point)")
    a = ap.parse_args()
    rows = read_rows(a.rows)
    if a.table:
        os.makedirs(a.outdir, exist_ok=True)
        with open(os.path.join(a.outdir, "table.md"), "w", encoding="utf-8") as f:
            f.write(table(rows))
    os.makedirs(a.outdir, exist_ok=True)
    by_exp = collections.defaultdict(list)
    for r in rows:
        by_exp[r["experiment"]].append(r)
    made = []

    def by_solver(exp_rows):
        """Line labels: the solver, with the setting when the rows hold more than one."""
        many = len({r["setting"] for r in exp_rows}) > 1
        return lambda line: f"{line[0]} {line[1]}" if many else line[1]

    if by_exp["fig11"]:
        time_cost_figure(by_exp["fig11"], "Fig. 11: exact search (astar) on four settings",
                         lambda line: line[0], a.outdir, "fig11")
        made.append("fig11")
    if by_exp["fig12"]:
        time_cost_figure(by_exp["fig12"], "Fig. 12: SRN, multiple algorithms", by_solver(by_exp["fig12"]), a.outdir,
                         "fig12",
                         gap=True)
        made.append("fig12")
    if by_exp["fig13"]:
        time_cost_figure(by_exp["fig13"], "Fig. 13: SRN with three random exits", by_solver(by_exp["fig13"]), a.outdir,
                         "fig13", gap=True)
        made.append("fig13")
    if by_exp["badcase"]:
        badcase_figure(by_exp["badcase"], a.outdir)
        made.append("badcase")
    print("wrote " + ", ".join(f"{m}.png/.svg" for m in made) + f" to {a.outdir}")


if __name__ == "__main__":
    main()
