#!/usr/bin/env python3
"""Failure-chain benchmark of SPH-FAILURE: the whole chain of the tensile rod
(pair sph/solid with Steinberg-Guinan strength, artificial stress, flaws,
damage with conversion and fragment separation) against LAMMPS pair
smd/ulsph and pair smd/tlsph (the MACHDYN style with a failure model), side
by side in one run, on the peers' 2-D steel rod and 3-D steel block.

Our rows add the parts of the chain one at a time, so that the cost of each
part is the difference of two rows measured in the same run:

    (a) strength   Mie-Grueneisen + Steinberg-Guinan (steel_304), nothing else
    (b) +tensile   + pair keyword tensile 0.3 4
    (c) +damage    + fix sph/flaws + fix sph/damage convert 1 2 strain
                   pseudoplastic growth count radius support (pair cracks auto = visibility)
    (d) chain      + compute sph/fragment/atom damaged_types 2 link 1.0 and
                   pair keyword separate frag 50: the tensile rod's chain

Same particles, same in-kernel neighbour count (our support is 2h, so
h = hfac dx / 2 with the peers' support hfac dx), same time step, steps, skin
and neigh_modify every for all rows; 1 and 2 MPI ranks; the rows of one case
and rank count run interleaved (rep 1: A B C ..., rep 2: A B C ...), median
of the repetitions. The runner, log parser and statistics are those of
bench_hydro.py.

    .venv/bin/python bench/bench_chain.py --quick    # about 1-2 minutes
    .venv/bin/python bench/bench_chain.py            # 3 reps, 10-15 minutes

Writes bench/results/chain-<date>.md (chain-<date>-quick.md for --quick) and
prints it. See bench/README.md for how to read the tables.
"""

import argparse
import datetime as _dt
import os
import re
import resource
import shutil
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
# MPICH's launcher beside the Python that runs this (the venv's), as bench_hydro
_mpiexec = os.path.join(os.path.dirname(os.path.abspath(sys.executable)), "mpiexec")
if "BENCH_MPIRUN" not in os.environ and os.path.exists(_mpiexec):
    os.environ["BENCH_MPIRUN"] = _mpiexec
sys.path.insert(0, HERE)
import bench_hydro as bh    # noqa: E402  (runner, log parser, statistics)

# row keys, in the order they run and are printed
ULSPH, TLSPH = "ulsph", "tlsph"
LEVELS = ["a", "b", "c", "d"]
LEVEL_NUM = {"a": 0, "b": 1, "c": 2, "d": 3}
LEVEL_LABEL = {
    "a": "(a) sph/solid strength (MG + Steinberg-Guinan)",
    "b": "(b) + tensile 0.3 4",
    "c": "(c) + flaws + damage (convert)",
    "d": "(d) + separate frag 50 = whole chain",
}
# project targets
TARGET_EXTRAS = 0.25                   # (d - a) / a
TARGET_ULSPH = {"2D": 0.35, "3D": 0.45}  # d / smd/ulsph
TARGET_TLSPH = 0.15                    # d / smd/tlsph


def cases(args):
    """[(bench, geom, N, steps, v0, [(key, label, infile, -var dict)])]."""
    in2d, in3d = os.path.join(HERE, "in.chain2d"), os.path.join(HERE, "in.chain3d")
    ul2d, ul3d = os.path.join(HERE, "in.ulsph2d"), os.path.join(HERE, "in.ulsph3d")
    tl2d, tl3d = os.path.join(HERE, "in.chain_tlsph2d"), os.path.join(HERE, "in.chain_tlsph3d")
    # (size, steps, v0); every timed run reaches step 50 at least (the fragment
    # refresh of row (d) runs every 50 steps), the step counts are multiples of 4
    # (thermo every nsteps/4)
    if args.quick:
        c2d = [(200, 100, 10.0), (200, 100, 300.0)]
        c3d = [(20, 100, 300.0)]
    else:
        c2d = [(200, 200, 10.0), (200, 200, 300.0), (400, 100, 300.0)]
        c3d = [(20, 100, 10.0), (20, 100, 300.0), (30, 52, 300.0)]
    out = []
    for nx, steps, v0 in c2d:
        v = dict(nx=nx, nsteps=steps, v0=v0)
        rows = [(ULSPH, "smd/ulsph (peer in.ulsph2d)", ul2d, dict(v)),
                (TLSPH, "smd/tlsph JC + pairwise-strain failure (peer in.tlsph2d, frac)",
                 tl2d, dict(v, model="frac"))]
        rows += [(k, LEVEL_LABEL[k], in2d, dict(v, level=LEVEL_NUM[k])) for k in LEVELS]
        out.append(("2D", f"{nx}x{nx // 4}", nx * (nx // 4), steps, v0, rows))
    for n, steps, v0 in c3d:
        v = dict(n=n, nsteps=steps, v0=v0)
        rows = [(ULSPH, "smd/ulsph (peer in.ulsph3d)", ul3d, dict(v)),
                (TLSPH, "smd/tlsph JC + pairwise-strain failure (in.chain_tlsph3d, frac)",
                 tl3d, dict(v, model="frac"))]
        rows += [(k, LEVEL_LABEL[k], in3d, dict(v, level=LEVEL_NUM[k])) for k in LEVELS]
        out.append(("3D", f"{n}^3", n ** 3, steps, v0, rows))
    if args.only:
        out = [c for c in out if c[0] == args.only]
    return out


# ---------------------------------------------------------------------------
# the extra state of a run: damage, fragments, the peers' neighbour counts

def parse_extra(text, key):
    e = {}
    m = re.findall(r"^BENCH_CHAIN level (\d+) damaged (\S+) failed (\S+) converted (\S+) "
                   r"fragments (\S+) dave (\S+) dmax (\S+) epspmax (\S+)", text, re.M)
    if m:
        lv, nd, nf, nc, fr, dave, dmax, ep = m[-1]
        e.update(damaged=float(nd), failed=float(nf), converted=float(nc),
                 fragments=float(fr), dave=float(dave), dmax=float(dmax), epsp=float(ep))
    m = re.findall(r"^BENCH_NN_START\s+(\S+)\s+min", text, re.M)
    if m:
        e["nn_start"] = float(m[-1])
    blocks = bh.parse_thermo(text)
    if blocks and len(blocks[-1]["Step"]):
        th = blocks[-1]
        if "c_nnave" in th:
            nn = [x for x in th["c_nnave"] if x > 0]
            if nn:
                # smd/ulsph counts from step 0; smd/tlsph prints 0 at step 0 of a
                # first run (in.chain_tlsph2d) and then its partners, which fall as
                # bonds break: the first count is the undamaged one, the last the
                # broken state
                e["nn_first"], e["nn_end"] = float(nn[0]), float(nn[-1])
        for c, k in (("c_dmgmax", "dmax"), ("c_eplmax", "epsp")):
            if c in th and len(th[c]):
                e[k] = float(th[c][-1])
    return e


def state_text(key, e):
    """What the failure models did in the timed run (median run)."""
    if key in LEVELS:
        s = f"epsp_max {e.get('epsp', float('nan')):.3g}"
        if key in ("c", "d"):
            s += (f"; D>0: {e.get('damaged', 0):.0f}, failed+converted: "
                  f"{e.get('converted', 0):.0f}, D_ave {e.get('dave', 0):.3f}")
        if key == "d":
            s += f"; fragments {e.get('fragments', 0):.0f}"
        return s
    if key == TLSPH:
        s = f"epsp_max {e.get('epsp', float('nan')):.3g}, damage_max {e.get('dmax', 0):.3g}"
        if "nn_first" in e:
            s += f"; partners {e['nn_first']:.1f} -> {e['nn_end']:.1f}"
            if e["nn_end"] < e["nn_first"] - 0.05:
                s += " (bonds broken)"
        return s
    return f"epsp_max {e.get('epsp', float('nan')):.3g}"


# ---------------------------------------------------------------------------
# machine load: /proc/stat busy time minus the CPU time of our own runs

def cpu_busy():
    try:
        f = open("/proc/stat").readline().split()[1:]
        v = [int(x) for x in f]
        # user nice system idle iowait irq softirq steal
        busy = v[0] + v[1] + v[2] + v[5] + v[6] + (v[7] if len(v) > 7 else 0)
        return busy / os.sysconf("SC_CLK_TCK")
    except (OSError, ValueError, IndexError):
        return float("nan")


def own_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def plugin_id():
    """The installed plugin that the runs load: path, modification time, hash
    (the machine is shared: a reinstall during the suite would mix builds)."""
    import glob
    import hashlib
    pats = [os.path.join(sys.prefix, "lib", "python*", "site-packages", "sphfailure",
                         "sphfailureplugin*.so"),
            os.path.join(bh.ROOT, ".venv", "lib", "python*", "site-packages", "sphfailure",
                         "sphfailureplugin*.so")]
    for pat in pats:
        for f in sorted(glob.glob(pat)):
            try:
                h = hashlib.sha256(open(f, "rb").read()).hexdigest()[:12]
                t = _dt.datetime.fromtimestamp(os.path.getmtime(f)).strftime("%Y-%m-%d %H:%M:%S")
                return f"{os.path.relpath(f, bh.ROOT)} ({t}, sha256 {h})"
            except OSError:
                pass
    return "?"


def plugin_mtime():
    """Modification time of the installed plugin (cheap; checked before every run)."""
    import glob
    for pat in (os.path.join(sys.prefix, "lib", "python*", "site-packages", "sphfailure",
                             "sphfailureplugin*.so"),
                os.path.join(bh.ROOT, ".venv", "lib", "python*", "site-packages", "sphfailure",
                             "sphfailureplugin*.so")):
        for f in sorted(glob.glob(pat)):
            try:
                return os.path.getmtime(f)
            except OSError:
                pass
    return None


def git_state():
    try:
        import subprocess
        rev = subprocess.run(["git", "-C", bh.ROOT, "rev-parse", "--short", "HEAD"],
                             capture_output=True, text=True, timeout=30).stdout.strip()
        dirty = subprocess.run(["git", "-C", bh.ROOT, "status", "--porcelain", "--", "src"],
                               capture_output=True, text=True, timeout=30).stdout.split("\n")
        dirty = [x[3:] for x in dirty if x.strip()]
        return rev + (f", uncommitted changes in {', '.join(dirty)}" if dirty else "")
    except Exception:
        return "?"


# ---------------------------------------------------------------------------
# tables

def f0(x):
    return bh.fmt(x, 0)


def ratio(a, b, k):
    return a[k] / b[k] if a and b and b.get(k) else float("nan")


def build_report(res, meta):
    nps = meta["nps"]
    L = []
    L.append(f"## SPH-FAILURE failure-chain benchmark ({meta['date']}, {meta['version']}, "
             f"{meta['cores']} cores, reps={meta['reps']}{', quick' if meta['quick'] else ''}, "
             f"ranks {','.join(map(str, nps))}, suite wall {meta['wall']:.0f} s)")
    L.append("")
    L.append(f"Plugin: {meta['plugin0']}"
             + ("" if meta["plugin1"] == meta["plugin0"] else
                f"; CHANGED during the suite, at the end: {meta['plugin1']}")
             + f". Source tree at the start: {meta['git']}.")
    if meta["rebuilt"]:
        L.append("")
        L.append(f"**The plugin was reinstalled during the suite**: {len(meta['rebuilt'])} runs "
                 f"ran with another build than the first (or the build changed during the run): "
                 f"{'; '.join(meta['rebuilt'][:3])}{' ...' if len(meta['rebuilt']) > 3 else ''} "
                 f"to {meta['rebuilt'][-1]}. Rows with these runs mix builds.")
    L.append("")
    L.append(f"Machine load: load average {meta['load0']} at the start, {meta['load1']} at the "
             f"end (1-min values seen before the cases: {meta['loadmin']}-{meta['loadmax']}); "
             f"other processes used on average {meta['other']:.2f} of the {meta['cores']} cores "
             f"during the suite (/proc/stat busy time minus the CPU time of this benchmark's "
             f"runs); LAMMPS '% CPU use' of the timed runs: {meta['cpumin']:.1f}-"
             f"{meta['cpumax']:.1f} % (column CPU %). {meta['shared']}")
    L.append("")
    L.append("All rows of a case: same particles, same in-kernel neighbour count nn (r < "
             "support, at the start: ours compute coord/atom in a run 0, smd/ulsph its count at "
             "step 0, smd/tlsph its partner count at the first thermo step in 2-D and compute "
             "coord/atom in a run 0 in 3-D), dt = 0.2 dx/c0, same steps, skin 0.5 dx, neigh_modify "
             "every 10 check yes. loop = LAMMPS loop time, median of the reps [min-max]. "
             "ns/p-step = loop / (N steps), wall; cpu ns = loop x CPU % / (N steps). "
             "Pair / Neigh / Comm / Modify % = LAMMPS timing breakdown of the median run. "
             "builds = neighbour-list builds in the timed run. eff = t(np1) / (2 t(np2)), wall "
             "(cpu time in brackets). vs ulsph / vs tlsph = this row's cpu time / the peer's, "
             "same case and ranks. State = what the failure models did by the end of the "
             "timed run.")
    L.append("")
    L.append("| case | row | N | steps | np | loop s (median [min-max]) | CPU % | ns/p-step | "
             "cpu ns/p-step | nn | Pair % | Neigh % | Comm % | Modify % | builds | eff | "
             "vs ulsph | vs tlsph | state | ok |")
    L.append("|" + "---|" * 20)
    for bench, geom, natoms, steps, v0, rows in meta["cases"]:
        case = f"{bench} {geom} v0={v0:g}"
        for key, label, _, _ in rows:
            for np_ in nps:
                s = res.get((case, key, np_))
                if not s:
                    L.append(f"| {case} | {label} | {natoms} | {steps} | {np_} | failed |"
                             + " - |" * 13 + " 0 |")
                    continue
                eff = "-"
                s1 = res.get((case, key, 1))
                if np_ == 2 and s1:
                    eff = (f"{s1['loop'] / (2 * s['loop']):.2f} "
                           f"({s1['cpuloop'] / (2 * s['cpuloop']):.2f})")
                u, t = res.get((case, ULSPH, np_)), res.get((case, TLSPH, np_))
                vu = bh.fmt(ratio(s, u, "cpuloop"), 2) if key != ULSPH else "-"
                vt = bh.fmt(ratio(s, t, "cpuloop"), 2) if key != TLSPH else "-"
                ex = s["extra"]
                nn = s["nn"] if key in LEVELS else ex.get("nn_start", ex.get("nn_first", s["nn"]))
                L.append(
                    f"| {case} | {label} | {natoms} | {steps} | {np_} | "
                    f"{s['loop']:.3f} [{s['lmin']:.3f}-{s['lmax']:.3f}] | {bh.fmt(s['cpu'], 1)} | "
                    f"{f0(s['nsps'])} | {f0(s['nsps_cpu'])} | {bh.fmt(nn, 1)} | "
                    f"{bh.fmt(s['Pair'], 1)} | {bh.fmt(s['Neigh'], 1)} | {bh.fmt(s['Comm'], 1)} | "
                    f"{bh.fmt(s['Modify'], 1)} | {s.get('builds', '-')} | {eff} | {vu} | {vt} | "
                    f"{state_text(key, s['extra'])} | {s['ok']}/{s['n']} |")
    L.append("")

    # --- per-part breakdown by subtraction
    L.append("### Per-part breakdown of our chain (cpu ns per particle-step)")
    L.append("")
    L.append("From the strength path (a): pair loop = Pair, fix integrate + constitutive update "
             "(EOS, Steinberg-Guinan, Jaumann rate, radial return, ghost forward communication of "
             "the state) = Modify, neighbour lists = Neigh, LAMMPS communication (positions, "
             "velocities) = Comm, each as cpu ns/p-step x its share of the loop (the reverse "
             "communication of the rates is inside Pair). The extras are differences of medians "
             "of rows run side by side: tensile = (b) - (a), damage = (c) - (b) (fix sph/damage "
             "in Modify, the crack visibility and its full neighbour list in Pair and Neigh), "
             "fragment refresh = (d) - (c) (compute sph/fragment/atom every 50 steps, invoked "
             "inside Pair); in brackets the change of Pair / Neigh / Modify. Differences of a "
             "few ns are within the noise. extras / (a) = ((d) - (a)) / (a); "
             f"target <= {TARGET_EXTRAS:.2f}.")
    L.append("")
    L.append("| case | np | (a) total | pair loop | fix + constitutive | neigh | comm | "
             "tensile (b-a) [Pair/Neigh/Modify] | damage (c-b) [Pair/Neigh/Modify] | "
             "fragment refresh (d-c) [Pair/Neigh/Modify] | (d) whole chain | comm in (d) | "
             "extras (d-a) | extras / (a) | <= 0.25 ? |")
    L.append("|" + "---|" * 15)

    def sec(s, k):
        return s["nsps_cpu"] * (s.get(k) or 0.0) / 100.0

    def delta(s2, s1):
        d = s2["nsps_cpu"] - s1["nsps_cpu"]
        parts = "/".join(f"{sec(s2, k) - sec(s1, k):+.0f}" for k in ("Pair", "Neigh", "Modify"))
        return f"{d:+.0f} [{parts}]"

    summary = []
    for bench, geom, natoms, steps, v0, rows in meta["cases"]:
        case = f"{bench} {geom} v0={v0:g}"
        for np_ in nps:
            a, b, c, d = (res.get((case, k, np_)) for k in LEVELS)
            if not (a and b and c and d):
                L.append(f"| {case} | {np_} | incomplete |" + " - |" * 12)
                continue
            ext = (d["nsps_cpu"] - a["nsps_cpu"]) / a["nsps_cpu"]
            L.append(f"| {case} | {np_} | {f0(a['nsps_cpu'])} | {f0(sec(a, 'Pair'))} | "
                     f"{f0(sec(a, 'Modify'))} | {f0(sec(a, 'Neigh'))} | {f0(sec(a, 'Comm'))} | "
                     f"{delta(b, a)} | {delta(c, b)} | {delta(d, c)} | {f0(d['nsps_cpu'])} | "
                     f"{f0(sec(d, 'Comm'))} | {d['nsps_cpu'] - a['nsps_cpu']:+.0f} | "
                     f"{ext:.2f} | {'yes' if ext <= TARGET_EXTRAS else 'NO'} |")
            summary.append((case, bench, np_, a, b, c, d, ext))
    L.append("")

    # --- ratios against the peers
    L.append("### Whole chain (d) against the peers")
    L.append("")
    L.append("ratio = (d) / peer from the medians of the CPU time (robust to other load on "
             "1 rank) and of the best (min) wall times; 'yes' when both meet the target, "
             "'yes (cpu)' / 'yes (best)' when one does. Targets: (d) / smd/ulsph <= "
             f"{TARGET_ULSPH['2D']} in 2-D, <= {TARGET_ULSPH['3D']} in 3-D; (d) / smd/tlsph <= "
             f"{TARGET_TLSPH}. (a) / ulsph: the strength path alone.")
    L.append("")
    L.append("| case | np | (d) cpu ns | smd/ulsph cpu ns | smd/tlsph cpu ns | (a) / ulsph | "
             "(d) / ulsph cpu; best | target | met? | (d) / tlsph cpu; best | target | met? |")
    L.append("|" + "---|" * 12)
    for bench, geom, natoms, steps, v0, rows in meta["cases"]:
        case = f"{bench} {geom} v0={v0:g}"
        for np_ in nps:
            a, d = res.get((case, "a", np_)), res.get((case, "d", np_))
            u, t = res.get((case, ULSPH, np_)), res.get((case, TLSPH, np_))
            if not d:
                continue
            cells = [case, str(np_), f0(d["nsps_cpu"]), f0(u["nsps_cpu"]) if u else "-",
                     f0(t["nsps_cpu"]) if t else "-",
                     bh.fmt(ratio(a, u, "cpuloop"), 2) if a else "-"]
            for peer, tgt in ((u, TARGET_ULSPH[bench]), (t, TARGET_TLSPH)):
                if peer:
                    rc, rb = ratio(d, peer, "cpuloop"), ratio(d, peer, "lmin")
                    cells += [f"{rc:.2f}; {rb:.2f}", f"<= {tgt}", bh.verdict(rc, rb, tgt)]
                else:
                    cells += ["-", f"<= {tgt}", "-"]
            L.append("| " + " | ".join(cells) + " |")
    L.append("")

    # --- 2-rank efficiency
    if 1 in nps and 2 in nps:
        L.append("### 2-rank efficiency, eff = t(np1) / (2 t(np2)): wall (cpu time)")
        L.append("")
        keys = [ULSPH, TLSPH] + LEVELS
        L.append("| case | " + " | ".join(["smd/ulsph", "smd/tlsph", "(a)", "(b)", "(c)", "(d)"])
                 + " |")
        L.append("|" + "---|" * 7)
        for bench, geom, natoms, steps, v0, rows in meta["cases"]:
            case = f"{bench} {geom} v0={v0:g}"
            cells = []
            for k in keys:
                s1, s2 = res.get((case, k, 1)), res.get((case, k, 2))
                cells.append(f"{s1['loop'] / (2 * s2['loop']):.2f} "
                             f"({s1['cpuloop'] / (2 * s2['cpuloop']):.2f})" if s1 and s2 else "-")
            L.append(f"| {case} | " + " | ".join(cells) + " |")
        L.append("")

    # --- sanity
    L.append("### Physics sanity (median run of each row; first -> last thermo line)")
    L.append("")
    L.append("Every run: exit status, complete run, no lost atoms, finite energies, KE within "
             "(0, 10 KE0), no dangerous builds; ours also |E_end - E_0| / E_0 < 1e-3 "
             "(etotal = kinetic + internal energy).")
    L.append("")
    for bench, geom, natoms, steps, v0, rows in meta["cases"]:
        case = f"{bench} {geom} v0={v0:g}"
        for key, label, _, _ in rows:
            for np_ in nps:
                s = res.get((case, key, np_))
                if not s:
                    continue
                r = s["mid"]
                f, l = r.get("first", {}), r.get("last", {})
                ks = [k for k in ("Atoms", "KinEng", "TotEng", "c_vmax", "c_rhomin", "c_dmax",
                                  "c_dmgmax", "c_eplmax", "c_epmax", "v_xmax") if k in l]
                parts = ", ".join(f"{k}={f.get(k):.6g}->{l.get(k):.6g}" for k in ks)
                extra = f", energy drift {r['edrift']:.1e}" if "edrift" in r else ""
                probs = sorted({p for rr in s["all"] for p in rr["problems"]})
                L.append(f"- {case} {label} np{np_}: {parts}{extra}"
                         + (f"; PROBLEMS: {'; '.join(probs)}" if probs else ""))
    # the same problem on every rank count (the flaws go by atom ID; the inputs
    # number the atoms in spatial order)
    same = []
    for bench, geom, natoms, steps, v0, rows in meta["cases"]:
        case = f"{bench} {geom} v0={v0:g}"
        for k in ("c", "d"):
            got = {np_: (res[(case, k, np_)]["extra"].get("damaged"),
                         res[(case, k, np_)]["extra"].get("converted"))
                   for np_ in nps if (case, k, np_) in res}
            if len(set(got.values())) > 1:
                same.append(f"{case} ({k}): damaged / converted atoms differ between rank "
                            f"counts: {got}")
    if same:
        L.append("")
        L.append("Rank dependence:")
        L += [f"- {x}" for x in same]
    elif len(nps) > 1:
        L.append("")
        L.append("Rows (c) and (d): the same numbers of damaged and converted atoms on every "
                 "rank count (same problem on 1 and 2 ranks).")
    if meta["warnings"]:
        L.append("")
        L.append("Warnings seen:")
        for w, who in sorted(meta["warnings"].items()):
            L.append(f"- {w} ({', '.join(sorted(who))})")
    if meta["notes"]:
        L.append("")
        L.append("Notes:")
        for n in meta["notes"]:
            L.append(f"- {n}")
    if meta["failures"]:
        L.append("")
        L.append("Failed runs:")
        for f in meta["failures"]:
            L.append(f"- {f}")
    L.append("")
    return "\n".join(L), summary


# ---------------------------------------------------------------------------

def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="small cases, 1 rep")
    ap.add_argument("--reps", type=int, default=None, help="repetitions (default 3, quick 1)")
    ap.add_argument("--np", default="1,2", help="MPI rank counts (default 1,2)")
    ap.add_argument("--only", default=None, help="run only the 2D or the 3D cases")
    ap.add_argument("--out", default=None,
                    help="result file (default bench/results/chain-DATE[-quick].md)")
    ap.add_argument("--keep", default=None, help="keep the run folders (logs) under this folder")
    ap.add_argument("--timeout", type=int, default=600, help="per-run timeout, s")
    args = ap.parse_args()
    reps = args.reps or (1 if args.quick else 3)
    nps = [int(x) for x in args.np.split(",")]
    todo = cases(args)
    top = args.keep or tempfile.mkdtemp(prefix="bench_chain_")
    os.makedirs(top, exist_ok=True)

    plugin0, git0, pm0 = plugin_id(), git_state(), plugin_mtime()
    rebuilt = []    # runs during or after a reinstall of the plugin
    load0, t0, busy0, own0 = bh.loadavg(), time.time(), cpu_busy(), own_cpu()
    loads = []
    version = bh.lammps_version()
    res, warnings, failures, notes, cpus = {}, {}, [], [], []
    for bench, geom, natoms, steps, v0, rows in todo:
        case = f"{bench} {geom} v0={v0:g}"
        for np_ in nps:
            loads.append(float(bh.loadavg()) if bh.loadavg() != "?" else float("nan"))
            runs = {key: [] for key, *_ in rows}
            for rep in range(reps):
                for key, label, infile, variables in rows:
                    wd = os.path.join(top, f"{bench}_{geom.replace('^', '')}_v{v0:g}_{key}"
                                           f"_np{np_}_r{rep}")
                    os.makedirs(wd, exist_ok=True)
                    pm = plugin_mtime()
                    r = bh.run_one(infile, variables, np_, wd, args.timeout)
                    if pm != plugin_mtime() or pm != pm0:
                        rebuilt.append(f"{case} {key} np{np_} rep{rep} "
                                       f"(at {time.strftime('%H:%M:%S')})")
                    if r["rc"] != 0 and key in LEVELS and not r.get("complete"):
                        # the plugin may be reinstalled while we run: one retry
                        time.sleep(10)
                        r = bh.run_one(infile, variables, np_, wd, args.timeout)
                    log = os.path.join(wd, "log.lammps")
                    text = open(log).read() if os.path.exists(log) else ""
                    r["extra"] = parse_extra(text, key)
                    r["want_steps"] = steps
                    r["problems"] = bh.sanity(r, bh.OURS if key in LEVELS else bh.ULSPH, natoms)
                    if "cpu" in r:
                        cpus.append(r["cpu"])
                    for w in r["warnings"]:
                        warnings.setdefault(w, set()).add(f"{case} {key}")
                    if r["problems"]:
                        failures.append(f"{case} {label} np{np_} rep{rep}: "
                                        f"{'; '.join(r['problems'])} {r.get('error', '')}".strip())
                    for n in r.get("notes", []):
                        notes.append(f"{case} {label} np{np_} rep{rep}: {n}")
                    runs[key].append(r)
                    print(f"  {case:18s} {key:5s} np{np_} rep{rep}: loop "
                          f"{r.get('loop', float('nan')):8.3f} s cpu {r.get('cpu', 0):5.1f}% "
                          f"{r.get('loop', float('nan')) / (natoms * steps) * 1e9:7.0f} ns/p-step "
                          f"{'ok' if not r['problems'] else 'PROBLEM: ' + '; '.join(r['problems'])}",
                          flush=True)
                    if not args.keep:
                        shutil.rmtree(wd, ignore_errors=True)
            for key, rl in runs.items():
                s = bh.summarize(rl, natoms, steps)
                if s:
                    s["all"] = rl
                    s["extra"] = s["mid"]["extra"]
                    res[(case, key, np_)] = s

    wall = time.time() - t0
    other = ((cpu_busy() - busy0) - (own_cpu() - own0)) / wall if wall > 0 else float("nan")
    loads = [x for x in loads if x == x]
    cpumin = min(cpus) if cpus else float("nan")
    shared = ("The machine was shared with other work during the run: wall times, the eff "
              "column and single rows can be skewed by it; compare the cpu columns and the "
              "best-time ratios." if (other > 0.1 or cpumin < 90.0) else
              "The machine was quiet during the run.")
    meta = {
        "date": _dt.datetime.now().strftime("%Y-%m-%d %H:%M:%S"), "version": version,
        "cores": os.cpu_count(), "reps": reps, "quick": args.quick, "wall": wall,
        "load0": load0, "load1": bh.loadavg(),
        "loadmin": f"{min(loads):.2f}" if loads else "?",
        "loadmax": f"{max(loads):.2f}" if loads else "?",
        "other": other, "cpumin": cpumin, "cpumax": max(cpus) if cpus else float("nan"),
        "shared": shared, "cases": todo, "nps": nps,
        "plugin0": plugin0, "plugin1": plugin_id(), "git": git0, "rebuilt": rebuilt,
        "warnings": warnings, "failures": failures, "notes": notes,
    }
    report, _ = build_report(res, meta)
    print()
    print(report)
    out = args.out or os.path.join(HERE, "results", f"chain-{_dt.date.today().isoformat()}"
                                                    f"{'-quick' if args.quick else ''}.md")
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    with open(out, "w") as fh:
        fh.write(report)
    print(f"wrote {out}")
    if not args.keep:
        shutil.rmtree(top, ignore_errors=True)
    return 1 if failures and not res else 0


if __name__ == "__main__":
    sys.exit(main())
