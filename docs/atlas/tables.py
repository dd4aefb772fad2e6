#!/usr/bin/env python3
"""Markdown tables of the atlas's sweeps, from docs/atlas/<name>/sweep.csv.

    python3 docs/atlas/tables.py conflict-zone-spread [more names]

A sweep over two fields (or two groups of linked fields) prints a matrix: rows the first
field's values, columns the second's. One or three fields print one row per cell. Each entry
is A [95% CI] (A to 2 places, the interval to 3); a bold A with C: the CDM arm lives
significantly longer (the interval above 0.5), with T: the threshold arm (below 0.5).
"""
import csv
import json
import sys
from pathlib import Path

ATLAS = Path(__file__).resolve().parent


def entry(r):
    a, lo, hi = float(r["a"]), float(r["a_lo"]), float(r["a_hi"])
    mark = " C" if lo > 0.5 else " T" if hi < 0.5 else ""
    text = f"{a:.2f}"
    if mark:
        text = f"**{text}**"
    return f"{text} [{lo:.3f}, {hi:.3f}]{mark}"


def number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def fmt(v):
    return f"{v:g}" if isinstance(v, float) else str(v)


def main():
    for name in sys.argv[1:]:
        rows = list(csv.DictReader(open(ATLAS / name / "sweep.csv")))
        summary = json.load(open(ATLAS / name / "sweep.json"))
        paths = [v["path"] for v in summary["vary"]]
        # Axes: a linked field (--vary +PATH) moves with the field before it, value i with
        # value i, so over the cells the two are in one-to-one correspondence.
        groups_ = []
        for p in paths:
            if groups_:
                prev = groups_[-1][0]
                pairs = {(r[prev], r[p]) for r in rows}
                if len(pairs) == len({r[prev] for r in rows}) == len({r[p] for r in rows}):
                    groups_[-1].append(p)
                    continue
            groups_.append([p])
        def label(g, r):
            return " / ".join(fmt(float(r[p])) if number(r[p]) else r[p] for p in g)

        print(f"<!-- {name} -->")
        if len(groups_) == 2:
            gx, gy = groups_
            xs, ys = [], []
            for r in rows:
                lx, ly = label(gx, r), label(gy, r)
                if lx not in xs:
                    xs.append(lx)
                if ly not in ys:
                    ys.append(ly)
            cell = {(label(gx, r), label(gy, r)): r for r in rows}
            print(f"| {' / '.join(gx)} ↓ {' / '.join(gy)} → | " + " | ".join(ys) + " |")
            print("|---" * (len(ys) + 1) + "|")
            for x in xs:
                print(f"| {x} | " + " | ".join(entry(cell[(x, y)]) for y in ys) + " |")
        else:
            heads = [" / ".join(g) for g in groups_]
            print("| " + " | ".join(heads) + " | CDM median (min) | threshold median | at the cap (cdm / thr) | A [95% CI] |")
            print("|---" * (len(heads) + 4) + "|")
            for r in rows:
                at = f"{float(r['cdm_censored']):.0%} / {float(r['threshold_censored']):.0%}"
                print("| " + " | ".join(label(g, r) for g in groups_)
                      + f" | {float(r['cdm_median_minutes']):.2f} | {float(r['threshold_median_minutes']):.2f} | {at} | {entry(r)} |")
        print()


if __name__ == "__main__":
    main()
