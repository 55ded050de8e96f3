"""Command line of the SPH-FAILURE post-processing tools: ``python -m sphfailure``.

Subcommands (``python -m sphfailure SUBCOMMAND --help`` for the options)::

    fragments DUMP  [--frame -1] [--output table.csv|table.h5]   fragment table of one frame
    massdist  DUMP... --output fig.png                           cumulative mass distributions
    plot      DUMP --color COLUMN --output fig.png               2-D scatter of one frame
    catalog   DUMP... --output cat.h5                            HDF5 fragment catalogue
    h5md      DUMP... --output traj.h5md                         dump -> H5MD
    probes    DUMP... --z Z [Z ...] [--output probes.csv]        tube surface velocities

Exit status: 0 on success, 1 for a user error (missing or malformed dump,
absent column, bad value; one ``sphfailure: error: ...`` line on stderr, no
traceback), 2 for a command-line usage error, 130 when interrupted.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
import warnings

import numpy as np

from .dumps import DumpError, LammpsDump
from .fragments import DEFAULT_ETA_MAX, DEFAULT_THRESHOLD

PROG = "sphfailure"


class UserError(Exception):
    """An error caused by the input, reported without a traceback."""


# --------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------

class _Progress:
    def __init__(self, quiet, label="frame"):
        self.quiet = quiet
        self.label = label
        self.t0 = time.monotonic()

    def __call__(self, k, n, step=None):
        if self.quiet:
            return
        el = time.monotonic() - self.t0
        s = f" (step {step})" if step is not None else ""
        print(f"{PROG}: {self.label} {k + 1}/{n}{s} done, {el:.1f} s", file=sys.stderr,
              flush=True)

    def note(self, msg):
        if not self.quiet:
            print(f"{PROG}: {msg}", file=sys.stderr, flush=True)


def _check_output(path):
    d = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(d):
        raise UserError(f"cannot write {path}: directory {d} does not exist")


def _open(args, paths=None):
    paths = paths if paths is not None else args.dump
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        dump = LammpsDump(paths, dt=args.dt, allow_truncated=args.allow_truncated)
    for w in caught:
        print(f"{PROG}: warning: {w.message}", file=sys.stderr)
    return dump


def _note_time(prog, dump, what):
    """Warn on standard error when frames of the dump have no simulated time."""
    if dump.dt is not None:
        return False
    missing = sum(1 for f in dump.frames if f.time is None)
    if missing:
        print(f"{PROG}: warning: {dump.path}: {missing} of {len(dump)} frames have no "
              "simulated time (no 'dump_modify ID time yes' in the input; or give --dt): "
              f"{what}", file=sys.stderr)
    return bool(missing)


def _frame_index(dump, args):
    if getattr(args, "step", None) is not None:
        return dump.index_of_step(args.step)
    try:
        return dump._norm(args.frame)
    except IndexError as exc:
        raise UserError(str(exc)) from None


def _col(v):
    """'none' -> None for optional column arguments."""
    return None if v is None or v.lower() == "none" else v


def _fragment_kwargs(args):
    return dict(damage=_col(args.damage), h=_col(args.h), rho=_col(args.rho),
                mass=_col(args.mass), vol=_col(args.vol), threshold=args.threshold,
                damaged_types=tuple(args.damaged_types or ()), link=args.link,
                eta_max=args.eta_max, length=args.length, default_mass=args.default_mass)


def _note_damage(prog, table, args):
    if args.damage == "auto" and not table.params.get("damage") and not args.damaged_types:
        prog.note("warning: no damage column found (use --damage COL) and no --damaged-types: "
                  "every node counts as undamaged")


def _is_hdf5(path):
    try:
        with open(path, "rb") as fh:
            return fh.read(8) == b"\x89HDF\r\n\x1a\n"
    except OSError:
        return False


# --------------------------------------------------------------------------
# argument parser
# --------------------------------------------------------------------------

def _common(p, multi):
    if multi:
        p.add_argument("dump", nargs="+", metavar="DUMP",
                       help="LAMMPS text dump(s) (dump custom/atom; several files are read "
                            "as one sequence of frames, e.g. dump.*.txt)")
    else:
        p.add_argument("dump", metavar="DUMP", help="LAMMPS text dump (dump custom/atom)")
    g = p.add_argument_group("reading")
    g.add_argument("--dt", type=float, default=None,
                   help="timestep size, for time = step*dt when the dump has no ITEM: TIME")
    g.add_argument("--allow-truncated", action="store_true",
                   help="skip an incomplete last frame (a dump still being written) "
                        "instead of failing")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress output")


def _frame_opts(p):
    g = p.add_mutually_exclusive_group()
    g.add_argument("--frame", type=int, default=-1,
                   help="frame index, negative from the end (default -1: the last frame)")
    g.add_argument("--step", type=int, default=None, help="select the frame by timestep")


def _fragment_opts(p):
    g = p.add_argument_group("fragment identification (friends-of-friends over undamaged "
                             "nodes)")
    g.add_argument("--threshold", type=float, default=DEFAULT_THRESHOLD,
                   help=f"nodes with damage >= THRESHOLD are failed (default "
                        f"{DEFAULT_THRESHOLD:g})")
    g.add_argument("--link", type=float, default=1.0,
                   help="link factor: nodes i, j linked when r < LINK*ETA_MAX*(h_i+h_j)/2 "
                        "(default 1)")
    g.add_argument("--eta-max", type=float, default=DEFAULT_ETA_MAX,
                   help=f"kernel support in units of h (default {DEFAULT_ETA_MAX:g})")
    g.add_argument("--length", type=float, default=None,
                   help="fixed link length instead (r < LENGTH); then no h column is needed")
    g.add_argument("--damaged-types", type=int, nargs="+", metavar="TYPE",
                   help="atom types that are always failed (damaged-material species)")
    g.add_argument("--damage", default="auto", metavar="COL",
                   help="damage column (default auto: 'damage' if present; 'none': no damage)")
    g.add_argument("--h", default="auto", metavar="COL",
                   help="smoothing length column (default auto: 'h')")
    g.add_argument("--rho", default="auto", metavar="COL",
                   help="density column, for volumes m/rho (default auto: 'rho'; 'none')")
    g.add_argument("--mass", default="auto", metavar="COL",
                   help="per-node mass column (default auto: 'mass')")
    g.add_argument("--vol", default=None, metavar="COL",
                   help="per-node volume column (overrides m/rho)")
    g.add_argument("--default-mass", type=float, default=None,
                   help="mass of every node when the dump has no mass column")


def build_parser():
    parser = argparse.ArgumentParser(
        prog=PROG, description="SPH-FAILURE post-processing: fragments, mass distributions, "
                               "plots, HDF5 catalogues, H5MD conversion and probe velocities "
                               "from LAMMPS dumps.",
        epilog=f"'{PROG} SUBCOMMAND --help' describes each subcommand.")
    from . import __version__
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="SUBCOMMAND")
    sub.required = True

    p = sub.add_parser("fragments", help="fragment table of one frame",
                       description="Identify the fragments of one frame and print (or write) "
                                   "their table: id (smallest atom id), mass, count, centre of "
                                   "mass, its velocity, volume, density, principal extents; "
                                   "sorted by mass.")
    _common(p, multi=False)
    _frame_opts(p)
    _fragment_opts(p)
    p.add_argument("-o", "--output", help="write the table: .csv (text) or .h5/.hdf5 "
                                          "(fragment catalogue layout)")
    p.add_argument("--ids-output", metavar="FILE",
                   help="also write 'id fragment' per node (text, two columns)")
    p.add_argument("--max-rows", type=int, default=20, help="rows printed (default 20)")
    p.set_defaults(func=cmd_fragments)

    p = sub.add_parser("massdist", help="cumulative fragment mass distributions (PNG)",
                       description="Plot the cumulative fragment mass distribution (mass in "
                                   "fragments of mass <= m over the total; failed nodes count "
                                   "as individual fragments) of one frame of each run. A run "
                                   "is a dump, or a fragment catalogue (.h5) written by "
                                   f"'{PROG} catalog'.")
    p.add_argument("dump", nargs="+", metavar="RUN", help="dump or catalogue, one per run")
    g = p.add_argument_group("reading")
    g.add_argument("--dt", type=float, default=None,
                   help="timestep size, for time = step*dt when the dump has no ITEM: TIME")
    g.add_argument("--allow-truncated", action="store_true",
                   help="skip an incomplete last frame instead of failing")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress output")
    _frame_opts(p)
    _fragment_opts(p)
    p.add_argument("-o", "--output", required=True, help="figure file (.png, .pdf, .svg)")
    p.add_argument("--labels", nargs="+", help="legend labels (default: file names)")
    p.add_argument("--normalise", "--normalize", action="store_true",
                   help="divide fragment masses by the total mass of each run")
    p.add_argument("--total-mass", type=float, default=None,
                   help="normalise the cumulative fraction by this mass (e.g. the initial "
                        "mass) instead of the sum of all node masses")
    mk = p.add_argument_group("marker (vertical line)")
    mk.add_argument("--marker-mass", type=float, help="mark this fragment mass")
    mk.add_argument("--gk-size", type=float,
                    help="Grady-Kipp size L, marked at mass GK_FACTOR * L**GK_POWER")
    mk.add_argument("--gk-params", type=float, nargs=4, metavar=("C_G", "K", "M", "RATE"),
                    help="compute the Grady-Kipp size from crack speed, Weibull k and m, "
                         "strain rate")
    mk.add_argument("--gk-factor", type=float, help="mass per size**power, e.g. rho*w*t")
    mk.add_argument("--gk-power", type=float, default=1.0, help="default 1")
    mk.add_argument("--marker-label", default=None)
    p.add_argument("--csv", metavar="FILE", help="also write the distributions as CSV "
                                                 "(run, mass, fraction)")
    p.add_argument("--title", default=None)
    p.add_argument("--linear", action="store_true", help="linear mass axis (default log)")
    p.set_defaults(func=cmd_massdist)

    p = sub.add_parser("plot", help="2-D scatter of a frame coloured by a column (PNG)",
                       description="Scatter plot of the nodes of one frame coloured by a dump "
                                   "column (density, damage, strain, ...) or by fragment "
                                   "('--color fragment' identifies the fragments, drawn with a "
                                   "categorical colormap, failed nodes grey).")
    _common(p, multi=False)
    _frame_opts(p)
    p.add_argument("--color", "--colour", default="rho", metavar="COLUMN",
                   help="colour column, or 'fragment' (default rho)")
    p.add_argument("-o", "--output", required=True, help="figure file (.png, .pdf, .svg)")
    p.add_argument("--x", default="x", help="horizontal axis column (default x)")
    p.add_argument("--y", default="y", help="vertical axis column (default y)")
    p.add_argument("--cmap", default=None, help="matplotlib colormap")
    p.add_argument("--categorical", action="store_true",
                   help="categorical colours for an integer column (fragment ids)")
    p.add_argument("--vmin", type=float)
    p.add_argument("--vmax", type=float)
    p.add_argument("--size", type=float, help="marker size (points^2)")
    p.add_argument("--title", default=None)
    _fragment_opts(p)
    p.set_defaults(func=cmd_plot)

    p = sub.add_parser("catalog", help="HDF5 fragment catalogue of a dump",
                       description="Analyse the fragments of the frames of a dump and write "
                                   "them to an HDF5 catalogue (/fragments/step_<N>/...), with "
                                   "the per-atom fields of chosen frames "
                                   "(/snapshots/step_<N>/<column>).")
    _common(p, multi=True)
    p.add_argument("-o", "--output", required=True, help="HDF5 file")
    p.add_argument("--frames", type=int, nargs="+", help="frame indices (default all)")
    p.add_argument("--every", type=int, default=1, help="analyse every N-th frame")
    p.add_argument("--snapshot-frames", type=int, nargs="+", default=[],
                   help="frame indices whose per-atom columns are stored (e.g. -1)")
    p.add_argument("--snapshot-columns", nargs="+", help="columns stored (default all)")
    _fragment_opts(p)
    p.set_defaults(func=cmd_catalog)

    p = sub.add_parser("h5md", help="convert a dump to H5MD",
                       description="Convert a dump to H5MD 1.1: positions and velocities "
                                   "(float64, the dimension of the run), box with its "
                                   "boundary, species (atom types), ids, and chosen columns "
                                   "as observables, in the units of the dump. The dump needs "
                                   "its simulated time (dump_modify ID time yes) or --dt.")
    _common(p, multi=True)
    p.add_argument("-o", "--output", required=True, help="H5MD file")
    p.add_argument("--columns", nargs="+", default=None,
                   help="extra per-atom columns written as observables ('all' for every "
                        "column)")
    p.add_argument("--units", default="auto",
                   choices=("auto", "none", "si", "metal", "real", "cgs"),
                   help="LAMMPS units of the dump, written as H5MD unit attributes. "
                        "auto: ITEM: UNITS of the dump, else si (the SPH-FAILURE "
                        "convention). none: raw numbers, no unit attributes")
    p.add_argument("--dimension", default="auto", choices=("auto", "2", "3"),
                   help="spatial dimension (auto: 2 when the dump has no z column)")
    p.add_argument("--mdanalysis", action="store_true",
                   help="for MDAnalysis's H5MD reader: a 3-D box and Angstrom, ps, "
                        "Angstrom/ps (MDAnalysis knows no metre)")
    p.add_argument("--frames", type=int, nargs="+", help="frame indices (default all)")
    p.set_defaults(func=cmd_h5md)

    p = sub.add_parser("probes", help="expanding-tube probe velocities (VISAR-like)",
                       description="Mean radial velocity of the nodes on the outer surface of "
                                   "a tube (axis along z) in bands |z - Z| < DZ, r > R_OUT - DR, "
                                   "for every frame.")
    _common(p, multi=True)
    p.add_argument("--z", type=float, nargs="+", required=True,
                   help="probe positions along the axis (dump coordinates)")
    p.add_argument("--dz", type=float, help="band half-width (default: ETA_MAX * mean h)")
    p.add_argument("--dr", type=float, help="surface depth (default: ETA_MAX * mean h)")
    p.add_argument("--r-out", type=float,
                   help="outer radius (default: largest r in the band, first frame for "
                        "--select initial)")
    p.add_argument("--axis", type=float, nargs=2, default=(0.0, 0.0), metavar=("X0", "Y0"),
                   help="axis position (default 0 0)")
    p.add_argument("--types", type=int, nargs="+", help="only nodes of these types (the tube)")
    p.add_argument("--select", choices=("initial", "current"), default="initial",
                   help="initial: nodes chosen in the first frame and followed by id "
                        "(default); current: re-selected every frame")
    p.add_argument("--eta-max", type=float, default=DEFAULT_ETA_MAX)
    p.add_argument("-o", "--output", help="CSV file (default: print to stdout)")
    p.set_defaults(func=cmd_probes)
    return parser


# --------------------------------------------------------------------------
# subcommands
# --------------------------------------------------------------------------

def cmd_fragments(args):
    from .catalog import CatalogWriter
    from .fragments import analyse_frame

    for out in (args.output, args.ids_output):
        if out:
            _check_output(out)
    if args.output and not args.output.lower().endswith((".csv", ".h5", ".hdf5", ".txt")):
        raise UserError(f"--output {args.output}: use a .csv or .h5 file name")
    prog = _Progress(args.quiet)
    dump = _open(args)
    i = _frame_index(dump, args)
    step, frame = dump.read(i)
    ids, table = analyse_frame(frame, **_fragment_kwargs(args))
    _note_damage(prog, table, args)
    prog.note(f"frame {i} (step {step}) of {dump.path}: {len(table)} fragments, "
              f"{table.n_failed} failed nodes")
    if args.output:
        if args.output.lower().endswith((".h5", ".hdf5")):
            from .catalog import dump_units

            style, how = dump_units(dump)
            with CatalogWriter(args.output, source=os.path.basename(dump.path), units=style,
                               units_source=how) as cat:
                cat.add_fragments(table)
        else:
            table.to_csv(args.output)
        prog.note(f"wrote {args.output}")
    else:
        print(f"# {dump.path}, frame {i}, step {step}")
        print(table.format(args.max_rows))
    if args.ids_output:
        np.savetxt(args.ids_output, np.column_stack([frame["id"] if "id" in frame else
                                                     np.arange(1, len(ids) + 1), ids]),
                   fmt="%d", header="id fragment")
        prog.note(f"wrote {args.ids_output}")
    return 0


def _catalog_table(path, args):
    from .catalog import read_catalog

    try:
        tables = read_catalog(path)
    except (ValueError, OSError) as exc:
        raise UserError(str(exc)) from None
    if not tables:
        raise UserError(f"{path}: the catalogue has no fragment tables")
    steps = list(tables)
    if args.step is not None:
        if args.step not in tables:
            raise UserError(f"{path}: no step {args.step} in the catalogue (steps: "
                            f"{' '.join(map(str, steps))})")
        return tables[args.step]
    try:
        return tables[steps[args.frame]]
    except IndexError:
        raise UserError(f"{path}: frame {args.frame} out of range ({len(steps)} tables)") \
            from None


def cmd_massdist(args):
    from .analytic import grady_kipp_size
    from .fragments import analyse_frame
    from .plots import grady_kipp_marker_mass, plot_mass_distributions

    _check_output(args.output)
    if args.csv:
        _check_output(args.csv)
    if args.labels and len(args.labels) != len(args.dump):
        raise UserError(f"--labels: {len(args.labels)} labels for {len(args.dump)} runs")
    marker = args.marker_mass
    label = args.marker_label
    gk = args.gk_size
    if args.gk_params is not None:
        if gk is not None:
            raise UserError("give --gk-size or --gk-params, not both")
        gk = grady_kipp_size(*args.gk_params)
    if gk is not None:
        if marker is not None:
            raise UserError("give --marker-mass or a Grady-Kipp size, not both")
        if args.gk_factor is None:
            raise UserError("a Grady-Kipp size needs --gk-factor (mass = factor * L**power)")
        marker = grady_kipp_marker_mass(gk, args.gk_factor, args.gk_power)
    prog = _Progress(args.quiet, "run")
    runs, rows = [], []
    units = None
    for k, path in enumerate(args.dump):
        name = args.labels[k] if args.labels else os.path.basename(path)
        if _is_hdf5(path):
            table = _catalog_table(path, args)
        else:
            dump = _open(args, [path])
            step, frame = dump.read(_frame_index(dump, args))
            units = units or frame.units
            _, table = analyse_frame(frame, **_fragment_kwargs(args))
            _note_damage(prog, table, args)
        m, F = table.cumulative_mass_distribution(total_mass=args.total_mass)
        total = args.total_mass if args.total_mass is not None else table.total_mass
        runs.append((name, m, F, total))
        rows.extend((name, mm, ff) for mm, ff in zip(m, F))
        prog(k, len(args.dump), table.step)
    from .catalog import unit_of

    units = units or "si"
    mass_unit = unit_of("mass", units)
    if gk is not None and label is None:
        lu = unit_of("length", units)
        label = (f"Grady-Kipp L = {gk:.3g}{' ' + lu if lu else ''}, mass {marker:.3g}"
                 f"{' ' + mass_unit if mass_unit else ''}")
    plot_mass_distributions(runs, args.output, marker=marker, marker_label=label,
                            normalise=args.normalise, logx=not args.linear, title=args.title,
                            mass_unit=mass_unit)
    prog.note(f"wrote {args.output}")
    if args.csv:
        import csv

        with open(args.csv, "w", newline="") as fh:
            w = csv.writer(fh, lineterminator="\n")
            w.writerow(["run", "mass", "cumulative_fraction"])
            for r in rows:
                w.writerow([r[0], repr(float(r[1])), repr(float(r[2]))])
        prog.note(f"wrote {args.csv}")
    return 0


def cmd_plot(args):
    from .plots import scatter_frame

    _check_output(args.output)
    prog = _Progress(args.quiet)
    dump = _open(args)
    i = _frame_index(dump, args)
    step, frame = dump.read(i)
    if frame.time is None:
        _note_time(prog, dump, "the figure is titled by step")
    scatter_frame(frame, color=args.color, output=args.output, x=args.x, y=args.y,
                  cmap=args.cmap, categorical=True if args.categorical else None,
                  size=args.size, vmin=args.vmin, vmax=args.vmax, title=args.title,
                  fragment_kwargs=_fragment_kwargs(args))
    prog.note(f"wrote {args.output} (frame {i}, step {step})")
    return 0


def cmd_catalog(args):
    from .catalog import dump_to_catalog

    _check_output(args.output)
    if args.every < 1:
        raise UserError("--every must be >= 1")
    dump = _open(args)
    try:
        frames = list(range(len(dump))) if args.frames is None else \
            [dump._norm(i) for i in args.frames]
        snaps = [dump._norm(i) for i in args.snapshot_frames]
    except IndexError as exc:
        raise UserError(str(exc)) from None
    frames = frames[::args.every]
    prog = _Progress(args.quiet)
    _note_time(prog, dump, "their time in the catalogue is NaN")
    if not dump.info(0).units:
        prog.note("the dump has no ITEM: UNITS: recording LAMMPS units si")
    n = dump_to_catalog(dump, args.output, frames=frames, snapshot_frames=snaps,
                        snapshot_columns=args.snapshot_columns, progress=prog,
                        **_fragment_kwargs(args))
    prog.note(f"wrote {args.output}: {n} fragment tables, {len(set(snaps))} snapshots")
    return 0


def cmd_h5md(args):
    from .catalog import dump_to_h5md

    _check_output(args.output)
    prog = _Progress(args.quiet)
    dump = _open(args)
    units = args.units
    if units == "auto":
        units = (dump.info(0).units or "si").lower()
        if not dump.info(0).units:
            prog.note("the dump has no ITEM: UNITS: assuming LAMMPS units si (use --units)")
    cols = args.columns
    if cols is not None and len(cols) == 1 and cols[0] == "all":
        cols = "all"
    try:
        frames = None if args.frames is None else [dump._norm(i) for i in args.frames]
    except IndexError as exc:
        raise UserError(str(exc)) from None
    n = dump_to_h5md(dump, args.output, extra_columns=cols, units=units, dt=args.dt,
                     frames=frames, progress=prog, mdanalysis=args.mdanalysis,
                     dimension=args.dimension if args.dimension == "auto" else
                     int(args.dimension))
    if units == "none":
        what = "raw numbers"
    elif args.mdanalysis:
        what = f"{units} -> Angstrom, ps, 3-D box for MDAnalysis"
    else:
        what = f"units {units}"
    prog.note(f"wrote {args.output}: {n} frames ({what})")
    return 0


def cmd_probes(args):
    from .fragments import probe_histories

    if args.output:
        _check_output(args.output)
    dump = _open(args)
    dz, dr = args.dz, args.dr
    if dz is None or dr is None:
        step, first = dump.read(0)
        if "h" not in first:
            raise UserError(f"{dump.path}: no 'h' column to derive the band sizes from; give "
                            "--dz and --dr")
        hh = args.eta_max * float(np.mean(first["h"]))
        dz = hh if dz is None else dz
        dr = hh if dr is None else dr
    prog = _Progress(args.quiet)
    n = len(dump)
    hist = probe_histories(dump, args.z, dz, dr, r_out=args.r_out, axis=tuple(args.axis),
                           types=args.types, select=args.select,
                           progress=lambda k, step: prog(k, n, step))
    empty = [z for z, c in zip(hist.z, hist.count[0]) if c == 0] if len(hist.step) else []
    if empty:
        prog.note("warning: no nodes selected for probe(s) at z = "
                  + " ".join(f"{z:g}" for z in empty) + " in the first frame (check --z, "
                  "--dz, --dr, --types)")
    if args.output:
        hist.to_csv(args.output)
        prog.note(f"wrote {args.output} (dz {dz:g}, dr {dr:g})")
    else:
        sys.stdout.write(hist.to_csv())
    return 0


# --------------------------------------------------------------------------

def main(argv=None):
    """Entry point (``sphfailure`` console script, ``python -m sphfailure``)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            return int(args.func(args) or 0)
    except (DumpError, UserError) as exc:
        print(f"{PROG} {args.command}: error: {exc}", file=sys.stderr)
        return 1
    except (FileNotFoundError, PermissionError, IsADirectoryError) as exc:
        print(f"{PROG} {args.command}: error: {exc}", file=sys.stderr)
        return 1
    except ValueError as exc:
        print(f"{PROG} {args.command}: error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"{PROG} {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # e.g. piped into head
        return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
