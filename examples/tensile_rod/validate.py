"""Checks of the tensile-rod runs of run_validation.sh (issue 6, Owen 2005 sec. 3.1).

    python validate.py OUT [--results results]

OUT holds the runs rod_<nx>x<ny>_v<v0>.final.dump (and .dump, .log,
.wall_s) of run_validation.sh. For every run this writes the figures of
analyze.py into OUT/figures; then, per velocity, one plot of the cumulative
fragment-mass distributions of all resolutions with the Grady-Kipp size
marked (results/mass_distribution_v<v0>.png), and the table of the checks
(results/validation.md, results/validation.json):

* few major fragments at 10 m/s (the seed saw 2-3), clearly more at 100 m/s;
* the mean length of the major fragments (>= 5 % of the rod's mass) within a
  factor 1.5 of the Grady-Kipp most probable size, at both rates;
* convergence of the mass distribution: the L1 distance between the
  cumulative distributions F(x) of two resolutions, x = fragment mass / rod
  mass, d_lin = int_0^1 |F_a - F_b| dx (in [0, 1]; 0 = identical), and the
  same in log10 x over [1e-4, 1], divided by the range (4 decades).
"""

import argparse
import glob
import json
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import analyze  # noqa: E402  (this folder's figures and Grady-Kipp size)

from sphfailure.plots import plot_mass_distributions  # noqa: E402

RUN_NAME = re.compile(r"rod_(\d+)x(\d+)_v([0-9.]+)$")
FACTOR = 1.5       # the bound on mean major length / Grady-Kipp
LOG_RANGE = 4.0    # decades of x = m / M in the log-space distance


_trapezoid = getattr(np, "trapezoid", None) or np.trapz


def step_function(masses, cdf, total, x):
    """F at x (fractions of the rod's mass) of the step function (masses, cdf)."""
    xm = np.asarray(masses, dtype=float) / total
    k = np.searchsorted(xm, x, side="right")
    F = np.concatenate([[0.0], np.asarray(cdf, dtype=float)])
    return F[k]


def l1_distances(curve_a, curve_b):
    """(d_lin, d_log): L1 distances between two cumulative distributions."""
    (_, ma, Fa, Ma), (_, mb, Fb, Mb) = curve_a, curve_b
    x = np.linspace(0.0, 1.0, 200001)
    dlin = _trapezoid(np.abs(step_function(ma, Fa, Ma, x) - step_function(mb, Fb, Mb, x)), x)
    lx = np.linspace(-LOG_RANGE, 0.0, 200001)
    xl = 10.0 ** lx
    dlog = _trapezoid(np.abs(step_function(ma, Fa, Ma, xl) - step_function(mb, Fb, Mb, xl)), lx)
    return float(dlin), float(dlog / LOG_RANGE)


def find_runs(out):
    runs = []
    for path in glob.glob(os.path.join(out, "rod_*.final.dump")):
        prefix = path[: -len(".final.dump")]
        m = RUN_NAME.search(os.path.basename(prefix))
        if m:
            runs.append((float(m.group(3)), int(m.group(1)), int(m.group(2)), prefix))
    return sorted(runs)


def wall_time(prefix):
    try:
        with open(prefix + ".wall_s") as fh:
            parts = fh.read().split()
        return int(parts[0]), (int(parts[1]) if len(parts) > 1 else None)
    except (OSError, ValueError, IndexError):
        return None, None


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", help="folder of the runs (run_validation.sh OUT)")
    ap.add_argument("--results", default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                       "results"),
                    help="folder for validation.md/.json and the distribution plots")
    args = ap.parse_args(argv)
    runs = find_runs(args.out)
    if not runs:
        print(f"validate: no rod_<nx>x<ny>_v<v0>.final.dump in {args.out}", file=sys.stderr)
        return 1
    figdir = os.path.join(args.out, "figures")
    os.makedirs(figdir, exist_ok=True)
    os.makedirs(args.results, exist_ok=True)

    rows, curves = [], {}
    for v0, nx, ny, prefix in runs:
        res, curve = analyze.analyse_run(prefix, v0, figdir)
        secs, nranks = wall_time(prefix)
        res.update(nx=nx, ny=ny, wall_s=secs, ranks=nranks)
        gk = res["grady_kipp_length_cm"]
        mean = res["major_mean_length_cm"]
        res["ratio_to_grady_kipp"] = mean / gk if mean else None
        rows.append(res)
        curves.setdefault(v0, []).append((nx, curve))
        print(f"validate: {res['run']}: {res['fragments']} fragments, {res['major_fragments']} "
              f"major, mean {mean if mean else float('nan'):.2f} cm (Grady-Kipp {gk:.2f} cm)",
              flush=True)

    distances = []
    for v0, items in sorted(curves.items()):
        items.sort()
        gk = analyze.grady_kipp(v0)
        plot_mass_distributions([c for _, c in items],
                                os.path.join(args.results, f"mass_distribution_v{v0:g}.png"),
                                marker=gk * analyze.ROD_WIDTH * analyze.RHO0, normalise=True,
                                marker_label=f"Grady-Kipp L = {gk * 100:.1f} cm",
                                xlabel="fragment mass / rod mass",
                                title=f"Tensile rod, cumulative fragment mass, v0 = {v0:g} m/s")
        for (na, ca), (nb, cb) in zip(items[:-1], items[1:]):
            dlin, dlog = l1_distances(ca, cb)
            distances.append(dict(v0=v0, a=f"{na}x{na // 4}", b=f"{nb}x{nb // 4}",
                                  l1_linear=dlin, l1_log=dlog))

    checks = []
    for v0 in sorted(curves):
        sel = [r for r in rows if r["v0"] == v0]
        for r in sel:
            ratio = r["ratio_to_grady_kipp"]
            ok = ratio is not None and 1.0 / FACTOR <= ratio <= FACTOR
            checks.append((f"{r['run']}: mean major length / Grady-Kipp within {FACTOR}",
                           f"{ratio:.2f}" if ratio else "no major fragment", ok))
    for r in rows:
        if r["v0"] == 10.0:
            checks.append((f"{r['run']}: a few major fragments (2-5)", str(r["major_fragments"]),
                           2 <= r["major_fragments"] <= 5))
    for nx in sorted({r["nx"] for r in rows}):
        lo = [r for r in rows if r["nx"] == nx and r["v0"] == 10.0]
        hi = [r for r in rows if r["nx"] == nx and r["v0"] == 100.0]
        if lo and hi:
            checks.append((f"{nx}x{nx // 4}: more fragments at 100 m/s than at 10 m/s",
                           f"{hi[0]['fragments']} vs {lo[0]['fragments']}",
                           hi[0]["fragments"] > lo[0]["fragments"]))

    lines = ["# Tensile-rod validation (examples/tensile_rod/run_validation.sh)", "",
             "Written by `validate.py`; SS304, Weibull k = 8.8e10 m^-3, m = 2.63, seed 4242, "
             "to 500 us. Major fragments hold at least 5 % of the rod's mass; their length is "
             "mass / (rho0 W). Failed nodes count as individual fragments in the distributions.",
             "", "| run | v0 (m/s) | nodes | wall (s) x ranks | fragments | major | mean major "
             "length (cm) | Grady-Kipp (cm) | ratio | failed mass |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        mean = r["major_mean_length_cm"]
        wall = f"{r['wall_s']} x {r['ranks']}" if r["wall_s"] is not None else "-"
        ratio_text = f"{r['ratio_to_grady_kipp']:.2f}" if mean else "-"
        mean_text = f"{mean:.2f}" if mean else "-"
        lines.append(f"| {r['run']} | {r['v0']:g} | {r['nx'] * r['ny']} | {wall} | "
                     f"{r['fragments']} | {r['major_fragments']} | "
                     f"{mean_text} | {r['grady_kipp_length_cm']:.2f} | "
                     f"{ratio_text} | "
                     f"{100 * r['failed_mass_fraction']:.1f} % |")
    lines += ["", "## Convergence of the cumulative mass distribution", "",
              "L1 distance between the cumulative distributions F(x), x = fragment mass / rod "
              "mass: `linear` = int_0^1 |F_a - F_b| dx, `log` = int |F_a - F_b| dlog10(x) over "
              "[1e-4, 1] / 4. Both lie in [0, 1]; 0 means identical curves.", "",
              "| v0 (m/s) | a | b | L1 linear | L1 log |", "|---|---|---|---|---|"]
    for d in distances:
        lines.append(f"| {d['v0']:g} | {d['a']} | {d['b']} | {d['l1_linear']:.3f} | "
                     f"{d['l1_log']:.3f} |")
    lines += ["", "## Checks", "", "| check | value | result |", "|---|---|---|"]
    for name, value, ok in checks:
        lines.append(f"| {name} | {value} | {'pass' if ok else 'FAIL'} |")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(args.results, "validation.md"), "w") as fh:
        fh.write(text)
    with open(os.path.join(args.results, "validation.json"), "w") as fh:
        json.dump(dict(runs=rows, distances=distances,
                       checks=[dict(check=n, value=v, ok=bool(o)) for n, v, o in checks]),
                  fh, indent=2)
    print(text)
    print(f"validate: tables and plots in {os.path.abspath(args.results)}, figures in "
          f"{os.path.abspath(figdir)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
