"""HDF5 fragment catalogues and dump -> H5MD conversion.

Fragment catalogue layout (``layout_version`` 1)
------------------------------------------------
::

    /                                   attrs: layout = "sphfailure-fragment-catalog",
                                               layout_version = 1,
                                               creator = "sphfailure <version>",
                                               source = dump file name(s) (may be ""),
                                               units = LAMMPS unit style (e.g. "si"),
                                               units_source = "dump" | "assumed" | "given"
    /fragments/                         one group per analysed frame
        step_<N>/                       attrs: step (int), time (float, NaN if unknown),
                                               time_unit, n_fragments, n_failed,
                                               fragment_mass, failed_mass, total_mass
                                               (and <name>_unit of the three masses),
                                               threshold, link, eta_max, length,
                                               damage (column used), damaged_types
            id        (n,)   int64      smallest atom id of the fragment
            mass      (n,)   float64    fragment mass
            count     (n,)   int64      number of nodes
            com       (n,3)  float64    centre of mass
            vcom      (n,3)  float64    centre-of-mass velocity (NaN without velocities)
            volume    (n,)   float64    sum of m/rho or of node volumes (NaN if unknown)
            extents   (n,3)  float64    sqrt of the eigenvalues of the mass-weighted shape
                                        tensor, largest first
            failed_masses (k,) float64  masses of the k failed nodes (each one a
                                        "fragment" of the cumulative mass distribution)
    /snapshots/                         per-atom fields of chosen frames
        step_<N>/                       attrs: step, time, time_unit, box_lo (3),
                                               box_hi (3), tilt (3), renamed (if any)
            <column>  (natoms,)         one dataset per dump column (id-sorted; the
                                        column name as in the dump, e.g. "c_sph[1]");
                                        "fragment" is added when fragments were computed
                                        (a "fragment" column of the dump itself is then
                                        stored as "fragment_dump")

Datasets whose quantity is known carry a ``unit`` attribute ("m", "kg",
"m/s", "m^3", "kg/m^3", "Pa", ... for ``units = "si"``; "1" for damage and
strains); 2-D masses and volumes are per unit thickness, as LAMMPS counts
them.  Rows of every ``/fragments/step_<N>`` dataset are sorted by mass,
descending.  ``N`` is the LAMMPS timestep, not zero-padded.  Read it back with
:func:`read_catalog` (or plain h5py).  The file is written under a temporary
name and renamed when complete.

H5MD
----
:func:`dump_to_h5md` writes an H5MD 1.1 file with h5py, in the particle
group ``/particles/all``: ``box`` (attributes ``dimension``: the dimension
of the run, 2 when the dump has no z column, and ``boundary``: "periodic"
for a LAMMPS ``p`` boundary, else "none"; time-dependent ``edges``),
``position`` and ``velocity`` (float64, shape (frames, atoms, dimension)),
``species`` (the atom type) and ``id``; any other chosen columns as H5MD
*observables* (``/observables/<column>/value``, shape (frames, atoms)), and
the lower box corner as the observable ``box_lo`` (positions are written as
they are in the dump, not shifted to the box origin).  Every element has
``step`` and ``time``; a dump without simulated time needs ``dt``.

Units: the dump's own (``units="auto"``, the default: ``ITEM: UNITS`` of
the dump when present, else ``"si"``, the SPH-FAILURE convention), labelled
with H5MD unit attributes ("m", "s", "m s-1" for SI); ``units="none"``
writes no unit attributes.  MDAnalysis's H5MD reader accepts only 3-D boxes
and no metre unit: ``mdanalysis=True`` writes a 3-D box (z = 0 for a 2-D
dump) with lengths, times and velocities converted to Angstrom, ps and
Angstrom/ps, in the particle group ``/particles/trajectory`` (where
MDAnalysis looks for the number of atoms), which ``mda.Universe(path)``
reads (its ``ts.data`` holds the observables).
"""

from __future__ import annotations

import math
import os
import shutil
import tempfile
import warnings
from typing import Iterable

import numpy as np

from .dumps import LammpsDump, DumpError, positions as frame_positions, \
    velocities as frame_velocities
from .fragments import FragmentTable, analyse_frame

__all__ = [
    "LAYOUT",
    "LAYOUT_VERSION",
    "CatalogWriter",
    "write_catalog",
    "read_catalog",
    "read_snapshot",
    "dump_to_catalog",
    "UNITS",
    "unit_of",
    "column_quantity",
    "dump_units",
    "warn_if_no_time",
    "UNIT_SCALES",
    "dump_to_h5md",
]

LAYOUT = "sphfailure-fragment-catalog"
LAYOUT_VERSION = 1


def _h5py():
    try:
        import h5py
    except ImportError as exc:  # pragma: no cover
        raise ImportError("h5py is needed for HDF5 output (pip install h5py)") from exc
    return h5py


def _version():
    try:
        from . import __version__
        return __version__
    except Exception:  # pragma: no cover
        return "unknown"


def _nan(v):
    return float("nan") if v is None else float(v)


#: units of the quantities in the catalogue per LAMMPS unit style (2-D runs:
#: masses and volumes per unit thickness, as LAMMPS counts them)
UNITS = {
    "si": dict(length="m", time="s", velocity="m/s", mass="kg", volume="m^3",
               density="kg/m^3", pressure="Pa", energy_per_mass="J/kg"),
    "cgs": dict(length="cm", time="s", velocity="cm/s", mass="g", volume="cm^3",
                density="g/cm^3", pressure="dyne/cm^2", energy_per_mass="erg/g"),
    "metal": dict(length="Angstrom", time="ps", velocity="Angstrom/ps", mass="g/mol",
                  volume="Angstrom^3", density="g/cm^3", pressure="bar"),
    "real": dict(length="Angstrom", time="fs", velocity="Angstrom/fs", mass="g/mol",
                 volume="Angstrom^3", density="g/cm^3", pressure="atm"),
}

# quantity of a per-atom column, by its name in the dump (dump_modify colname
# names as the examples and the problem builders write them)
_COLUMN_QUANTITY = {
    **{c: "length" for c in ("x", "y", "z", "xu", "yu", "zu", "h")},
    **{c: "velocity" for c in ("vx", "vy", "vz")},
    "mass": "mass", "rho": "density", "vol": "volume", "e": "energy_per_mass",
    **{c: "pressure" for c in ("p", "seq", "Y", "sigxx", "sigyy", "sigzz", "sigxy",
                               "sigxz", "sigyz", "sxx", "syy", "szz", "sxy", "sxz", "syz")},
    **{c: "1" for c in ("damage", "strain", "epsp")},
}


def column_quantity(name):
    """The quantity (``"length"``, ``"mass"``, ...) of a dump column, or None."""
    return _COLUMN_QUANTITY.get(name)


def unit_of(quantity, units):
    """Unit of ``quantity`` in the LAMMPS unit style ``units`` ("1" for a pure
    number), or None when unknown."""
    if quantity is None:
        return None
    if quantity == "1":
        return "1"
    return UNITS.get(str(units).lower(), {}).get(quantity)


class CatalogWriter:
    """Incremental writer of a fragment catalogue (context manager).

    ::

        with CatalogWriter("cat.h5", source="dump.rod", units="si") as cat:
            cat.add_fragments(table)                 # table.step used as N
            cat.add_snapshot(frame, fragment=ids)    # per-atom columns

    The file is written under a temporary name beside ``path`` and renamed to
    ``path`` by :meth:`close` (the end of the ``with`` block), so that an
    interrupted or failed write leaves no partial catalogue (and keeps an
    older file of that name); leaving the ``with`` block through an exception
    discards the temporary file.  ``mode="a"`` adds to a copy of an existing
    catalogue.  ``units``: the LAMMPS unit style of the data (``si``,
    ``cgs``, ``metal``, ``real``; another style is recorded without
    per-dataset units), written as the root attribute ``units`` and as a
    ``unit`` attribute of each dataset and time whose dimension is known;
    ``units_source`` says where the style came from (``"dump"``: the dump's
    ``ITEM: UNITS``; ``"assumed"``: the SPH-FAILURE convention ``si``).
    """

    def __init__(self, path, source="", mode="w", units="si", units_source="given"):
        h5py = _h5py()
        if mode not in ("w", "a"):
            raise ValueError(f"mode must be 'w' or 'a', got '{mode}'")
        self.path = os.fspath(path)
        self.units = str(units).lower()
        d, base = os.path.split(os.path.abspath(self.path))
        fd, self._tmp = tempfile.mkstemp(prefix=f".{base}.", suffix=".tmp", dir=d)
        os.close(fd)
        try:
            if mode == "a" and os.path.exists(self.path):
                shutil.copyfile(self.path, self._tmp)
                self.file = h5py.File(self._tmp, "a")
            else:
                self.file = h5py.File(self._tmp, "w")
            if "layout" in self.file.attrs and self.file.attrs["layout"] != LAYOUT:
                raise ValueError(f"{self.path}: not a sphfailure fragment catalogue")
        except BaseException:
            self.discard()
            raise
        self.file.attrs["layout"] = LAYOUT
        self.file.attrs["layout_version"] = LAYOUT_VERSION
        self.file.attrs["creator"] = f"sphfailure {_version()}"
        self.file.attrs["source"] = source
        self.file.attrs["units"] = self.units
        self.file.attrs["units_source"] = units_source
        self.file.require_group("fragments")
        self.file.require_group("snapshots")

    def _unit(self, obj, quantity):
        """Set the ``unit`` attribute of a dataset for a quantity (length, mass, ...)."""
        u = unit_of(quantity, self.units)
        if u is not None:
            obj.attrs["unit"] = u

    def add_fragments(self, table: FragmentTable, step=None, time=None):
        step = table.step if step is None else step
        if step is None:
            raise ValueError("the fragment table has no step; pass step=")
        time = table.time if time is None else time
        name = f"fragments/step_{int(step)}"
        if name in self.file:
            del self.file[name]
        g = self.file.create_group(name)
        g.attrs["step"] = int(step)
        g.attrs["time"] = _nan(time)
        self._time_unit(g)
        g.attrs["n_fragments"] = len(table)
        g.attrs["n_failed"] = table.n_failed
        g.attrs["fragment_mass"] = table.fragment_mass
        g.attrs["failed_mass"] = table.failed_mass
        g.attrs["total_mass"] = float(table.total_mass)
        for k, v in (table.params or {}).items():
            g.attrs[k] = v if v is not None else ""
        for name, data, quantity in (
                ("id", np.asarray(table.id, dtype=np.int64), None),
                ("mass", np.asarray(table.mass, dtype=np.float64), "mass"),
                ("count", np.asarray(table.count, dtype=np.int64), None),
                ("com", np.asarray(table.com, dtype=np.float64).reshape(-1, 3), "length"),
                ("vcom", np.asarray(table.vcom, dtype=np.float64).reshape(-1, 3), "velocity"),
                ("volume", np.asarray(table.volume, dtype=np.float64), "volume"),
                ("extents", np.asarray(table.extents, dtype=np.float64).reshape(-1, 3), "length"),
                ("failed_masses", np.asarray(table.failed_masses, dtype=np.float64), "mass")):
            ds = g.create_dataset(name, data=data)
            if quantity:
                self._unit(ds, quantity)
        for a in ("fragment_mass", "failed_mass", "total_mass"):
            u = unit_of("mass", self.units)
            if u is not None:
                g.attrs[f"{a}_unit"] = u
        return g

    def _time_unit(self, g):
        u = unit_of("time", self.units)
        if u is not None:
            g.attrs["time_unit"] = u

    def add_snapshot(self, frame, columns=None, step=None, time=None, **extra):
        """Store per-atom columns of ``frame`` (default: all) plus ``extra`` arrays.

        A dump column with the name of an ``extra`` array (a dump that has its
        own ``fragment`` column from compute sph/fragment/atom, and the
        fragment ids computed here) is stored as ``<name>_dump``; the
        attribute ``renamed`` lists such pairs as ``"name -> name_dump"``.
        """
        step = getattr(frame, "step", None) if step is None else step
        if step is None:
            raise ValueError("the frame has no step; pass step=")
        time = getattr(frame, "time", None) if time is None else time
        name = f"snapshots/step_{int(step)}"
        if name in self.file:
            del self.file[name]
        g = self.file.create_group(name)
        g.attrs["step"] = int(step)
        g.attrs["time"] = _nan(time)
        self._time_unit(g)
        for a in ("box_lo", "box_hi", "tilt"):
            if hasattr(frame, a):
                g.attrs[a] = np.asarray(getattr(frame, a), dtype=float)
        cols = list(frame.keys()) if columns is None else list(columns)
        renamed = []
        stored = set()
        for c in cols:
            v = np.asarray(frame[c])
            if v.dtype.kind == "U":
                v = v.astype("S")
            key = c
            if c in extra:
                key = c + "_dump"
                while key in cols or key in extra:
                    key += "_"
                renamed.append(f"{c} -> {key}")
            if key in stored:
                continue
            stored.add(key)
            ds = g.create_dataset(key, data=v, compression="gzip" if v.size > 4096 else None)
            self._unit(ds, column_quantity(c))
        for c, v in extra.items():
            ds = g.create_dataset(c, data=np.asarray(v))
            self._unit(ds, column_quantity(c))
        if renamed:
            g.attrs["renamed"] = renamed
        return g

    def discard(self):
        """Close and delete the temporary file: ``path`` is left as it was."""
        f, self.file = getattr(self, "file", None), None
        if f:
            f.close()
        if self._tmp and os.path.exists(self._tmp):
            os.unlink(self._tmp)
        self._tmp = None

    def close(self):
        """Finish the file and rename it to ``path``."""
        if self.file:
            self.file.close()
            self.file = None
        if self._tmp:
            os.replace(self._tmp, self.path)
            self._tmp = None

    def __enter__(self):
        return self

    def __exit__(self, exc_type, *exc):
        if exc_type is None:
            self.close()
        else:
            self.discard()

    def __del__(self):  # never left behind, e.g. a writer not closed
        try:
            if getattr(self, "_tmp", None):
                self.discard()
        except Exception:
            pass


def write_catalog(path, tables: Iterable[FragmentTable], source=""):
    """Write fragment tables (each with its ``step``) to a new catalogue."""
    with CatalogWriter(path, source=source) as cat:
        for t in tables:
            cat.add_fragments(t)


def _check_layout(f, path):
    if f.attrs.get("layout") != LAYOUT:
        raise ValueError(f"{path}: not a sphfailure fragment catalogue (no layout attribute "
                         f"'{LAYOUT}')")
    v = int(f.attrs.get("layout_version", 0))
    if v > LAYOUT_VERSION:
        raise ValueError(f"{path}: catalogue layout version {v} is newer than this reader "
                         f"({LAYOUT_VERSION})")


def read_catalog(path):
    """Fragment tables of a catalogue: ``{step: FragmentTable}`` in step order."""
    h5py = _h5py()
    out = {}
    with h5py.File(path, "r") as f:
        _check_layout(f, path)
        groups = [(int(g.attrs["step"]), g) for g in f["fragments"].values()]
        for step, g in sorted(groups, key=lambda x: x[0]):
            skip = {"step", "time", "n_fragments", "n_failed", "fragment_mass", "failed_mass",
                    "total_mass"}
            params = {k: (v.decode() if isinstance(v, bytes) else
                          v.item() if hasattr(v, "item") else v)
                      for k, v in g.attrs.items() if k not in skip}
            t = float(g.attrs["time"])
            out[step] = FragmentTable(g["id"][()], g["mass"][()], g["count"][()], g["com"][()],
                                      g["vcom"][()], g["volume"][()], g["extents"][()],
                                      g["failed_masses"][()], float(g.attrs["total_mass"]),
                                      step, None if math.isnan(t) else t, params)
    return out


def read_snapshot(path, step):
    """Per-atom arrays of ``/snapshots/step_<step>`` as a dict (plus ``attrs``)."""
    h5py = _h5py()
    with h5py.File(path, "r") as f:
        _check_layout(f, path)
        name = f"snapshots/step_{int(step)}"
        if name not in f:
            raise KeyError(f"{path}: no snapshot for step {step} (have: "
                           f"{', '.join(sorted(f['snapshots'].keys()))})")
        g = f[name]
        out = {k: g[k][()] for k in g.keys()}
        out["attrs"] = dict(g.attrs)
    return out


def dump_units(dump, units="auto"):
    """``(style, source)``: the LAMMPS unit style of a dump and where it came
    from: ``units`` itself when given, else the dump's ``ITEM: UNITS``
    (``"dump"``), else ``"si"``, the SPH-FAILURE convention (``"assumed"``)."""
    if units not in (None, "auto"):
        return str(units).lower(), "given"
    u = dump.info(0).units
    if u:
        return u.lower(), "dump"
    return "si", "assumed"


def warn_if_no_time(dump, what):
    """Warn (``UserWarning``) and return True when frames of ``dump`` have no
    simulated time (no ``ITEM: TIME``, no ``dt``)."""
    if dump.dt is not None:
        return False
    missing = [f.step for f in dump.frames if f.time is None]
    if not missing:
        return False
    warnings.warn(f"{dump.path}: {len(missing)} of {len(dump)} frames have no simulated time "
                  "(write it with 'dump_modify ID time yes' or 'write_dump ... modify time "
                  f"yes', or give dt): {what}", UserWarning, stacklevel=3)
    return True


def dump_to_catalog(dump, output, frames=None, snapshot_frames=(), snapshot_columns=None,
                    progress=None, units="auto", **fragment_kwargs):
    """Fragment catalogue of a dump.

    ``dump``: a :class:`~sphfailure.dumps.LammpsDump` or path(s); ``frames``:
    indices to analyse (default all); ``snapshot_frames``: indices whose
    per-atom columns (``snapshot_columns``, default all) are stored too, with
    the per-node fragment id as column ``fragment`` (a ``fragment`` column of
    the dump itself is kept as ``fragment_dump``).  ``units``: LAMMPS unit
    style of the dump (``"auto"``: see :func:`dump_units`).
    ``fragment_kwargs`` go to :func:`~sphfailure.fragments.analyse_frame`.
    ``progress(k, n, step)`` is called after each frame.  A dump without
    simulated time gives a warning (the times are NaN).  The file is written
    atomically (:class:`CatalogWriter`).  Returns the number of frames
    analysed.
    """
    if not isinstance(dump, LammpsDump):
        dump = LammpsDump(dump)
    n = len(dump)
    idx = list(range(n)) if frames is None else [dump._norm(i) for i in frames]
    snap = {dump._norm(i) for i in snapshot_frames}
    todo = sorted(set(idx) | snap)
    source = " ".join(os.path.basename(p) for p in dump.paths)
    style, how = dump_units(dump, units)
    warn_if_no_time(dump, "their time in the catalogue is NaN")
    with CatalogWriter(output, source=source, units=style, units_source=how) as cat:
        for k, i in enumerate(todo):
            step, frame = dump.read(i)
            ids, table = analyse_frame(frame, **fragment_kwargs)
            if i in idx:
                cat.add_fragments(table, time=frame.time)
            if i in snap:
                cat.add_snapshot(frame, snapshot_columns, fragment=ids)
            if progress is not None:
                progress(k, len(todo), step)
    return len(idx)


# --------------------------------------------------------------------------
# H5MD
# --------------------------------------------------------------------------

#: LAMMPS unit style -> factors to MDAnalysis base units (length -> Angstrom,
#: time -> ps, velocity -> Angstrom/ps), for ``mdanalysis=True``
UNIT_SCALES = {
    "si": (1e10, 1e12, 1e-2),
    "metal": (1.0, 1.0, 1.0),
    "real": (1.0, 1e-3, 1e3),
    "cgs": (1e8, 1e12, 1e-4),
}

#: H5MD unit strings (H5MD 1.1 units module: "m s-1") per LAMMPS unit style
H5MD_UNITS = {
    "si": dict(length="m", time="s", velocity="m s-1", mass="kg", volume="m3",
               density="kg m-3", pressure="Pa", energy_per_mass="J kg-1"),
    "cgs": dict(length="cm", time="s", velocity="cm s-1", mass="g", volume="cm3",
                density="g cm-3", pressure="dyn cm-2", energy_per_mass="erg g-1"),
    "metal": dict(length="Angstrom", time="ps", velocity="Angstrom ps-1", mass="g mol-1",
                  volume="Angstrom3", density="g cm-3", pressure="bar"),
    "real": dict(length="Angstrom", time="fs", velocity="Angstrom fs-1", mass="g mol-1",
                 volume="Angstrom3", density="g cm-3", pressure="atm"),
}
_MDA_UNITS = dict(length="Angstrom", time="ps", velocity="Angstrom ps-1")

_COORD_COLUMNS = {"x", "y", "z", "xu", "yu", "zu", "xs", "ys", "zs", "xsu", "ysu", "zsu"}


def _h5md_element(parent, name, n_frames, shape, dtype, unit=None):
    """A time-dependent H5MD element: group with step, time and value datasets."""
    g = parent.create_group(name)
    g.create_dataset("step", (n_frames,), dtype=np.int64)
    g.create_dataset("time", (n_frames,), dtype=np.float64)
    v = g.create_dataset("value", (n_frames,) + tuple(shape), dtype=dtype,
                         chunks=(1,) + tuple(shape) if np.prod(shape) > 0 else None)
    if unit is not None:
        v.attrs["unit"] = unit
    return g


def dump_to_h5md(dump, output, extra_columns=None, units="auto", dt=None, frames=None,
                 progress=None, author="N/A", mdanalysis=False, dimension="auto"):
    """Convert a LAMMPS dump to an H5MD 1.1 file (written with h5py).

    Parameters
    ----------
    dump : LammpsDump or path(s)
    output : str
        H5MD file to write (atomically: a temporary name, then renamed).
    extra_columns : sequence of str, ``"all"`` or None
        Per-atom columns written as observables (``"all"``: every column
        other than id, type, positions and velocities).
    units : ``"auto"``, ``"none"``, ``"si"``, ``"metal"``, ``"real"``, ``"cgs"``
        LAMMPS units of the dump (``"auto"``: its ``ITEM: UNITS``, else
        ``"si"``); see the module docstring.
    dt : float, optional
        Timestep size (LAMMPS time units) for the time of a frame when the
        dump has no ``ITEM: TIME``.  A dump without time and without ``dt``
        is refused (:class:`~sphfailure.dumps.DumpError`).
    frames : sequence of int, optional
        Frame indices to convert (default all, must be increasing in step).
    progress : callable ``progress(k, n, step)``, optional
    mdanalysis : bool
        Write what MDAnalysis's H5MD reader needs: a 3-D box (a 2-D dump gets
        z = 0) and lengths, times and velocities in Angstrom, ps and
        Angstrom/ps (MDAnalysis knows no metre); default False: the dump's
        own dimension and units.
    dimension : ``"auto"``, 2 or 3
        Spatial dimension (``"auto"``: 2 when the dump has no z column).

    Returns the number of frames written.
    """
    h5py = _h5py()
    if not isinstance(dump, LammpsDump):
        dump = LammpsDump(dump, dt=dt)
    idx = list(range(len(dump))) if frames is None else [dump._norm(i) for i in frames]
    if not idx:
        raise DumpError(dump.path, "no frames to convert")
    infos = [dump.info(i) for i in idx]
    natoms = {f.natoms for f in infos}
    if len(natoms) != 1:
        raise DumpError(dump.path, "H5MD needs a constant number of atoms; it changes between "
                                   f"frames ({min(natoms)}..{max(natoms)})")
    n = natoms.pop()
    if n == 0:
        raise DumpError(dump.path, "the dump has no atoms")
    units = str(units).lower()
    if units == "auto":
        units = (infos[0].units or "si").lower()
    if units != "none" and units not in UNIT_SCALES:
        raise ValueError(f"units must be 'auto', 'none' or one of {', '.join(UNIT_SCALES)}; "
                         f"got '{units}'")
    cols = infos[0].columns
    if dimension == "auto":
        dim = 3 if any(c in cols for c in ("z", "zu", "zs", "zsu")) else 2
    else:
        dim = int(dimension)
        if dim not in (2, 3):
            raise ValueError(f"dimension must be 'auto', 2 or 3; got {dimension!r}")
    D = 3 if mdanalysis else dim
    if mdanalysis and units != "none":
        ls, ts_, vs = UNIT_SCALES[units]
        ulabel = _MDA_UNITS
    else:
        ls = ts_ = vs = 1.0
        ulabel = H5MD_UNITS.get(units, {})
    has_vel = "vx" in cols and "vy" in cols
    skip = _COORD_COLUMNS | {"id", "type", "vx", "vy", "vz"}
    if extra_columns == "all":
        extra = [c for c in cols if c not in skip]
    else:
        extra = list(extra_columns or [])
    for c in extra:
        if c not in cols:
            from .dumps import DumpColumnError
            raise DumpColumnError(infos[0].path, c, cols, "requested for the H5MD output")
    extra = [c for c in extra if c not in skip and c not in ("step", "time", "dt")]
    tdt = dump.dt if dump.dt is not None else dt
    no_time = [f.step for f in infos if f.time is None]
    if no_time and tdt is None:
        raise DumpError(dump.path, f"{len(no_time)} of {len(infos)} frames have no simulated "
                                   "time (first at step {}): H5MD needs it; write it with "
                                   "'dump_modify ID time yes' (or 'write_dump ... modify time "
                                   "yes'), or give the timestep size (dt=, --dt)"
                        .format(no_time[0]))
    # H5MD boundary per dimension: LAMMPS p -> periodic, f/s/m -> none
    bnd = infos[0].boundary
    boundary = ["periodic" if k < len(bnd) and bnd[k] == "pp" else "none" for k in range(D)]
    if mdanalysis and dim == 2:
        boundary[2] = "none"
    T = len(idx)
    d, base = os.path.split(os.path.abspath(os.fspath(output)))
    fd, tmp = tempfile.mkstemp(prefix=f".{base}.", suffix=".tmp", dir=d)
    os.close(fd)
    ok = False
    try:
        with h5py.File(tmp, "w") as f:
            h = f.create_group("h5md")
            h.attrs["version"] = np.array([1, 1], dtype=np.int32)
            h.create_group("author").attrs["name"] = author
            c = h.create_group("creator")
            c.attrs["name"] = "sphfailure"
            c.attrs["version"] = _version()
            # MDAnalysis's reader takes the atom count from /particles/trajectory
            part = f.create_group("particles/trajectory" if mdanalysis else "particles/all")
            box = part.create_group("box")
            box.attrs["dimension"] = np.int32(D)
            box.attrs["boundary"] = np.array(boundary, dtype="S8")
            tri = any(fi.triclinic for fi in infos)
            edges = _h5md_element(box, "edges", T, (D, D) if tri else (D,), np.float64,
                                  ulabel.get("length"))
            elems = {"position": _h5md_element(part, "position", T, (n, D), np.float64,
                                               ulabel.get("length"))}
            if has_vel:
                elems["velocity"] = _h5md_element(part, "velocity", T, (n, D), np.float64,
                                                  ulabel.get("velocity"))
            if "id" in cols:
                elems["id"] = _h5md_element(part, "id", T, (n,), np.int64)
            if "type" in cols:
                elems["species"] = _h5md_element(part, "species", T, (n,), np.int32)
            obs = f.create_group("observables")
            elems["box_lo"] = _h5md_element(obs, "box_lo", T, (D,), np.float64,
                                            ulabel.get("length"))
            for col in extra:
                q = column_quantity(col)
                unit = ulabel.get(q) if q not in (None, "1") else None
                if mdanalysis and q not in ("length", "velocity"):
                    unit = H5MD_UNITS.get(units, {}).get(q) if units != "none" else None
                scale = ls if (mdanalysis and q == "length") else \
                    vs if (mdanalysis and q == "velocity") else 1.0
                elems[("obs", col, scale)] = _h5md_element(obs, col, T, (n,), np.float64, unit)
            for g in list(elems.values()) + [edges]:
                if ulabel.get("time"):
                    g["time"].attrs["unit"] = ulabel["time"]
            prev = None
            for k, i in enumerate(idx):
                step, frame = dump.read(i)
                if prev is not None and step < prev:
                    raise DumpError(dump.path, f"H5MD needs increasing steps; step {step} "
                                               f"follows {prev}")
                prev = step
                t = (frame.info.time if frame.info.time is not None else step * tdt) * ts_
                for g in list(elems.values()) + [edges]:
                    g["step"][k] = step
                    g["time"][k] = t
                pos = frame_positions(frame)[:, :D] * ls
                elems["position"]["value"][k] = pos
                if has_vel:
                    elems["velocity"]["value"][k] = frame_velocities(frame)[:, :D] * vs
                if "id" in elems:
                    elems["id"]["value"][k] = frame["id"]
                if "species" in elems:
                    elems["species"]["value"][k] = frame["type"]
                L = frame.box_hi - frame.box_lo
                if tri:
                    xy, xz, yz = frame.tilt
                    m = np.array([[L[0], 0, 0], [xy, L[1], 0], [xz, yz, L[2]]])
                    edges["value"][k] = m[:D, :D] * ls
                else:
                    edges["value"][k] = L[:D] * ls
                elems["box_lo"]["value"][k] = np.asarray(frame.box_lo, dtype=float)[:D] * ls
                for key, g in elems.items():
                    if isinstance(key, tuple):
                        g["value"][k] = np.asarray(frame[key[1]], dtype=np.float64) * key[2]
                if progress is not None:
                    progress(k, T, step)
        os.replace(tmp, output)
        ok = True
    finally:
        if not ok and os.path.exists(tmp):
            os.unlink(tmp)
    return T
