"""The tensile rod's fragment size against strain rate (Grady & Kipp 1980).

    python rate_scan.py OUT [--results results] [--prefix rate_scan]

OUT holds runs rod_<nx>x<ny>_v<v0>[_s<seed>][_<tag>].final.dump of
run_rate_scan.sh (tag: a name for a set of non-default input variables, e.g.
a crack model under comparison).  For each tag and resolution it lists, per
end velocity v0 (strain rate 2 v0 / L), the fragments, the failed mass and
the mass-weighted fragment size against the Grady-Kipp most probable size,
fits the slope of log size against log strain rate (Grady-Kipp:
-m / (m + 3) for the Weibull modulus m), gives the log-space L1 distance of
the cumulative mass distributions of neighbouring resolutions, and checks
the targets of this validation (below).  It writes <prefix>.md and
<prefix>.json into the results folder and <prefix>.png: the log-log plot of
size against strain rate with the Grady-Kipp line, and the failed mass
against resolution.

Targets, at 200x50 (seed 4242): size within a factor 1.5 of Grady-Kipp at
every rate; slope within 0.1 of -m / (m + 3); failed mass below 20 % at
100 m/s (below 10 % at 400x100); 2 to 5 major pieces (>= 5 % of the mass) at
10 m/s.
"""

import argparse
import glob
import json
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import analyze  # noqa: E402  (fragment numbers and the Grady-Kipp size)
import validate  # noqa: E402  (L1 distances of mass distributions)

RUN_NAME = re.compile(r"rod_(\d+)x(\d+)_v([0-9.]+)(?:_s(\d+))?(?:_([A-Za-z][A-Za-z0-9-]*))?$")
DEFAULT_SEED = 4242
FACTOR = 1.5
SLOPE_TOLERANCE = 0.1
TARGET_NX = 200
GK_SLOPE = -analyze.WEIBULL_M / (analyze.WEIBULL_M + 3.0)


def strain_rate(v0):
    return 2.0 * v0 / analyze.ROD_LENGTH


def find_runs(out):
    runs = []
    for path in glob.glob(os.path.join(out, "rod_*.final.dump")):
        prefix = path[: -len(".final.dump")]
        m = RUN_NAME.search(os.path.basename(prefix))
        if m:
            seed = int(m.group(4)) if m.group(4) else DEFAULT_SEED
            runs.append({"tag": m.group(5) or "default", "nx": int(m.group(1)),
                         "ny": int(m.group(2)), "v0": float(m.group(3)), "seed": seed,
                         "prefix": prefix})
    return sorted(runs, key=lambda r: (r["tag"], r["nx"], r["v0"], r["seed"]))


def fit_slope(rates, sizes):
    """least-squares slope of log size against log strain rate (None below 2 rates)"""
    ok = [(r, s) for r, s in zip(rates, sizes) if s is not None and s > 0]
    if len(ok) < 2:
        return None
    lr, ls = np.log([r for r, _ in ok]), np.log([s for _, s in ok])
    return float(np.polyfit(lr, ls, 1)[0])


def analyse(out):
    rows, curves = [], {}
    for run in find_runs(out):
        res, curve = analyze.analyse_run(run["prefix"], run["v0"], None)
        size = res["mass_weighted_size_cm"]
        gk = res["grady_kipp_length_cm"]
        rows.append(dict(run, prefix=os.path.basename(run["prefix"]),
                         strain_rate=strain_rate(run["v0"]), fragments=res["fragments"],
                         major=res["major_fragments"], failed=res["failed_mass_fraction"],
                         size_cm=size, gk_cm=gk, size_gk=size / gk if size else None))
        if run["seed"] == DEFAULT_SEED:
            curves[(run["tag"], run["nx"], run["v0"])] = curve
    summaries = []
    for tag in sorted({r["tag"] for r in rows}):
        for nx in sorted({r["nx"] for r in rows if r["tag"] == tag}):
            mine = [r for r in rows if r["tag"] == tag and r["nx"] == nx]
            by_v = {}
            for r in mine:
                by_v.setdefault(r["v0"], []).append(r)
            v0s = sorted(by_v)
            mean_size = [np.mean([r["size_cm"] for r in by_v[v] if r["size_cm"]] or [np.nan])
                         for v in v0s]
            mean_size = [None if not np.isfinite(s) else float(s) for s in mean_size]
            rates = [strain_rate(v) for v in v0s]
            low = [(r, s) for r, s, v in zip(rates, mean_size, v0s) if v <= 30.0]
            summaries.append({
                "tag": tag, "nx": nx, "v0": v0s,
                "size_gk": [None if s is None else s / analyze.grady_kipp(v) / 100.0
                            for s, v in zip(mean_size, v0s)],
                "failed": [float(np.mean([r["failed"] for r in by_v[v]])) for v in v0s],
                "major_at_10": [r["major"] for r in by_v.get(10.0, [])],
                "slope_all": fit_slope(rates, mean_size),
                "slope_10_30": fit_slope([r for r, _ in low], [s for _, s in low]),
                "seeds": {str(v): len(by_v[v]) for v in v0s},
            })
    spread = seed_spread(rows)
    distances = []
    for (tag, nx, v0), curve in sorted(curves.items()):
        finer = curves.get((tag, 2 * nx, v0))
        if finer is not None:
            dlin, dlog = validate.l1_distances(curve, finer)
            distances.append({"tag": tag, "v0": v0, "nx": nx, "nx_fine": 2 * nx,
                              "l1_linear": dlin, "l1_log": dlog})
    return rows, summaries, distances, spread


def seed_spread(rows):
    """per tag and resolution with more than one flaw seed: the spread of size / GK and
    failed mass at each rate over those flaw seeds, and each one's slope over all rates"""
    out = []
    for tag in sorted({r["tag"] for r in rows}):
        for nx in sorted({r["nx"] for r in rows if r["tag"] == tag}):
            mine = [r for r in rows if r["tag"] == tag and r["nx"] == nx]
            seeds = sorted({r["seed"] for r in mine})
            if len(seeds) < 2:
                continue
            per_rate = []
            for v in sorted({r["v0"] for r in mine}):
                at = [r for r in mine if r["v0"] == v]
                g = [r["size_gk"] for r in at if r["size_gk"]]
                f = [r["failed"] for r in at]
                per_rate.append({"v0": v, "seeds": len(at),
                                 "size_gk_mean": float(np.mean(g)) if g else None,
                                 "size_gk_min": min(g) if g else None,
                                 "size_gk_max": max(g) if g else None,
                                 "failed_min": min(f), "failed_max": max(f),
                                 "major": [r["major"] for r in at]})
            slopes = {}
            for seed in seeds:
                by_seed = sorted((r for r in mine if r["seed"] == seed), key=lambda r: r["v0"])
                slopes[str(seed)] = fit_slope([r["strain_rate"] for r in by_seed],
                                              [r["size_cm"] for r in by_seed])
            out.append({"tag": tag, "nx": nx, "seeds": seeds, "per_rate": per_rate,
                        "slope_per_seed": slopes})
    return out


def checks(summaries):
    out = []
    for s in summaries:
        if s["nx"] != TARGET_NX:
            continue
        ok_size = all(g is not None and 1.0 / FACTOR <= g <= FACTOR for g in s["size_gk"])
        slope = s["slope_all"]
        ok_slope = slope is not None and abs(slope - GK_SLOPE) <= SLOPE_TOLERANCE
        failed100 = dict(zip(s["v0"], s["failed"])).get(100.0)
        major10 = s["major_at_10"]
        out.append({"tag": s["tag"], "size_within_1.5_all_rates": ok_size,
                    "slope": slope, "slope_within_0.1": ok_slope,
                    "failed_at_100": failed100,
                    "failed_below_20pc_at_100": failed100 is not None and failed100 < 0.2,
                    "major_pieces_at_10": major10,
                    "2_to_5_major_at_10": bool(major10) and all(2 <= m <= 5 for m in major10)})
    return out


def fmt(v, spec=".2f"):
    return "-" if v is None else format(v, spec)


def write_markdown(path, rows, summaries, distances, check_rows, note=None, spread=()):
    with open(path, "w") as fh:
        fh.write("# Tensile rod: fragment size against strain rate\n\n")
        if note:
            fh.write(note.strip() + "\n\n")
        fh.write(f"Grady-Kipp slope -m/(m+3) = {GK_SLOPE:.3f} (m = {analyze.WEIBULL_M}). "
                 "Size: mass-weighted mean fragment size (sqrt(area), or the length of a "
                 "piece wider than W x W); failed: mass fraction of failed nodes.\n\n")
        fh.write("| tag | nodes | v0 (m/s) | strain rate (1/s) | seed | fragments | major | "
                 "failed | size (cm) | Grady-Kipp (cm) | size / GK |\n")
        fh.write("|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            fh.write(f"| {r['tag']} | {r['nx']}x{r['ny']} | {r['v0']:g} | {r['strain_rate']:g} | "
                     f"{r['seed']} | {r['fragments']} | {r['major']} | {100 * r['failed']:.1f} % | "
                     f"{fmt(r['size_cm'])} | {r['gk_cm']:.2f} | {fmt(r['size_gk'])} |\n")
        fh.write("\n## Per resolution\n\n| tag | nx | size / GK at v0 = ... | failed | slope "
                 "(all rates) | slope (10-30 m/s) |\n|---|---|---|---|---|---|\n")
        for s in summaries:
            sz = ", ".join(f"{v:g}: {fmt(g)}" for v, g in zip(s["v0"], s["size_gk"]))
            fl = ", ".join(f"{v:g}: {100 * f:.0f} %" for v, f in zip(s["v0"], s["failed"]))
            fh.write(f"| {s['tag']} | {s['nx']} | {sz} | {fl} | {fmt(s['slope_all'], '.3f')} | "
                     f"{fmt(s['slope_10_30'], '.3f')} |\n")
        for sp in spread:
            fh.write(f"\n## Flaw-seed spread, {sp['tag']} {sp['nx']}x{sp['nx'] // 4} "
                     f"(seeds {', '.join(str(x) for x in sp['seeds'])})\n\n"
                     "| v0 (m/s) | seeds | size / GK mean | min - max | failed min - max | "
                     "major pieces |\n|---|---|---|---|---|---|\n")
            for q in sp["per_rate"]:
                fh.write(f"| {q['v0']:g} | {q['seeds']} | {fmt(q['size_gk_mean'])} | "
                         f"{fmt(q['size_gk_min'])} - {fmt(q['size_gk_max'])} | "
                         f"{100 * q['failed_min']:.1f} - {100 * q['failed_max']:.1f} % | "
                         f"{q['major']} |\n")
            sl = ", ".join(f"{k}: {fmt(v, '.3f')}" for k, v in sp["slope_per_seed"].items())
            fh.write(f"\nSlope over all rates, per seed: {sl}.\n")
        if distances:
            fh.write("\n## Convergence (seed 4242)\n\n| tag | v0 | resolutions | L1 linear | "
                     "L1 log |\n|---|---|---|---|---|\n")
            for d in distances:
                fh.write(f"| {d['tag']} | {d['v0']:g} | {d['nx']} vs {d['nx_fine']} | "
                         f"{d['l1_linear']:.3f} | {d['l1_log']:.3f} |\n")
        if check_rows:
            fh.write(f"\n## Targets at {TARGET_NX}x{TARGET_NX // 4}\n\n| tag | size within 1.5 | "
                     "slope | within 0.1 | failed at 100 m/s | major at 10 m/s |\n"
                     "|---|---|---|---|---|---|\n")
            for c in check_rows:
                fh.write(f"| {c['tag']} | {'yes' if c['size_within_1.5_all_rates'] else 'no'} | "
                         f"{fmt(c['slope'], '.3f')} | {'yes' if c['slope_within_0.1'] else 'no'} | "
                         f"{fmt(None if c['failed_at_100'] is None else 100 * c['failed_at_100'], '.2f')} % | "
                         f"{c['major_pieces_at_10']} |\n")


def plot(path, summaries):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.5))
    rates = np.geomspace(50.0, 4000.0, 50)
    gk = [analyze.grady_kipp(r * analyze.ROD_LENGTH / 2.0) * 100 for r in rates]
    ax1.loglog(rates, gk, "k-", label=f"Grady-Kipp (slope {GK_SLOPE:.3f})")
    for s in summaries:
        x = [strain_rate(v) for v in s["v0"]]
        y = [None if g is None else g * analyze.grady_kipp(v) * 100
             for g, v in zip(s["size_gk"], s["v0"])]
        ax1.loglog(x, y, "o-", label=f"{s['tag']} {s['nx']}x{s['nx'] // 4}")
    ax1.set_xlabel("strain rate 2 v0 / L (1/s)")
    ax1.set_ylabel("mass-weighted fragment size (cm)")
    ax1.legend(fontsize=7)
    for tag in sorted({s["tag"] for s in summaries}):
        mine = [s for s in summaries if s["tag"] == tag]
        for v in sorted({v for s in mine for v in s["v0"]}):
            pts = [(s["nx"], f) for s in mine for vv, f in zip(s["v0"], s["failed"]) if vv == v]
            if pts:
                ax2.loglog(*zip(*pts), "o-", label=f"{tag}, {v:g} m/s")
    ax2.set_xlabel("nodes along the rod")
    ax2.set_ylabel("failed mass fraction")
    ax2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("out", help="folder of the runs")
    ap.add_argument("--results", default=os.path.join(os.path.dirname(__file__), "results"))
    ap.add_argument("--prefix", default="rate_scan", help="name of the result files")
    ap.add_argument("--note", default=None, help="a paragraph for the head of the table")
    args = ap.parse_args(argv)
    rows, summaries, distances, spread = analyse(args.out)
    if not rows:
        print(f"rate_scan.py: no runs rod_<nx>x<ny>_v<v0>*.final.dump in {args.out}",
              file=sys.stderr)
        return False
    os.makedirs(args.results, exist_ok=True)
    check_rows = checks(summaries)
    base = os.path.join(args.results, args.prefix)
    write_markdown(base + ".md", rows, summaries, distances, check_rows, args.note, spread)
    with open(base + ".json", "w") as fh:
        json.dump({"runs": rows, "summaries": summaries, "distances": distances,
                   "seed_spread": spread,
                   "checks": check_rows, "grady_kipp_slope": GK_SLOPE}, fh, indent=2)
    plot(base + ".png", summaries)
    print(open(base + ".md").read())
    return True


if __name__ == "__main__":
    sys.exit(0 if main() else 1)
