#!/usr/bin/env python3
"""Markdown tables of bench/shape_study.sh's results (its --results folder, or its --out folder):
per measure, the mean ± 95 % interval of each case with the cover and the surface clumps and their
Welch difference surface - cover (crush-post batch against feed_clump); then the trend tests
against V (shapes 1-5) and C (shapes 5-7) of each clump side by side.

    bench/shape_tables.py DIR > tables.md

DIR holds cover/, surface/ (each a scripts/study results folder, or a study --out folder with its
results/) and compare/ (the crush-post batch folder).
"""
import csv
import sys
from pathlib import Path

MEASURES = [("eta", "η", "{:.3f}"), ("largest_mm", "largest fragment (mm)", "{:.1f}"),
            ("t10_percent", "t10 (%)", "{:.1f}"), ("impact_speed_m_s", "first impact speed (m/s)", "{:.1f}"),
            ("impact_angle_deg", "first impact angle to the normal (°)", "{:.1f}"),
            ("cycles_before_breakage", "loading cycles before the first breakage", "{:.1f}")]


def rows(path):
    with open(path, newline="") as f:
        return [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]


def tables(base, clump):
    for candidate in (base / clump / "tables", base / clump / "results" / "tables"):
        if candidate.is_dir():
            return candidate
    sys.exit(f"shape_tables: no tables of {clump} under {base}")


def cell(row, stem, fmt):
    if not row or not row.get(stem + "_mean"):
        return "–"
    text = fmt.format(float(row[stem + "_mean"]))
    if row.get(stem + "_ci95"):
        text += " ± " + fmt.format(float(row[stem + "_ci95"]))
    return text


def p_text(p):
    p = float(p)
    return "p < 0.001" if p < 0.001 else f"p = {p:.2g}"


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    base = Path(sys.argv[1])
    cases = {c: {(r["shape"], r["rpm"]): r for r in rows(tables(base, c) / "batch.csv")} for c in ("cover", "surface")}
    diffs = {}
    for r in rows(base / "compare" / "differences_feed_clump.csv"):
        diffs[(r["series"], r["measure"])] = r
    keys = sorted(set(cases["cover"]) | set(cases["surface"]), key=lambda k: (int(k[1]), int(k[0])))
    for stem, label, fmt in MEASURES:
        print(f"### {label}\n")
        print("| rpm | shape | cover | surface | surface − cover (95 %) | p | seeds for 80 % |")
        print("|---|---|---|---|---|---|---|")
        for shape, rpm in keys:
            d = diffs.get((f"rpm={rpm} shape={shape}", stem))
            if d and d["ci95_low"]:
                diff = f"{fmt.format(float(d['difference']))} [{fmt.format(float(d['ci95_low']))}, {fmt.format(float(d['ci95_high']))}]"
                p = p_text(d["p"]) + (" **resolved**" if d["resolved"] == "yes" else "")
                seeds = d["seeds_80"] or "over 10⁵ (or none)"  # crush-post leaves it empty: over 100000 or no difference
            else:
                diff, p, seeds = "–", "–", "–"
            print(f"| {rpm} | {shape} | {cell(cases['cover'].get((shape, rpm)), stem, fmt)} | "
                  f"{cell(cases['surface'].get((shape, rpm)), stem, fmt)} | {diff} | {p} | {seeds} |")
        print()
    for axis, what in (("V", "the aspect ratio V (shapes 1-5)"), ("C", "the face count C (shapes 5-7)")):
        print(f"### Trends against {what}\n")
        print("| measure | rpm | cover: direction (test) | surface: direction (test) |")
        print("|---|---|---|---|")
        trend = {c: {(r["series"], r["measure"]): r for r in rows(tables(base, c) / f"trends_{axis}.csv")}
                 for c in ("cover", "surface")}
        series = sorted({s for s, _ in trend["cover"]} | {s for s, _ in trend["surface"]})
        for stem, label, _ in MEASURES:
            for s in series:
                texts = []
                for c in ("cover", "surface"):
                    t = trend[c].get((s, stem))
                    texts.append(f"{t['direction']} ({p_text(t['p'])})" if t and t["p"] else "–")
                print(f"| {label} | {s.replace('rpm=', '')} | {texts[0]} | {texts[1]} |")
        print()


if __name__ == "__main__":
    main()
