"""VISAR probe histories and fragments of an expanding-tube run (in.expanding_tube).

    python analyze.py out/tube [out/atplug ...] [--figures out] [--band 1.0e-3]

For each run prefix PREFIX (the ``out`` variable of in.expanding_tube) it reads

* PREFIX.surface.dump  the outer ring of tube nodes every dtprobe (0.25 us);
* PREFIX.history.txt   projectile/plug centre-of-mass velocities and the gap
                       between the projectile's front face and the plug;
* PREFIX.final.dump    the final state (damage, fragment IDs, masses);

and writes (into --figures, default: beside the run)

* NAME_probes.png      radial velocity at the probes 25, 20 and 15 mm from the
                       anvil against time after impact, with the measured values
                       of Vogler et al. (2003);
* NAME_probes.csv      the probe histories (sphfailure ProbeHistory.to_csv, plus
                       a column of time after impact);
* NAME_damage.png      the tube unrolled (angle x z), every steel node, coloured by
                       damage, and a slice y ~ 0 of all bodies;
* NAME_fragments.png   the tube unrolled, coloured by fragment (failed nodes grey);
* NAME_massdist.png    cumulative fragment-mass distribution against the recovered
                       fragments;
* NAME_fragments.csv   the fragment table of the final state;
* NAME_summary.json    the numbers printed.

Probe velocity: the mean radial velocity of the nodes of the outer ring whose
initial |z - z_probe| < band (default dx, i.e. the two layers of nodes nearest to the
probe: 2 x 56 nodes at dx = 1 mm), averaged over the whole circumference and
followed by atom ID (sphfailure.fragments.probe_histories, select="initial"),
as Owen (2005, Fig. 20b) averaged the surface nodes at each probe.

Time origin: t = 0 is the impact of the projectile on the plug, taken as the
time at which the distance between the projectile's front face and the plug's
top face (half a layer spacing beyond the outermost node centres, written by the
input to PREFIX.history.txt) closes; this is later than the nominal
25.4 mm / 1.92 km/s = 13.23 us because the projectile slows down in the bore.
"""

import argparse
import json
import os
import sys

import numpy as np

from sphfailure.dumps import LammpsDump
from sphfailure.fragments import (cumulative_mass_distribution, fragment_ids, fragment_table,
                                  probe_histories)
from sphfailure.plots import fragment_colors, plot_mass_distributions

PROBES_MM = (25.0, 20.0, 15.0)
# Vogler et al. (2003): measured radial velocity of the outer surface (m/s).
# ("window", t1, t2, v): about v between t1 and t2 us after impact;
# ("peak", t1, t2, v): the peak, reached between t1 and t2 (None: time not given).
# The 20 mm values ~119 and ~191 are taken to refer to the same windows as those
# of the 25 mm probe (2-4 and 4-6 us).
MEASURED = {
    25.0: [("window", 2.0, 4.0, 158.0), ("window", 4.0, 6.0, 198.0), ("peak", None, None, 204.0)],
    20.0: [("window", 2.0, 4.0, 119.0), ("window", 4.0, 6.0, 191.0), ("peak", 12.0, 14.0, 261.0)],
    15.0: [("window", 4.0, 6.0, 129.0), ("peak", 14.0, 16.0, 249.0)],
}
# recovered fragments (g) of the shot on 1045 steel (wall 3.014 mm, ~1.82 km/s):
# 58.20 g of the 58.65 g tube
RECOVERED_G = np.array([16.62, 16.05, 11.42, 8.41, 2.32, 1.25, 1.06, 0.45, 0.30, 0.21, 0.052,
                        0.027, 0.020, 0.0037])
RECOVERED_TUBE_G = 58.65
STEEL_TYPES = (1, 4)
DAMAGED_TYPE = 4


def read_history(prefix):
    names = None
    with open(prefix + ".history.txt") as fh:
        for line in fh:
            if line.startswith("#"):
                names = line[1:].split()
                break
    data = np.loadtxt(prefix + ".history.txt", comments="#", ndmin=2)
    return {n: data[:, k] for k, n in enumerate(names)}


def impact_time(prefix, hist):
    """Time (s) at which the projectile-plug gap closes (linear interpolation)."""
    if "gap_mm" in hist:
        t, g = hist["time_us"], hist["gap_mm"]
        if g[0] <= 0.0:
            return 0.0, "gap closed at the start"
        k = np.flatnonzero(g <= 0.0)
        if len(k):
            k = k[0]
            tc = t[k - 1] + (t[k] - t[k - 1]) * g[k - 1] / (g[k - 1] - g[k])
            return tc * 1e-6, "projectile front face reaches the plug face (from the run)"
    with open(prefix + ".info") as fh:
        return float(fh.read().split()[0]), "nominal (gap / v0)"


def window_mean(t, v, t1, t2):
    sel = (t >= t1) & (t <= t2) & np.isfinite(v)
    return float(np.mean(v[sel])) if sel.any() else float("nan")


def compare_probe(t, v, zmm):
    """Simulated values at the measured points; returns a dict for the summary."""
    after = (t >= 0.0) & np.isfinite(v)
    k = np.argmax(np.where(after, v, -np.inf))
    rows, diffs = [], []
    tmax = float(t[after].max()) if after.any() else float("nan")
    for kind, t1, t2, vm in MEASURED[zmm]:
        if kind == "peak" and t1 is None:
            continue
        covered = t2 <= tmax + 1e-9
        vs = window_mean(t, v, t1, t2) if covered else float("nan")
        rows.append({"what": kind, "t_us": [t1, t2], "measured": vm, "simulated_mean": vs,
                     "difference": vs - vm})
        if covered:
            diffs.append(vs - vm)
    peak_meas = [vm for kind, _, _, vm in MEASURED[zmm] if kind == "peak"][0]
    return {
        "probe_mm": zmm,
        "peak_simulated": float(v[k]) if after.any() else float("nan"),
        "peak_time_us": float(t[k]) if after.any() else float("nan"),
        "peak_measured": peak_meas,
        "peak_difference": (float(v[k]) - peak_meas) if after.any() else float("nan"),
        "points": rows,
        "mean_difference": float(np.mean(diffs)) if diffs else float("nan"),
        "mean_abs_difference": float(np.mean(np.abs(diffs))) if diffs else float("nan"),
        "n_points": len(diffs),
        "t_end_us": tmax,
    }


def figure(nrows=1, ncols=1, figsize=(8, 4.5)):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize)
    FigureCanvasAgg(fig)
    axes = fig.subplots(nrows, ncols, squeeze=False)
    return fig, axes


def plot_probes(name, t, hist, results, t0, output):
    fig, axes = figure(3, 1, figsize=(7.5, 9.0))
    for p, (zmm, res) in enumerate(zip(hist.z * 1e3, results)):
        ax = axes[p, 0]
        v = hist.vr[:, p]
        ax.plot(t, v, "-", color="C0", lw=1.5, label="SPH, mean of outer-ring nodes")
        first = True
        for kind, t1, t2, vm in MEASURED[round(zmm, 6)]:
            lab = "measured (Vogler et al. 2003)" if first else None
            if t1 is None:
                ax.axhline(vm, color="C3", ls=":", lw=1.2,
                           label=f"measured peak {vm:g} m/s (time not given)")
            else:
                ax.plot([t1, t2], [vm, vm], "-", color="C3", lw=4, alpha=0.8, label=lab,
                        solid_capstyle="butt")
                if kind == "peak":
                    ax.annotate(f"peak {vm:g}", ((t1 + t2) / 2, vm), textcoords="offset points",
                                xytext=(0, 5), ha="center", fontsize=8, color="C3")
                first = False
        ax.plot([res["peak_time_us"]], [res["peak_simulated"]], "v", color="C0", ms=6)
        ax.axvline(0.0, color="k", lw=0.8, ls="--")
        ax.set_ylabel("v_r (m/s)")
        atend = " (end of run)" if res["peak_time_us"] > res["t_end_us"] - 0.3 else ""
        ax.set_title(f"probe {zmm:g} mm from the anvil: SPH peak {res['peak_simulated']:.0f} m/s "
                     f"at {res['peak_time_us']:.1f} us{atend}, mean difference "
                     f"{res['mean_difference']:+.0f} m/s", fontsize=9)
        ax.grid(alpha=0.3)
        ax.set_xlim(max(-3.0, t.min()), t.max())
        ax.legend(fontsize=7, loc="lower right")
    axes[-1, 0].set_xlabel(f"time after impact (us); impact at t_run = {t0 * 1e6:.2f} us")
    fig.suptitle(f"{name}: outer-surface radial velocity", fontsize=10)
    fig.tight_layout()
    fig.savefig(output, dpi=130)


def unrolled(frame, mask):
    x, y, z = frame["x"][mask], frame["y"][mask], frame["z"][mask]
    return np.degrees(np.arctan2(y, x)), z * 1e3, np.hypot(x, y) * 1e3


def plot_damage(name, frame, output):
    steel = np.isin(frame["type"], STEEL_TYPES)
    th, zz, rr = unrolled(frame, steel)
    d = frame["damage"][steel]
    fig, axes = figure(1, 2, figsize=(12, 5.0))
    ax = axes[0, 0]
    order = np.argsort(rr)  # outer nodes drawn last
    sc = ax.scatter(th[order], zz[order], c=d[order], s=3, cmap="inferno_r", vmin=0, vmax=1,
                    linewidths=0)
    fig.colorbar(sc, ax=ax, label="damage D")
    ax.set_xlabel("angle (deg)")
    ax.set_ylabel("z (mm), anvil at 0")
    ax.set_title("steel nodes, unrolled (outer rings on top)", fontsize=9)
    ax = axes[0, 1]
    y = frame["y"]
    slab = np.abs(y) < 0.6e-3
    lex = slab & ~np.isin(frame["type"], STEEL_TYPES)
    st = slab & np.isin(frame["type"], STEEL_TYPES)
    ax.scatter(frame["x"][lex] * 1e3, frame["z"][lex] * 1e3, s=4, color="0.75", linewidths=0,
               label="Lexan")
    sc = ax.scatter(frame["x"][st] * 1e3, frame["z"][st] * 1e3, c=frame["damage"][st], s=6,
                    cmap="inferno_r", vmin=0, vmax=1, linewidths=0)
    fig.colorbar(sc, ax=ax, label="damage D (steel)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("z (mm)")
    ax.legend(fontsize=7, loc="upper right")
    ax.set_title("slice |y| < 0.6 mm", fontsize=9)
    t = frame.time * 1e6 if frame.time is not None else float("nan")
    fig.suptitle(f"{name}: damage at t_run = {t:.1f} us", fontsize=10)
    fig.tight_layout()
    fig.savefig(output, dpi=130)


def plot_fragments(name, frame, frag, output):
    steel = np.isin(frame["type"], STEEL_TYPES)
    th, zz, rr = unrolled(frame, steel)
    cols, nfrag = fragment_colors(frag[steel])
    fig, axes = figure(1, 1, figsize=(7.5, 5.5))
    ax = axes[0, 0]
    order = np.argsort(rr)
    ax.scatter(th[order], zz[order], c=cols[order], s=4, linewidths=0)
    ax.set_xlabel("angle (deg)")
    ax.set_ylabel("z (mm), anvil at 0")
    t = frame.time * 1e6 if frame.time is not None else float("nan")
    ax.set_title(f"{name}: {nfrag} steel fragments at t_run = {t:.1f} us "
                 f"(failed nodes grey), unrolled", fontsize=9)
    fig.tight_layout()
    fig.savefig(output, dpi=130)


def analyse_run(prefix, figdir, band):
    name = os.path.basename(prefix)
    hist_run = read_history(prefix)
    t0, t0_how = impact_time(prefix, hist_run)

    # --- probes
    surf = LammpsDump(prefix + ".surface.dump")
    first = surf[0]
    r0 = np.hypot(first["x"], first["y"])
    # the outer ring only: within a quarter spacing of the largest radius
    dr = 0.25 * band
    hist = probe_histories(surf, np.array(PROBES_MM) * 1e-3, dz=band, dr=dr,
                           r_out=float(r0.max()), types=STEEL_TYPES, select="initial")
    t = (hist.time - t0) * 1e6
    results = [compare_probe(t, hist.vr[:, p], zmm) for p, zmm in enumerate(PROBES_MM)]
    csv_text = hist.to_csv()
    lines = csv_text.splitlines()
    out = [lines[0] + ",t_after_impact_us", lines[1]]
    out += [f"{ln},{tk!r}" for ln, tk in zip(lines[2:], t)]
    with open(os.path.join(figdir, f"{name}_probes.csv"), "w") as fh:
        fh.write("\n".join(out) + "\n")
    plot_probes(name, t, hist, results, t0, os.path.join(figdir, f"{name}_probes.png"))

    # --- fragments of the final state
    final = LammpsDump(prefix + ".final.dump")
    frame = final[len(final) - 1]
    steel = np.isin(frame["type"], STEEL_TYPES)
    frag_run = frame["fragment"].astype(np.int64)
    pos = np.column_stack([frame["x"], frame["y"], frame["z"]])
    vel = np.column_stack([frame["vx"], frame["vy"], frame["vz"]])
    # offline cross-check of the in-run fragment IDs: the same links (r < h_i + h_j,
    # none across a crack: the run's cracks auto is visibility), but without the
    # fragment history of the run (its fragments only split), so it can find fewer
    frag_off = fragment_ids(pos[steel], frame["id"][steel], frame["h"][steel],
                            frame["damage"][steel], frame["type"][steel],
                            damaged_types=(DAMAGED_TYPE,), visibility=True,
                            volumes=frame["mass"][steel] / frame["rho"][steel])
    table = fragment_table(frag_run[steel], frame["mass"][steel], pos[steel], vel[steel],
                           rho=frame["rho"][steel], step=frame.step, time=frame.time)
    table.to_csv(os.path.join(figdir, f"{name}_fragments.csv"))
    off_masses = np.sort(np.bincount(np.unique(frag_off, return_inverse=True)[1],
                                     weights=frame["mass"][steel])[np.unique(frag_off) > 0])[::-1]
    total_g = float(frame["mass"][steel].sum() * 1e3)
    frag_g = table.mass * 1e3
    failed_g = table.failed_mass * 1e3
    node_g = float(frame["mass"][steel][0] * 1e3)
    scale = RECOVERED_TUBE_G / total_g

    plot_damage(name, frame, os.path.join(figdir, f"{name}_damage.png"))
    fullfrag = np.zeros(len(frame["id"]), dtype=np.int64)
    fullfrag[steel] = frag_run[steel]
    plot_fragments(name, frame, fullfrag, os.path.join(figdir, f"{name}_fragments.png"))
    m_sim, F_sim = cumulative_mass_distribution(frag_g, table.failed_masses * 1e3, total_g)
    m_exp, F_exp = cumulative_mass_distribution(RECOVERED_G, (), RECOVERED_G.sum())
    plot_mass_distributions([(f"SPH {name} (failed nodes = one-node fragments)", m_sim, F_sim,
                              total_g),
                             ("recovered (Vogler et al. 2003), 58.20 g", m_exp, F_exp,
                              RECOVERED_G.sum())],
                            os.path.join(figdir, f"{name}_massdist.png"), normalise=True,
                            marker=node_g, marker_label=f"one SPH node ({node_g * 1e3:.1f} mg)",
                            xlabel="fragment mass / total mass",
                            title=f"{name}: cumulative fragment mass")

    ncmp = max(len(RECOVERED_G), 10)
    summary = {
        "run": name,
        "t_impact_us": t0 * 1e6,
        "t_impact_from": t0_how,
        "t_end_us": float(hist.time[-1] * 1e6),
        "t_end_after_impact_us": float(t[-1]),
        "probe_nodes": [int(c) for c in hist.count[0]],
        "probes": results,
        "projectile_vz_at_impact": float(np.interp(t0 * 1e6, hist_run["time_us"],
                                                   hist_run["vz_proj"])),
        "tube_mass_g": total_g,
        "node_mass_g": node_g,
        "fragments": int(len(frag_g)),
        "fragments_offline_check": int(len(off_masses)),
        "fragment_masses_g": [float(m) for m in frag_g[:ncmp]],
        "fragment_masses_scaled_to_58.65g_tube": [float(m * scale) for m in frag_g[:ncmp]],
        "fragments_ge_1g": int(np.sum(frag_g >= 1.0)),
        "fragments_ge_0.1g": int(np.sum(frag_g >= 0.1)),
        "failed_nodes": int(table.n_failed),
        "failed_mass_g": failed_g,
        "largest_fraction": float(frag_g[0] / total_g) if len(frag_g) else 0.0,
        "recovered_g": RECOVERED_G.tolist(),
        "recovered_ge_1g": int(np.sum(RECOVERED_G >= 1.0)),
        "recovered_ge_0.1g": int(np.sum(RECOVERED_G >= 0.1)),
        "recovered_largest_fraction": float(RECOVERED_G[0] / RECOVERED_TUBE_G),
        "damaged_nodes_final": int(np.sum(frame["damage"][steel] > 0)),
        "rmax_tube_mm": float(np.hypot(frame["x"][steel], frame["y"][steel]).max() * 1e3),
    }
    with open(os.path.join(figdir, f"{name}_summary.json"), "w") as fh:
        json.dump(summary, fh, indent=2)
    return summary


def report(s):
    print(f"== {s['run']}: impact at t_run = {s['t_impact_us']:.2f} us ({s['t_impact_from']}), "
          f"projectile v_z then {s['projectile_vz_at_impact']:.0f} m/s; run to "
          f"{s['t_end_after_impact_us']:.1f} us after impact; probe nodes {s['probe_nodes']}")
    print(f"{'probe':>6} {'peak SPH':>9} {'at (us)':>8} {'peak exp':>9} {'mean diff':>10} "
          f"{'mean |diff|':>11}   points (window: SPH mean vs measured)")
    for r in s["probes"]:
        pts = "; ".join(f"{p['t_us'][0]:g}-{p['t_us'][1]:g} us: {p['simulated_mean']:.0f} vs "
                        f"{p['measured']:g}" for p in r["points"])
        print(f"{r['probe_mm']:>4g}mm {r['peak_simulated']:>9.0f} {r['peak_time_us']:>8.2f} "
              f"{r['peak_measured']:>9.0f} {r['mean_difference']:>+10.0f} "
              f"{r['mean_abs_difference']:>11.0f}   {pts}")
    print(f"fragments: {s['fragments']} (offline check {s['fragments_offline_check']}), "
          f">= 1 g: {s['fragments_ge_1g']} (recovered {s['recovered_ge_1g']}), >= 0.1 g: "
          f"{s['fragments_ge_0.1g']} (recovered {s['recovered_ge_0.1g']}); failed nodes "
          f"{s['failed_nodes']} = {s['failed_mass_g']:.2f} g of {s['tube_mass_g']:.2f} g; "
          f"one node = {s['node_mass_g'] * 1e3:.1f} mg")
    print("largest fragments (g):", " ".join(f"{m:.2f}" for m in s["fragment_masses_g"]))
    print("recovered (g):        ", " ".join(f"{m:g}" for m in s["recovered_g"]))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("prefixes", nargs="+", help="run prefixes (the 'out' variable of the input)")
    ap.add_argument("--figures", default=None, help="folder for PNGs and tables "
                                                    "(default: beside each run)")
    ap.add_argument("--band", type=float, default=1.0e-3,
                    help="half width in z of each probe's band of nodes (m); default dx = 1 mm")
    args = ap.parse_args(argv)
    out = []
    for prefix in args.prefixes:
        figdir = args.figures or os.path.dirname(prefix) or "."
        os.makedirs(figdir, exist_ok=True)
        s = analyse_run(prefix, figdir, args.band)
        report(s)
        out.append(s)
    return out


if __name__ == "__main__":
    sys.exit(0 if main() else 1)
