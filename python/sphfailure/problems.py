"""Standard SPH-FAILURE problems built from Python.

Each builder sets up one of the repository's examples by running **the
example's own input script** (``examples/NAME/in.NAME``, installed with the
package) in a ``lammps.lammps()`` instance (created after ``import
sphfailure``, which registers the plugin's styles) or in a
:class:`sphfailure.session.Session`: it defines the script's variables from
its keyword arguments, as ``lmp -in in.NAME -var ...`` would, with
``setup_only 1``, so that LAMMPS stops at the end of the set-up, before the
script's outputs and its run.  The physics of a builder is therefore that
of the example, and cannot drift from it.  The builder then adds its own
outputs (a compute ``state`` of sph/property/atom, thermo, an optional dump)
and returns a :class:`Problem`: the IDs of the fixes, computes, groups and
dumps, the commands issued and the derived geometry::

    import lammps
    import sphfailure
    from sphfailure import problems

    lmp = lammps.lammps(cmdargs=["-screen", "none", "-log", "none", "-nocite"])
    rod = problems.tensile_rod(lmp, nx=100, v0=10.0, seed=4242)
    lmp.command("run 1000")
    rho = lmp.numpy.extract_compute(rod.state_id, 1, 2)[:, rod.state_index("rho")]

(:class:`~sphfailure.session.Session` gathers the fields of all MPI ranks
ordered by atom ID.)

Builders:

* :func:`tensile_rod` -- ``examples/tensile_rod``: a 2-D steel rod stretched
  by ``vx = v0 x / (L/2)``, ends held at their velocity, Weibull flaws,
  Grady-Kipp damage with failed nodes converted to type 2, fragments
  (computes ``frag``, ``frags``) kept apart by the pair style (``separate
  frag 50``);
* :func:`tensile_disk` -- ``examples/tensile_disk``: a 2-D steel disk of
  node rings expanding with ``v = v0 r / R``;
* :func:`flyer_plate` -- ``examples/flyer_plate``: quasi-1-D planar plate
  impact (flyer on target).

Passing ``None`` instead of an instance builds the problem without running
LAMMPS: :meth:`Problem.script` then gives an input script for ``lmp -in``
(the variables, ``include`` of the example's input, the outputs), e.g. for
MPI runs (``mpirun -np 8 lmp -in in.rod``).

Material files: ``matfile`` (default :data:`DEFAULT_MATERIAL_FILE`) is found
by :func:`find_material_file` and read with the C++ parser of the plugin
(:func:`read_material_file`), which gives the reference densities for the
particle masses; a material the file lacks raises :class:`KeyError` listing
the file's materials, a file the parser refuses
:class:`~sphfailure._models.MaterialFileError`, a file that cannot be found
:class:`FileNotFoundError`, and an error of LAMMPS itself
:class:`~sphfailure.session.LammpsError` with the LAMMPS ``ERROR`` text.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

import numpy as np

from . import _models, potentials_dir
from ._lammps import Driver, issue, lammps_of, run_file
from ._models import MaterialFileError

__all__ = [
    "DEFAULT_MATERIAL_FILE",
    "DEFAULT_STATE",
    "MaterialData",
    "MaterialFileError",
    "Problem",
    "example_input",
    "find_material_file",
    "read_material_file",
    "material_data",
    "material_properties",
    "disk_nodes",
    "write_disk_data",
    "tensile_rod",
    "tensile_disk",
    "flyer_plate",
    "build",
    "BUILDERS",
]

#: material file used when none is named
DEFAULT_MATERIAL_FILE = "steinberg1996.sphmat"

#: columns of the ``state`` compute sph/property/atom defined by every builder
DEFAULT_STATE = ("rho", "e", "p", "h", "damage", "epsp", "seq")

_HERE = os.path.dirname(os.path.abspath(__file__))
_REPO = os.path.abspath(os.path.join(_HERE, "..", ".."))


# --------------------------------------------------------------------------
# example inputs and material files
# --------------------------------------------------------------------------

def example_input(name):
    """Path of the input script ``in.NAME`` of example ``name`` (installed
    with the package in ``sphfailure/inputs``; the repository's
    ``examples/NAME/`` when running from a source tree)."""
    for p in (os.path.join(_HERE, "inputs", f"in.{name}"),
              os.path.join(_REPO, "examples", name, f"in.{name}")):
        if os.path.isfile(p):
            return p
    raise FileNotFoundError(f"input script in.{name} not found in {os.path.join(_HERE, 'inputs')}")


def _search_dirs():
    dirs = [potentials_dir(), os.path.join(_REPO, "potentials")]
    dirs += [d for d in os.environ.get("LAMMPS_POTENTIALS", "").split(os.pathsep) if d]
    return dirs


def find_material_file(matfile=None):
    """Absolute path of a material file.

    ``matfile`` (default :data:`DEFAULT_MATERIAL_FILE`) is used as it is when
    it names an existing file (absolute or relative to the current
    directory); otherwise it is looked up in the package's installed
    potentials folder (:func:`sphfailure.potentials_dir`), the repository's
    ``potentials/`` and the folders of ``LAMMPS_POTENTIALS``.  Raises
    :class:`FileNotFoundError` naming the folders searched.
    """
    name = os.fspath(matfile) if matfile is not None else DEFAULT_MATERIAL_FILE
    if os.path.isfile(name):
        return os.path.abspath(name)
    if not os.path.isabs(name):
        for d in _search_dirs():
            p = os.path.join(d, name)
            if os.path.isfile(p):
                return os.path.abspath(p)
    raise FileNotFoundError(
        f"material file {name!r} not found (looked in the current directory and in "
        + ", ".join(_search_dirs()) + ")")


@dataclass(frozen=True)
class MaterialData:
    """One material of a material file as the C++ parser reads it:
    ``eos`` and ``strength`` model names (``"none"`` when the block names no
    strength model), ``thermal`` (a thermal model is defined), ``rho0`` (the
    reference density of the EOS), the Weibull ``weibull_k``, ``weibull_m``
    (0 when not given) and ``params``, every numeric key of the block."""

    name: str
    eos: str
    strength: str
    thermal: bool
    rho0: float
    weibull_k: float
    weibull_m: float
    params: dict


def _read(matfile, units):
    path = find_material_file(matfile)
    data = _models.read_material_file_json(path, units)
    mats = {}
    for m in data["materials"]:
        mats[m["name"]] = MaterialData(
            name=m["name"], eos=m["eos"], strength=m["strength"], thermal=bool(m["thermal"]),
            rho0=float(m["rho0"]), weibull_k=float(m["weibull_k"]),
            weibull_m=float(m["weibull_m"]),
            params={k: float(v) for k, v in m["params"].items()})
    return path, data["units"], mats


def read_material_file(matfile=None, units=None):
    """``(units, {material: {key: value}})`` of a material file, read and
    checked by the C++ parser of ``pair_coeff`` (``MaterialFile``): every
    numeric key of each block as a float, and ``eos`` and ``strength`` as
    model names (``strength`` is ``"none"`` when the block names none).
    ``units``: the LAMMPS units the file must be written in (None: the
    file's own).  A file the parser refuses raises
    :class:`~sphfailure._models.MaterialFileError` with its message."""
    _, file_units, mats = _read(matfile, units)
    blocks = {}
    for name, m in mats.items():
        blocks[name] = dict(m.params, eos=m.eos, strength=m.strength)
    return file_units, blocks


def _missing(path, name, mats):
    return KeyError(f"material file {path!r} has no material named {name!r} "
                    f"(it has: {', '.join(mats)})")


def material_data(name, matfile=None, units=None):
    """The :class:`MaterialData` of material ``name``; :class:`KeyError`
    listing the file's materials when it has none of that name."""
    path, _, mats = _read(matfile, units)
    if name not in mats:
        raise _missing(path, name, mats)
    return mats[name]


def material_properties(name, matfile=None, units=None):
    """``{key: value}`` of material ``name`` as in :func:`read_material_file`;
    :class:`KeyError` listing the file's materials when it has none of that
    name."""
    m = material_data(name, matfile, units)
    return dict(m.params, eos=m.eos, strength=m.strength)


# --------------------------------------------------------------------------
# the nodes of the tensile disk
# --------------------------------------------------------------------------

def disk_nodes(nr, radius):
    """Nodes of the tensile disk (Owen 2005, sec. 3.2): a node at the centre
    and rings of radial spacing ``dr = radius/nr``, each with its azimuthal
    spacing close to ``dr`` (at least 6 nodes, alternate rings turned by half
    a spacing).  Returns ``(xy, dr)``, ``xy`` of shape (N, 2)."""
    nr = int(nr)
    dr = float(radius) / nr
    pts = [(0.0, 0.0)]
    for k in range(1, nr + 1):
        r = k * dr
        n = max(6, int(round(2.0 * np.pi * r / dr)))
        th = 2.0 * np.pi * (np.arange(n) + 0.5 * (k % 2)) / n
        pts.extend(zip(r * np.cos(th), r * np.sin(th)))
    return np.array(pts), dr


def write_disk_data(path, nr, radius, v0, rho0):
    """Write the LAMMPS data file (atom_style atomic, 2 atom types) of the
    tensile disk: :func:`disk_nodes`, radial velocity ``v_r = v0 r /
    radius``, equal masses ``rho0 dr^2`` (per unit depth) for both types.
    Returns the number of nodes."""
    xy, dr = disk_nodes(nr, radius)
    mass = float(rho0) * dr * dr
    r = np.hypot(xy[:, 0], xy[:, 1])
    with np.errstate(invalid="ignore", divide="ignore"):
        ux = np.where(r > 0, xy[:, 0] / r, 0.0)
        uy = np.where(r > 0, xy[:, 1] / r, 0.0)
    vr = float(v0) * r / float(radius)
    L = 1.6 * float(radius)
    with open(path, "w") as f:
        f.write(f"tensile disk nr={int(nr)} R={radius} v0={v0}\n\n")
        f.write(f"{len(xy)} atoms\n2 atom types\n\n")
        f.write(f"{-L} {L} xlo xhi\n{-L} {L} ylo yhi\n{-0.5 * dr} {0.5 * dr} zlo zhi\n\n")
        f.write(f"Masses\n\n1 {mass:.12g}\n2 {mass:.12g}\n\nAtoms # atomic\n\n")
        for i, (x, y) in enumerate(xy):
            f.write(f"{i + 1} 1 {x:.12g} {y:.12g} 0\n")
        f.write("\nVelocities\n\n")
        for i in range(len(xy)):
            f.write(f"{i + 1} {vr[i] * ux[i]:.12g} {vr[i] * uy[i]:.12g} 0\n")
    return len(xy)


# --------------------------------------------------------------------------
# problem description
# --------------------------------------------------------------------------

@dataclass
class Problem:
    """What a builder defined.

    ``input``: the example's input script that was run; ``input_variables``
    the variables given to it (name -> value, as with ``-var``).
    ``fixes``, ``computes``, ``groups``, ``dumps``, ``variables``: role ->
    LAMMPS ID, e.g. ``fixes["sph"]`` (fix sph/solid), ``fixes["flaws"]``,
    ``fixes["damage"]``, ``fixes["hold"]`` (fix setforce of the rod's ends),
    ``computes["state"]`` (compute sph/property/atom with the columns
    ``state_columns``), ``computes["fragatom"]`` / ``computes["fragments"]``
    (computes sph/fragment/atom and sph/fragments); a role the problem lacks
    is absent.  ``commands`` are the LAMMPS commands in the order issued (the
    input script as one ``include``); ``params`` the builder's arguments;
    ``geometry`` the derived sizes (``dx``, lengths, ``natoms_expected``);
    ``types`` atom type -> material name; ``rho0`` atom type -> reference
    density; ``damaged_types`` the damaged species of ``fix sph/damage ...
    convert``; ``cdf`` the (N, fmin, fmax) sample grid of compute
    sph/fragments; ``natoms`` the atom count after the set-up (None when
    built without LAMMPS).
    """

    name: str
    params: dict
    commands: list
    input: str = ""
    input_variables: dict = field(default_factory=dict)
    fixes: dict = field(default_factory=dict)
    computes: dict = field(default_factory=dict)
    groups: dict = field(default_factory=dict)
    dumps: dict = field(default_factory=dict)
    variables: dict = field(default_factory=dict)
    state_columns: tuple = DEFAULT_STATE
    types: dict = field(default_factory=dict)
    rho0: dict = field(default_factory=dict)
    damaged_types: tuple = ()
    matfile: str = ""
    dimension: int = 2
    dx: float = 0.0
    geometry: dict = field(default_factory=dict)
    cdf: tuple | None = None
    natoms: int | None = None

    # IDs of the main styles (None when the problem has none)
    @property
    def solid_id(self):
        return self.fixes.get("sph")

    @property
    def state_id(self):
        return self.computes.get("state")

    @property
    def flaws_id(self):
        return self.fixes.get("flaws")

    @property
    def damage_id(self):
        return self.fixes.get("damage")

    @property
    def fragatom_id(self):
        return self.computes.get("fragatom")

    @property
    def fragments_id(self):
        return self.computes.get("fragments")

    def state_index(self, name):
        """0-based column of ``name`` in the state compute."""
        try:
            return self.state_columns.index(name)
        except ValueError:
            raise KeyError(f"{name!r} is not a column of compute {self.state_id} "
                           f"(columns: {', '.join(self.state_columns)})") from None

    def reference(self, name):
        """LAMMPS reference of a state column, e.g. ``'c_state[1]'`` for rho."""
        k = self.state_index(name)
        return f"c_{self.state_id}" if len(self.state_columns) == 1 else \
            f"c_{self.state_id}[{k + 1}]"

    def cdf_fractions(self):
        """Mass fractions at which compute sph/fragments samples the
        cumulative distribution (its global vector), or None."""
        if self.cdf is None:
            return None
        n, lo, hi = self.cdf
        f = lo * np.exp(np.log(hi / lo) * np.arange(n) / (n - 1))
        f[0], f[-1] = lo, hi
        return f

    def script(self, header=True):
        """The commands as an input script (for ``lmp -in``, also under MPI)."""
        lines = []
        if header:
            args = " ".join(f"{k}={v!r}" for k, v in self.params.items())
            lines.append(f"# sphfailure.problems.{self.name}: {args}")
        lines += self.commands
        return "\n".join(lines) + "\n"

    def write_script(self, path):
        """Write :meth:`script` to ``path``."""
        with open(path, "w") as fh:
            fh.write(self.script())
        return path


# --------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------

def _num(x):
    """Full-precision text of a number for a LAMMPS command."""
    if isinstance(x, (int, np.integer)) and not isinstance(x, bool):
        return str(int(x))
    return repr(float(x))


def _word(v):
    """A LAMMPS word for a variable value; the input scripts substitute the
    values into their commands, where white space would split them."""
    if isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool):
        return _num(v)
    s = os.fspath(v) if hasattr(v, "__fspath__") else str(v)
    if not s or any(c.isspace() for c in s) or any(c in s for c in "\"'$#&"):
        raise ValueError(f"{s!r} cannot be passed to a LAMMPS input script (white space, "
                         "quotes, $, # or & in a name or path)")
    return s


def _lattice_count(lo, hi, dx):
    """Number of points (k + 1/2) dx in [lo, hi] (to rounding)."""
    eps = 1e-9
    return int(np.floor(hi / dx - 0.5 + eps) - np.ceil(lo / dx - 0.5 - eps) + 1)


def _check_positive(**kw):
    for k, v in kw.items():
        if not (v > 0):
            raise ValueError(f"{k} must be > 0, got {v!r}")


class _Builder:
    """Collects the variables, the input script, the outputs and the IDs of
    one problem, and issues them."""

    def __init__(self, name, params, matfile):
        self.matfile = find_material_file(matfile)
        _, _, self.materials = _read(self.matfile, None)
        self.input = example_input(name)
        self.vars = {}
        self.post = []
        self.p = Problem(name=name, params=params, commands=[], input=self.input,
                         matfile=self.matfile)

    def material(self, name):
        if name not in self.materials:
            raise _missing(self.matfile, name, self.materials)
        return self.materials[name]

    def variables(self, **kw):
        self.vars.update(kw)

    def add(self, *cmds):
        self.post.extend(cmds)

    def outputs(self, state, dump, dump_every, thermo, thermo_columns):
        state = tuple(state)
        if not state:
            raise ValueError("state needs at least one sph/property/atom input")
        self.p.state_columns = state
        self.add("compute state all sph/property/atom " + " ".join(state))
        self.p.computes["state"] = "state"
        self.add("thermo_style custom " + " ".join(thermo_columns), f"thermo {int(thermo)}")
        if dump:
            frag = self.p.fragatom_id
            refs = [self.p.reference(n) for n in state]
            self.add(f"dump dump all custom {int(dump_every)} {_word(dump)} id type x y z "
                     "vx vy vz " + " ".join(refs) + (f" c_{frag}" if frag else ""))
            mod = "dump_modify dump sort id time yes format float %.16g"
            for r, n in zip(refs, state):
                mod += f" colname {r} {n}"
            if frag:
                mod += f" colname c_{frag} fragment"
            self.add(mod)
            self.p.dumps["dump"] = "dump"

    def _check_ids(self, lmp):
        """The IDs the Problem names must exist: the example's input defines them."""
        for kind, ids in (("fix", self.p.fixes), ("compute", self.p.computes),
                          ("group", self.p.groups), ("dump", self.p.dumps)):
            for role, ident in ids.items():
                if not lmp.has_id(kind, ident):
                    raise RuntimeError(f"{self.input} defines no {kind} {ident!r} "
                                       f"(the {role} of sphfailure.problems.{self.p.name})")
        for ident in self.p.variables.values():
            if not lmp.has_id("variable", ident):
                raise RuntimeError(f"{self.input} defines no variable {ident!r}")

    def finish(self, target):
        self.vars["setup_only"] = 1
        self.p.input_variables = dict(self.vars)
        pre = [f"variable {k} index {_word(v)}" for k, v in self.vars.items()]
        self.p.commands = pre + [f"include {_word(self.input)}"] + self.post
        lmp = lammps_of(target)
        if lmp is None:
            return self.p
        if isinstance(target, Driver):
            target.problem = self.p
        issue(target, pre)
        run_file(target, self.input)
        issue(target, self.post)
        self._check_ids(lmp)
        self.p.natoms = int(lmp.get_natoms())
        return self.p


def _params(local):
    return {k: v for k, v in local.items() if k not in ("lmp", "b")}


def _fragment_cdf():
    return _models.fragment_cdf_default()


# --------------------------------------------------------------------------
# builders
# --------------------------------------------------------------------------

def tensile_rod(lmp=None, *, nx=100, v0=10.0, seed=4242, strain="pseudoplastic", length=0.20,
                width=0.05, material="steel_304", matfile=None, state=DEFAULT_STATE, dump=None,
                dump_every=1000, thermo=1000):
    """The tensile rod of ``examples/tensile_rod`` (Owen 2005, sec. 3.1): a
    2-D rod of length ``length`` along x (centred at 0) and width ``width``
    along y, ``nx`` particles along the length on a square lattice (``dx =
    length/nx``; ``nx`` even keeps it symmetric), initial velocity ``vx = v0
    x / (length/2)``, the particles within ``2 dx`` of each end held at their
    velocity (fix ``hold``, groups ``lendg``, ``rendg``, ``ends``); Weibull
    flaws (fix ``flaws``, ``seed``) and Grady-Kipp damage (fix ``dmg``,
    ``strain`` = "pseudoplastic" or "stress") converting failed nodes to
    type 2; fragments (computes ``frag``, ``frags``) that the pair style
    keeps apart (``separate frag 50``).

    * ``material``: material block of ``matfile`` (both types);
    * ``state``: inputs of compute ``state`` (sph/property/atom);
    * ``dump``: path of a ``dump custom`` every ``dump_every`` steps (id type
      x y z vx vy vz, the state columns named as in ``state`` and
      ``fragment``, sorted, ``%.16g``); ``thermo``: thermo interval.

    Returns a :class:`Problem` (``geometry``: dx, length, width, nx, ny,
    natoms_expected, v0, h).  ``lmp`` may be a ``lammps.lammps`` instance, a
    :class:`~sphfailure.session.Session` or None (commands only).
    """
    _check_positive(nx=nx, length=length, width=width)
    b = _Builder("tensile_rod", _params(locals()), matfile)
    mat = b.material(material)
    L, W, nx = float(length), float(width), int(nx)
    dx = L / nx
    # lattice points at (k + 1/2) dx in the box, its upper faces included
    # (create_atoms with shrink-wrapped boundaries)
    ncols, ny = _lattice_count(-0.5 * L, 0.5 * L, dx), _lattice_count(0.0, W, dx)
    b.variables(nx=nx, v0=float(v0), seed=int(seed), strain=strain, L=L, W=W,
                matfile=b.matfile, material=material, rho0=mat.rho0)
    p = b.p
    p.dx = dx
    p.types = {1: material, 2: material}
    p.rho0 = {1: mat.rho0, 2: mat.rho0}
    p.damaged_types = (2,)
    p.geometry = dict(dx=dx, length=L, width=W, nx=nx, ny=ny, natoms_expected=ncols * ny,
                      v0=float(v0), h=1.3 * dx)
    p.fixes.update(sph="sph", hold="hold", enforce2d="2d", flaws="flaws", damage="dmg")
    p.computes.update(fragatom="frag", fragments="frags")
    p.groups.update(left="lendg", right="rendg", ends="ends")
    p.variables["vx0"] = "vx0"
    p.cdf = _fragment_cdf()
    b.outputs(state, dump, dump_every, thermo,
              ("step", "time", "dt", "ke", "pe", "f_dmg[1]", "f_dmg[2]", "f_dmg[3]", "c_frags"))
    return b.finish(lmp)


def tensile_disk(lmp=None, *, data="disk.data", nr=50, v0=100.0, radius=0.1, seed=2005,
                 strain="stress", material="steel_304", matfile=None, state=DEFAULT_STATE,
                 dump=None, dump_every=1000, thermo=50):
    """The tensile disk of ``examples/tensile_disk`` (Owen 2005, sec. 3.2): a
    2-D disk of radius ``radius`` centred at the origin, made of the node
    rings of :func:`disk_nodes` (``nr`` rings, ``dx = radius/nr``), expanding
    radially with ``v = v0 r / radius``; free surface all around; Weibull
    flaws (``seed``), Grady-Kipp damage (``strain``) converting failed nodes
    to type 2, fragments kept apart as in :func:`tensile_rod`.  The nodes are
    written to the data file ``data`` (:func:`write_disk_data`, masses ``rho0
    dx^2`` of ``material``), which the input script reads.  Output keywords
    as :func:`tensile_rod`.  ``geometry``: dx, radius, nr,
    natoms_expected, v0, h.
    """
    _check_positive(nr=nr, radius=radius)
    b = _Builder("tensile_disk", _params(locals()), matfile)
    mat = b.material(material)
    R, nr = float(radius), int(nr)
    data = os.path.abspath(os.fspath(data))
    n = write_disk_data(data, nr, R, v0, mat.rho0)
    dx = R / nr
    b.variables(data=data, dr=dx, seed=int(seed), strain=strain, matfile=b.matfile,
                material=material)
    p = b.p
    p.dx = dx
    p.types = {1: material, 2: material}
    p.rho0 = {1: mat.rho0, 2: mat.rho0}
    p.damaged_types = (2,)
    p.geometry = dict(dx=dx, radius=R, nr=nr, v0=float(v0), h=1.3 * dx, natoms_expected=n,
                      data=data)
    p.fixes.update(sph="sph", enforce2d="2d", flaws="flaws", damage="dmg")
    p.computes.update(fragatom="frag", fragments="frags")
    p.cdf = _fragment_cdf()
    b.outputs(state, dump, dump_every, thermo,
              ("step", "time", "dt", "ke", "pe", "f_dmg[1]", "f_dmg[2]", "f_dmg[3]", "c_frags"))
    return b.finish(lmp)


def flyer_plate(lmp=None, *, v0=400.0, flyer="copper", target="copper", dx=2.0e-5,
                tflyer=2.0e-3, ttarget=5.0e-3, ny=6, matfile=None, state=DEFAULT_STATE,
                dump=None, dump_every=1000, thermo=200):
    """The planar plate impact of ``examples/flyer_plate``: a flyer of
    thickness ``tflyer`` (type 1, material ``flyer``, x in [-tflyer -
    dx/2, -dx/2]) at ``vx = v0`` hits a target of thickness ``ttarget`` at
    rest (type 2, material ``target``, x in [0, ttarget]); ``ny`` particles
    across the periodic y direction.  Groups ``flyer``, ``target`` and
    ``rear`` (the last ``2 dx`` of the target); compute ``vrear`` (mean vx of
    ``rear``: the free-surface velocity, also in thermo).  Output keywords
    as :func:`tensile_rod`.
    """
    _check_positive(dx=dx, tflyer=tflyer, ttarget=ttarget, ny=ny)
    b = _Builder("flyer_plate", _params(locals()), matfile)
    mf, mt = b.material(flyer), b.material(target)
    dx, ny = float(dx), int(ny)
    b.variables(v0=float(v0), dx=dx, tflyer=float(tflyer), ttarget=float(ttarget), ny=ny,
                matfile=b.matfile, flyer=flyer, target=target, rho_f=mf.rho0, rho_t=mt.rho0)
    p = b.p
    p.dx = dx
    p.types = {1: flyer, 2: target}
    p.rho0 = {1: mf.rho0, 2: mt.rho0}
    p.geometry = dict(dx=dx, tflyer=float(tflyer), ttarget=float(ttarget), ny=ny, gap=0.5 * dx,
                      v0=float(v0), h=1.3 * dx,
                      natoms_expected=ny * (int(round(tflyer / dx)) + int(round(ttarget / dx))))
    p.fixes.update(sph="sph", enforce2d="2d")
    p.computes["vrear"] = "vrear"
    p.groups.update(flyer="flyer", target="target", rear="rear")
    b.outputs(state, dump, dump_every, thermo, ("step", "time", "dt", "ke", "pe", "c_vrear"))
    return b.finish(lmp)


#: builder by name (for :func:`build`)
BUILDERS = {"tensile_rod": tensile_rod, "tensile_disk": tensile_disk, "flyer_plate": flyer_plate}


def build(target, name, **params):
    """Run the builder named ``name`` (a key of :data:`BUILDERS`) on
    ``target`` with ``params``; :class:`ValueError` for an unknown name."""
    try:
        builder = BUILDERS[name]
    except KeyError:
        raise ValueError(f"unknown problem {name!r} (known: {', '.join(BUILDERS)})") from None
    return builder(target, **params)
