#!/usr/bin/env python3
"""OpenMP benchmark of SPH-FAILURE: pair sph/solid/omp (with fix sph/solid and
fix sph/damage threading their per-atom loops under package omp) on 1 and 2
threads, against 2 MPI ranks and 2 ranks x 2 threads, side by side in one run.

Cases (the inputs of bench_chain.py and bench_strength.py):
  * 2-D rod 400x100, v0 = 10 m/s: strength path (level 0) and the tensile
    rod's whole chain (level 3: tensile, flaws, damage, fragments);
  * 3-D block 20^3, v0 = 300 m/s, formulation crk and standard.

    .venv/bin/python bench/bench_omp.py [--reps N] [--out FILE]

Each configuration runs interleaved with the others (rep 1: A B C D, rep 2:
A B C D, ...); the table gives the median loop time, LAMMPS' CPU use, and the
speed-up over one thread.  Writes bench/results/omp-<date>.md.
"""

import argparse
import datetime as _dt
import os
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_hydro as bh    # noqa: E402  (runner, log parser, statistics)
import bench_strength as bs    # noqa: E402  (material file)

HERE = os.path.dirname(os.path.abspath(__file__))

CONFIGS = [
    ("1 rank x 1 thread", 1, 1),
    ("1 rank x 2 threads", 1, 2),
    ("2 ranks x 1 thread", 2, 1),
    ("2 ranks x 2 threads", 2, 2),
]


def cases():
    chain = os.path.join(HERE, "in.chain2d")
    block = os.path.join(HERE, "in.sphsolid3d")
    return [
        ("2-D rod 400x100, strength path", chain, dict(nx=400, nsteps=100, v0=10, level=0)),
        ("2-D rod 400x100, whole chain", chain, dict(nx=400, nsteps=100, v0=10, level=3)),
        ("3-D block 20^3, crk", block,
         dict(n=20, nsteps=40, v0=300, mat="steel_sg", formulation="crk")),
        ("3-D block 20^3, standard", block,
         dict(n=20, nsteps=40, v0=300, mat="steel_sg", formulation="standard")),
    ]


def run(infile, variables, nprocs, nthreads, workdir, timeout):
    """bench_hydro's runner with the OpenMP switches added to the lmp command."""
    saved = bh.LMP
    try:
        if nthreads > 1:
            wrapper = os.path.join(workdir, "lmp-omp")
            with open(wrapper, "w") as fh:
                fh.write(f"#!/bin/sh\nexec {saved} -sf omp -pk omp {nthreads} \"$@\"\n")
            os.chmod(wrapper, 0o755)
            bh.LMP = wrapper
        return bh.run_one(infile, variables, nprocs, workdir, timeout)
    finally:
        bh.LMP = saved


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--out", default=None)
    ap.add_argument("--timeout", type=int, default=600)
    args = ap.parse_args()
    date = _dt.date.today().isoformat()
    out = args.out or os.path.join(HERE, "results", f"omp-{date}.md")
    work = tempfile.mkdtemp(prefix="bench_omp_")
    with open(os.path.join(work, "bench.sphmat"), "w") as fh:
        fh.write(bs.MATERIALS)
    shutil.copy(os.path.join(bh.ROOT, "potentials", "steinberg1996.sphmat"), work)
    load0 = bh.loadavg()
    rows = []
    for title, infile, variables in cases():
        times = {c[0]: [] for c in CONFIGS}
        cpu = {c[0]: [] for c in CONFIGS}
        thermo = {}
        for _ in range(args.reps):
            for name, npr, nth in CONFIGS:
                r = run(infile, variables, npr, nth, work, args.timeout)
                if "loop" not in r:
                    raise SystemExit(f"{title}, {name}: {r.get('error', 'failed')}")
                times[name].append(r["loop"])
                cpu[name].append(r.get("cpu", float("nan")))
                thermo[name] = r.get("last", {})
        t1 = bh.med(times[CONFIGS[0][0]])
        for name, npr, nth in CONFIGS:
            t = bh.med(times[name])
            # the last thermo line of each configuration against the serial one
            ref, got = thermo[CONFIGS[0][0]], thermo[name]
            diff = max((abs(got[k] - ref[k]) / max(abs(ref[k]), 1e-300) for k in ref
                        if k in got and k != "Step" and ref[k] != 0.0), default=0.0)
            rows.append((title, name, t, min(times[name]), max(times[name]), bh.med(cpu[name]),
                         t1 / t, t1 / (npr * nth * t), diff))
    load1 = bh.loadavg()
    lines = [f"## OpenMP benchmark ({date}, {bh.lammps_version()}, {os.cpu_count()} cores, "
             f"reps={args.reps}, load {load0} -> {load1})", "",
             "loop s = LAMMPS loop time (median [min-max]); speed-up = t(1 rank x 1 thread) / t;"
             " efficiency = speed-up / (ranks x threads); thermo diff = largest relative "
             "difference of the last thermo line from the serial run (round-off).", "",
             "| case | configuration | loop s | CPU % | speed-up | efficiency | thermo diff |",
             "|---|---|---|---|---|---|---|"]
    for title, name, t, tmin, tmax, c, sp, eff, diff in rows:
        lines.append(f"| {title} | {name} | {t:.3f} [{tmin:.3f}-{tmax:.3f}] | {c:.0f} | "
                     f"{sp:.2f} | {eff:.2f} | {diff:.1e} |")
    text = "\n".join(lines) + "\n"
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out, "w") as fh:
        fh.write(text)
    print(text)
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
