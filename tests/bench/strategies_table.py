#!/usr/bin/env python3
"""Markdown tables of docs/strategies.md from the CSV of `sky-ref strategies --efficiency`.

    python3 tests/bench/strategies_table.py docs/strategies/efficiency.csv

One table per (scene, quantity): each strategy at the largest budget it reached, its estimate
and standard error, error against the truth, relative RMSE (rel_rmse, as the plots), CPU time,
efficiency 1 / (rel_rmse^2 x CPU s) and memory; then the winners (highest efficiency) per scene.
A relative RMSE below the truth's own relative uncertainty cannot be resolved: such a row is
shown as "within truth SE" and ranked first, by CPU time.
"""
import csv
import math
import sys


def num(s):
    return float(s) if s not in ("", "inf") else math.inf


def fmt_eff(e):
    return "within truth SE" if math.isinf(e) else f"{e:.3g}"


def fmt_mem(b):
    b = int(b)
    if b == 0:
        return "0"
    for unit, size in (("MiB", 1 << 20), ("KiB", 1 << 10)):
        if b >= size:
            return f"{b / size:.3g} {unit}"
    return f"{b} B"


def efficiency(r):
    """The row's efficiency, infinite where its error is below the truth's resolution."""
    truth, truth_se = abs(num(r["truth"])), num(r["truth_se"])
    if truth > 0 and num(r["rel_rmse"]) <= truth_se / truth:
        return math.inf
    return num(r["efficiency"])


def rank(rs):
    return sorted(rs, key=lambda r: (-efficiency(r), num(r["cpu_s"])))


def main(path):
    rows = list(csv.DictReader(open(path)))
    groups = {}
    for r in rows:
        groups.setdefault((r["scene"], r["quantity"]), []).append(r)
    winners = []
    for (scene, quantity), rs in groups.items():
        print(f"\n#### {scene}: {quantity} (truth {num(rs[0]['truth']):.6g} +- {num(rs[0]['truth_se']):.2g})\n")
        print("| strategy | unbiased | budget | CPU s | estimate +- SE | error | rel. RMSE | efficiency 1/s | memory | knob |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        for r in rank(rs):
            cut = " (cut)" if r["stopped_early"] == "1" else ""
            print(f"| {r['strategy']} | {'yes' if r['unbiased'] == '1' else 'no'} | {r['budget']} {r['budget_unit']}{cut} "
                  f"| {num(r['cpu_s']):.3g} | {num(r['estimate']):.5g} +- {num(r['std_error']):.2g} "
                  f"| {100 * num(r['rel_error']):+.2f}% | {100 * num(r['rel_rmse']):.3g}% | {fmt_eff(efficiency(r))} "
                  f"| {fmt_mem(r['memory_bytes'])} | {r['knob']} |")
        ranked = rank(rs)
        unbiased = [r for r in ranked if r["unbiased"] == "1"]
        winners.append((scene, quantity, ranked[0], unbiased[0] if unbiased else None))
    print("\n#### Winners (highest efficiency at the largest budget reached)\n")
    print("| scene | quantity | winner | efficiency 1/s | rel. RMSE | CPU s | best unbiased Monte Carlo | efficiency 1/s | memory |")
    print("|---|---|---|---|---|---|---|---|---|")
    for scene, quantity, w, u in winners:
        ub = f"{u['strategy']} | {fmt_eff(efficiency(u))} | {fmt_mem(u['memory_bytes'])}" if u else "- | - | -"
        print(f"| {scene} | {quantity} | {w['strategy']} | {fmt_eff(efficiency(w))} | {100 * num(w['rel_rmse']):.3g}% "
              f"| {num(w['cpu_s']):.3g} | {ub} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: strategies_table.py EFFICIENCY.csv")
    main(sys.argv[1])
