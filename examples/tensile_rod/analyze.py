"""Figures, fragment table and the Grady-Kipp check of tensile-rod runs.

    python analyze.py out/rod [out/rod_200 ...] [--v0 10] [--figures out]

For each run prefix PREFIX it reads PREFIX.final.dump (and PREFIX.dump, the
snapshots at 37.5, 62.5 and 100 us), writes PNGs of mass density, fragments
and strain, a fragment table PREFIX.fragments.csv, and one plot with the
cumulative fragment-mass distributions of all runs with the Grady-Kipp most
probable fragment size marked (Owen 2005, Figs. 5-11).
"""

import argparse
import json
import os
import sys

import numpy as np

from sphfailure.analytic import grady_kipp_size
from sphfailure.dumps import LammpsDump
from sphfailure.fragments import (cumulative_mass_distribution, fragment_linear_size,
                                  fragment_table, mass_weighted_mean)
from sphfailure.plots import frame_title, plot_mass_distributions, scatter_frame

# SS304 (potentials/steinberg1996.sphmat): rho0, C0, G0; Weibull k, m
RHO0, C0, G0 = 7900.0, 4570.0, 77.0e9
WEIBULL_K, WEIBULL_M = 8.8e10, 2.63
ROD_LENGTH, ROD_WIDTH = 0.20, 0.05
MAJOR_FRACTION = 0.05    # a "major" fragment holds at least 5 % of the rod's mass


def grady_kipp(v0):
    """Most probable fragment length (m) at the rod's strain rate 2 v0 / L."""
    bulk = RHO0 * C0 ** 2
    c_l = np.sqrt((bulk + 4.0 * G0 / 3.0) / RHO0)
    return grady_kipp_size(0.4 * c_l, WEIBULL_K, WEIBULL_M, 2.0 * v0 / ROD_LENGTH)


def grady_kipp_mass(v0):
    """Mass (per unit depth) of a fragment of the Grady-Kipp size: a full-width
    piece of length L when L >= W, an L x L block otherwise (the inverse of
    fragment_linear_size)."""
    size = grady_kipp(v0)
    return RHO0 * size * min(size, ROD_WIDTH)


def _check_time(dump):
    """The figures are titled by simulated time: say so when a dump lacks it."""
    missing = [f.step for f in dump.frames if f.time is None]
    if missing:
        print(f"analyze.py: warning: {dump.path}: no simulated time in {len(missing)} frames "
              "(the input needs 'dump_modify ID time yes'): titled by step", file=sys.stderr)


def analyse_run(prefix, v0, figdir):
    final = LammpsDump(prefix + ".final.dump")
    _check_time(final)
    frame = final[len(final) - 1]
    frag = frame["fragment"].astype(np.int64)
    mass = frame["mass"]
    pos = np.column_stack([frame["x"], frame["y"], np.zeros_like(frame["x"])])
    vel = np.column_stack([frame["vx"], frame["vy"], np.zeros_like(frame["x"])])
    table = fragment_table(frag, mass, pos, vel, rho=frame["rho"], step=frame.step,
                           time=frame.time)
    name = os.path.basename(prefix)
    table.to_csv(prefix + ".fragments.csv")
    total = mass.sum()
    failed = mass[frag == 0]
    masses, cdf = cumulative_mass_distribution(table.mass, failed, total)
    major = table.mass >= MAJOR_FRACTION * total
    # 2-D masses are per unit depth: the reference area of a fragment is m / rho0.
    # Its linear size is sqrt(area), or the length of a full-width piece when it
    # is larger than a W x W square (fragment_linear_size).
    sizes = fragment_linear_size(table.mass / RHO0, dimension=2, width=ROD_WIDTH)
    # the earlier measure, for comparison: every piece taken as spanning the rod
    full_width = table.mass[major] / (RHO0 * ROD_WIDTH)
    if figdir is not None:    # (None: the numbers only)
        scatter_frame(frame, color="rho", output=os.path.join(figdir, f"{name}_density.png"),
                      title=frame_title(frame, f"{name}: mass density"))
        scatter_frame(frame, color="damage", vmin=0.0, vmax=1.0,
                      output=os.path.join(figdir, f"{name}_damage.png"),
                      title=frame_title(frame, f"{name}: damage D"))
        scatter_frame(frame, color="fragment", output=os.path.join(figdir, f"{name}_fragments.png"),
                      categorical=True,
                      title=frame_title(frame, f"{name}: fragments (failed nodes grey)"))
        if os.path.exists(prefix + ".dump"):
            snaps = LammpsDump(prefix + ".dump")
            _check_time(snaps)
            for k in range(len(snaps)):
                snap = snaps[k]
                scatter_frame(snap, color="strain", vmin=0.0,
                              output=os.path.join(figdir, f"{name}_strain_{k}.png"),
                              title=frame_title(snap, f"{name}: strain (eq. 2)"))
                scatter_frame(snap, color="damage", vmin=0.0, vmax=1.0,
                              output=os.path.join(figdir, f"{name}_damage_{k}.png"),
                              title=frame_title(snap, f"{name}: damage D"))
    result = {
        "run": name,
        "v0": v0,
        "fragments": int(len(table.mass)),
        "major_fragments": int(major.sum()),
        "mass_weighted_size_cm": (float(mass_weighted_mean(sizes, table.mass) * 100)
                                  if len(sizes) else None),
        "major_mean_size_cm": float(np.mean(sizes[major]) * 100) if major.any() else None,
        "full_width_mean_length_cm": float(np.mean(full_width) * 100) if major.any() else None,
        "grady_kipp_length_cm": float(grady_kipp(v0) * 100),
        "failed_mass_fraction": float(failed.sum() / total),
    }
    return result, (name, masses, cdf, total)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("prefixes", nargs="+", help="run prefixes (the in.tensile_rod 'out' variable)")
    ap.add_argument("--v0", type=float, default=10.0, help="end velocity of the runs (m/s)")
    ap.add_argument("--figures", default=None, help="folder for the PNGs (default: beside the runs)")
    args = ap.parse_args(argv)
    figdir = args.figures or os.path.dirname(args.prefixes[0]) or "."
    os.makedirs(figdir, exist_ok=True)
    results, curves = [], []
    for prefix in args.prefixes:
        res, curve = analyse_run(prefix, args.v0, figdir)
        results.append(res)
        curves.append(curve)
        print(json.dumps(res))
    gk = grady_kipp(args.v0)
    plot_mass_distributions(curves, os.path.join(figdir, "mass_distribution.png"),
                            marker=grady_kipp_mass(args.v0), normalise=True,
                            marker_label=f"Grady-Kipp L = {gk * 100:.1f} cm",
                            xlabel="fragment mass / rod mass",
                            title=f"Cumulative fragment mass, v0 = {args.v0:g} m/s")
    with open(os.path.join(figdir, "summary.json"), "w") as fh:
        json.dump(results, fh, indent=2)
    print(f"figures and tables in {os.path.abspath(figdir)}")
    return results


if __name__ == "__main__":
    sys.exit(0 if main() else 1)
