"""Offline fragment analysis of SPH-FAILURE snapshots.

Fragments (Owen 2005, section 2.1): the sets of *undamaged* nodes that are
continuously connected.  Two undamaged nodes i, j are linked when

    |x_i - x_j| < link * eta_max * (h_i + h_j) / 2      (default), or
    |x_i - x_j| < length                                (fixed link length),

(strict inequality, the kernel support of SPH-FAILURE being ``eta_max * h``,
``eta_max`` that of the C++ kernel, :func:`kernel_eta_max`); a fragment is a connected component of that graph
(friends-of-friends), found with :class:`scipy.spatial.cKDTree` and
:func:`scipy.sparse.csgraph.connected_components`.  A node is *failed*
(damaged, "dust") when ``damage >= threshold`` or its type is one of
``damaged_types``.

Conventions shared with the C++ ``compute sph/fragment/atom``: the fragment
id is the smallest atom id in the fragment; failed nodes get id 0; the
default threshold and kernel support are the C++ values, read from the
plugin's model layer (``sphfailure._models``), so that the two cannot differ.

Positions are used as they are: periodic images are not considered
(fragmentation runs use non-periodic, shrink-wrapped boundaries).

Main entry points:

* :func:`fragment_ids` -- per-node fragment id from arrays;
* :func:`fragment_table` -- per-fragment properties from per-node arrays;
* :func:`analyse_frame` -- both from a :class:`~sphfailure.dumps.Frame`;
* :func:`cumulative_mass_distribution` -- Owen's cumulative fragment mass
  distribution, failed nodes counted as individual fragments;
* :func:`fragment_linear_size`, :func:`mass_weighted_mean` -- fragment sizes
  to compare with the Grady-Kipp most probable size;
* :func:`probe_velocity`, :func:`probe_histories` -- VISAR-like mean radial
  velocity of the outer surface of an expanding tube.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass, field

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from . import _models
from .dumps import DumpColumnError, positions as frame_positions, velocities as frame_velocities

__all__ = [
    "DEFAULT_THRESHOLD",
    "DEFAULT_ETA_MAX",
    "kernel_eta_max",
    "COLUMN_ALIASES",
    "FragmentTable",
    "failed_mask",
    "fragment_ids",
    "fragment_table",
    "analyse_frame",
    "cumulative_mass_distribution",
    "fragment_linear_size",
    "mass_weighted_mean",
    "probe_velocity",
    "ProbeHistory",
    "probe_histories",
]

#: nodes with damage >= DEFAULT_THRESHOLD are failed: the default of the C++
#: compute sph/fragment/atom (0.99: practically no tensile strength is left)
DEFAULT_THRESHOLD = _models.fragment_default_threshold()

#: a failed node blocks the line of sight of the pairs that pass it closer than
#: CRACK_BLOCK_RADIUS times its spacing (m/rho)^(1/d): the criterion of
#: pair_style sph/solid ``cracks visibility`` (``SPHFailure::kCrackBlockRadius``)
CRACK_BLOCK_RADIUS = _models.crack_block_radius()


def kernel_eta_max(kernel="cubic", dimension=3):
    """Kernel support in units of h of the pair sph/solid kernel ``kernel``
    (``SPHFailure::Kernel::eta_max()``)."""
    return _models.kernel_eta_max(kernel, dimension)


#: kernel support in units of h of the default kernel of pair sph/solid (cubic)
DEFAULT_ETA_MAX = kernel_eta_max("cubic")

#: names looked up (in order) when a column is given as ``"auto"``
COLUMN_ALIASES = {
    "damage": ("damage", "D", "d_damage", "f_damage", "c_damage"),
    "h": ("h", "sph_h", "c_h"),
    "rho": ("rho", "density", "c_rho"),
    "mass": ("mass",),
    "vol": ("vol", "volume", "c_vol"),
    "type": ("type",),
}


# --------------------------------------------------------------------------
# Fragment identification
# --------------------------------------------------------------------------

def failed_mask(n, damage=None, types=None, threshold=DEFAULT_THRESHOLD, damaged_types=()):
    """Boolean mask of failed nodes: ``damage >= threshold`` or type in ``damaged_types``."""
    failed = np.zeros(n, dtype=bool)
    if damage is not None:
        damage = np.asarray(damage, dtype=float)
        if damage.shape != (n,):
            raise ValueError(f"damage has shape {damage.shape}, expected ({n},)")
        failed |= ~(damage < threshold)  # NaN damage counts as failed
    if damaged_types is not None and len(damaged_types):
        if types is None:
            raise ValueError("damaged_types given but no per-node types")
        failed |= np.isin(np.asarray(types), np.asarray(list(damaged_types)))
    return failed


def _links(pos, h=None, link=1.0, eta_max=DEFAULT_ETA_MAX, length=None):
    """(i, j) index arrays of linked pairs (i < j) among ``pos``."""
    n = len(pos)
    if n < 2:
        return np.zeros(0, dtype=np.intp), np.zeros(0, dtype=np.intp)
    tree = cKDTree(pos)
    if length is not None:
        length = float(length)
        if not length > 0:
            raise ValueError(f"link length must be > 0, got {length}")
        pairs = tree.query_pairs(length, output_type="ndarray")
        if len(pairs) == 0:
            return pairs[:, 0], pairs[:, 1]
        d = np.linalg.norm(pos[pairs[:, 0]] - pos[pairs[:, 1]], axis=1)
        pairs = pairs[d < length]
        return pairs[:, 0], pairs[:, 1]
    if h is None:
        raise ValueError("either per-node smoothing lengths h or a fixed link length is needed")
    h = np.asarray(h, dtype=float)
    if h.shape != (n,):
        raise ValueError(f"h has shape {h.shape}, expected ({n},)")
    if not np.all(h > 0):
        raise ValueError("smoothing lengths must be > 0")
    scale = float(link) * float(eta_max)
    if not scale > 0:
        raise ValueError("link and eta_max must be > 0")
    pairs = tree.query_pairs(scale * float(h.max()), output_type="ndarray")
    if len(pairs) == 0:
        return pairs[:, 0], pairs[:, 1]
    i, j = pairs[:, 0], pairs[:, 1]
    d = np.linalg.norm(pos[i] - pos[j], axis=1)
    keep = d < scale * 0.5 * (h[i] + h[j])
    return i[keep], j[keep]


def _blocked(pos, i, j, crack_pos, crack_radius):
    """Mask of the links (i, j) whose line of sight crosses a crack node: its
    projection on the segment lies inside it and its distance from the
    segment is below its blocking radius, :data:`CRACK_BLOCK_RADIUS` times
    its spacing (the visibility criterion of pair_style sph/solid
    ``cracks visibility``)."""
    blocked = np.zeros(len(i), dtype=bool)
    if len(i) == 0 or len(crack_pos) == 0:
        return blocked
    tree = cKDTree(crack_pos)
    mid = 0.5 * (pos[i] + pos[j])
    reach = 0.5 * np.linalg.norm(pos[j] - pos[i], axis=1) + crack_radius.max()
    for k, near in enumerate(tree.query_ball_point(mid, reach)):
        if not near:
            continue
        s = pos[j[k]] - pos[i[k]]
        r2 = s @ s
        a = crack_pos[near] - pos[i[k]]
        t = a @ s
        inside = (t > 0.0) & (t < r2)
        perp2 = np.einsum("ij,ij->i", a, a) * r2 - t * t
        if np.any(inside & (perp2 < crack_radius[near] ** 2 * r2)):
            blocked[k] = True
    return blocked


def fragment_ids(pos, ids=None, h=None, damage=None, types=None, threshold=DEFAULT_THRESHOLD,
                 damaged_types=(), link=1.0, eta_max=DEFAULT_ETA_MAX, length=None,
                 visibility=False, volumes=None, prior=None):
    """Fragment id of every node (smallest atom id of its fragment, 0 = failed).

    Parameters
    ----------
    pos : (N, 3) or (N, 2) array
        Positions.
    ids : (N,) int array, optional
        Atom ids (default ``1..N``); must be > 0.
    h : (N,) array, optional
        Smoothing lengths (needed unless ``length`` is given).
    damage, types : (N,) arrays, optional
        Scalar damage and atom types, see :func:`failed_mask`.
    threshold : float
        Nodes with ``damage >= threshold`` are failed.
    damaged_types : sequence of int
        Types whose nodes are always failed (e.g. a damaged-material species).
    link, eta_max : float
        Link length factor: linked when ``r < link * eta_max * (h_i + h_j)/2``.
    length : float, optional
        Fixed link length instead (``r < length``).
    visibility : bool
        No link whose line of sight crosses a failed node (as compute
        sph/fragment/atom does where pair_style sph/solid cuts pairs across
        cracks, its default with a damage fix); needs ``volumes``.
    volumes : (N,) array, optional
        Per-node volumes m/rho, for the spacing of failed nodes.
    prior : (N,) array, optional
        Fragment IDs of an earlier identification that fragments may only
        split from (pair_style sph/solid ``separate``; compute sph/property/atom
        ``fragment``): no link between nodes of different prior IDs.
    """
    pos = np.asarray(pos, dtype=float)
    if pos.ndim != 2:
        raise ValueError("pos must be an (N, dim) array")
    n = len(pos)
    ids = np.arange(1, n + 1, dtype=np.int64) if ids is None else np.asarray(ids, dtype=np.int64)
    if ids.shape != (n,):
        raise ValueError(f"ids has shape {ids.shape}, expected ({n},)")
    if n and ids.min() <= 0:
        raise ValueError("atom ids must be > 0 (0 marks failed nodes)")
    failed = failed_mask(n, damage, types, threshold, damaged_types)
    keep = np.flatnonzero(~failed)
    out = np.zeros(n, dtype=np.int64)
    if len(keep) == 0:
        return out
    sub_h = None if h is None else np.asarray(h, dtype=float)[keep]
    i, j = _links(pos[keep], sub_h, link, eta_max, length)
    if prior is not None:
        prior = np.asarray(prior)[keep]
        same = prior[i] == prior[j]
        i, j = i[same], j[same]
    if visibility:
        if volumes is None:
            raise ValueError("visibility needs the per-node volumes (m/rho)")
        volumes = np.asarray(volumes, dtype=float)
        crack = np.flatnonzero(failed)
        dim = pos.shape[1] if pos.shape[1] < 3 or np.ptp(pos[:, 2]) > 0 else 2
        radius = CRACK_BLOCK_RADIUS * volumes[crack] ** (1.0 / dim)
        cut = _blocked(pos[keep], i, j, pos[crack], radius)
        i, j = i[~cut], j[~cut]
    m = len(keep)
    graph = coo_matrix((np.ones(len(i), dtype=np.int8), (i, j)), shape=(m, m))
    ncomp, labels = connected_components(graph, directed=False)
    minid = np.full(ncomp, np.iinfo(np.int64).max, dtype=np.int64)
    np.minimum.at(minid, labels, ids[keep])
    out[keep] = minid[labels]
    return out


# --------------------------------------------------------------------------
# Fragment table
# --------------------------------------------------------------------------

@dataclass
class FragmentTable:
    """Per-fragment properties, sorted by mass (descending; ties by id).

    Arrays (length ``n`` = number of fragments): ``id`` (smallest atom id),
    ``mass``, ``count`` (nodes), ``com`` (n, 3) centre of mass, ``vcom``
    (n, 3) centre-of-mass velocity (NaN without velocities), ``volume``
    (sum of m/rho or of per-node volumes; NaN when neither is known),
    ``extents`` (n, 3): square roots of the eigenvalues of the mass-weighted
    shape tensor ``sum m (x - com)(x - com)^T / M``, largest first (the RMS
    extent along the principal axes: ``L/sqrt(12)`` for a uniform bar of
    length L).

    Failed nodes: ``failed_masses`` holds their individual masses,
    ``n_failed`` / ``failed_mass`` their number / total; ``total_mass`` is the
    mass of all nodes.  ``step``/``time`` describe the frame when known.
    """

    id: np.ndarray
    mass: np.ndarray
    count: np.ndarray
    com: np.ndarray
    vcom: np.ndarray
    volume: np.ndarray
    extents: np.ndarray
    failed_masses: np.ndarray
    total_mass: float
    step: int | None = None
    time: float | None = None
    params: dict = field(default_factory=dict)

    COLUMNS = ("id", "mass", "count", "com_x", "com_y", "com_z", "vcom_x", "vcom_y", "vcom_z",
               "volume", "density", "extent_1", "extent_2", "extent_3")

    def __len__(self):
        return len(self.id)

    @property
    def n_failed(self):
        return int(len(self.failed_masses))

    @property
    def failed_mass(self):
        return float(np.sum(self.failed_masses))

    @property
    def fragment_mass(self):
        return float(np.sum(self.mass))

    @property
    def density(self):
        with np.errstate(invalid="ignore", divide="ignore"):
            return self.mass / self.volume

    def cumulative_mass_distribution(self, total_mass=None, include_failed=True):
        """See :func:`cumulative_mass_distribution`."""
        return cumulative_mass_distribution(self.mass, self.failed_masses if include_failed
                                            else (), total_mass=total_mass)

    def rows(self):
        """One tuple per fragment in :attr:`COLUMNS` order."""
        dens = self.density
        for k in range(len(self)):
            yield (int(self.id[k]), float(self.mass[k]), int(self.count[k]),
                   *map(float, self.com[k]), *map(float, self.vcom[k]), float(self.volume[k]),
                   float(dens[k]), *map(float, self.extents[k]))

    def to_csv(self, path_or_file=None):
        """Write the table as CSV: a header line of :attr:`COLUMNS`, then ``#``
        comment lines (step, time, totals, parameters), then one row per fragment.
        Reads back with ``numpy.genfromtxt(path, delimiter=",", names=True)`` or
        ``pandas.read_csv(path, comment="#")``.  Returns the text when
        ``path_or_file`` is None."""
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(self.COLUMNS)
        buf.write(f"# sphfailure fragment table: step {self.step if self.step is not None else ''}"
                  f" time {self.time if self.time is not None else ''}\n")
        buf.write(f"# fragments {len(self)} fragment_mass {self.fragment_mass!r} failed_nodes "
                  f"{self.n_failed} failed_mass {self.failed_mass!r} total_mass "
                  f"{self.total_mass!r}\n")
        if self.params:
            buf.write("# " + " ".join(f"{k} {v if v != '' else '-'}"
                                      for k, v in self.params.items()) + "\n")
        for r in self.rows():
            w.writerow([repr(v) if isinstance(v, float) else v for v in r])
        text = buf.getvalue()
        if path_or_file is None:
            return text
        if hasattr(path_or_file, "write"):
            path_or_file.write(text)
        else:
            with open(path_or_file, "w") as fh:
                fh.write(text)
        return None

    def format(self, max_rows=20):
        """Human-readable summary table."""
        lines = [f"{len(self)} fragments, {self.n_failed} failed nodes; mass: fragments "
                 f"{self.fragment_mass:.6g}, failed {self.failed_mass:.6g}, total "
                 f"{self.total_mass:.6g}",
                 f"{'id':>10} {'mass':>12} {'count':>8} {'com_x':>11} {'com_y':>11} "
                 f"{'com_z':>11} {'|vcom|':>10} {'extent_1':>10}"]
        for k in range(min(len(self), max_rows)):
            lines.append(f"{self.id[k]:>10d} {self.mass[k]:>12.6g} {self.count[k]:>8d} "
                         f"{self.com[k, 0]:>11.4g} {self.com[k, 1]:>11.4g} {self.com[k, 2]:>11.4g}"
                         f" {np.linalg.norm(self.vcom[k]):>10.4g} {self.extents[k, 0]:>10.4g}")
        if len(self) > max_rows:
            lines.append(f"... {len(self) - max_rows} more")
        return "\n".join(lines)


def fragment_table(frag, mass, pos, vel=None, rho=None, vol=None, step=None, time=None,
                   params=None):
    """Per-fragment properties from per-node fragment ids (0 = failed).

    ``mass`` (N,) per-node masses (scalar: the same for every node); ``pos``
    (N, dim); ``vel`` (N, dim) optional; ``vol`` per-node volumes, or ``rho``
    per-node densities (volume = m/rho); neither gives NaN volumes.
    """
    frag = np.asarray(frag, dtype=np.int64)
    n = len(frag)
    pos = np.asarray(pos, dtype=float)
    if pos.ndim != 2 or len(pos) != n:
        raise ValueError("pos must be an (N, dim) array matching the fragment ids")
    if pos.shape[1] < 3:
        pos = np.column_stack([pos, np.zeros((n, 3 - pos.shape[1]))])
    mass = np.broadcast_to(np.asarray(mass, dtype=float), (n,))
    if vel is not None:
        vel = np.asarray(vel, dtype=float)
        if vel.shape[1] < 3:
            vel = np.column_stack([vel, np.zeros((n, 3 - vel.shape[1]))])
    if vol is not None:
        nvol = np.broadcast_to(np.asarray(vol, dtype=float), (n,))
    elif rho is not None:
        with np.errstate(divide="ignore", invalid="ignore"):
            nvol = mass / np.broadcast_to(np.asarray(rho, dtype=float), (n,))
    else:
        nvol = None

    good = frag > 0
    fid, inv = np.unique(frag[good], return_inverse=True)
    nf = len(fid)
    m = mass[good]
    M = np.bincount(inv, weights=m, minlength=nf)
    count = np.bincount(inv, minlength=nf).astype(np.int64)
    with np.errstate(invalid="ignore", divide="ignore"):
        com = np.column_stack([np.bincount(inv, weights=m * pos[good, d], minlength=nf)
                               for d in range(3)]) / M[:, None]
        if vel is not None:
            vcom = np.column_stack([np.bincount(inv, weights=m * vel[good, d], minlength=nf)
                                    for d in range(3)]) / M[:, None]
        else:
            vcom = np.full((nf, 3), np.nan)
        dx = pos[good] - com[inv]
        S = np.empty((nf, 3, 3))
        for a in range(3):
            for b in range(a, 3):
                S[:, a, b] = S[:, b, a] = np.bincount(inv, weights=m * dx[:, a] * dx[:, b],
                                                      minlength=nf) / M
    ev = np.linalg.eigvalsh(S) if nf else np.zeros((0, 3))
    extents = np.sqrt(np.clip(ev[:, ::-1], 0.0, None))
    if nvol is not None:
        volume = np.bincount(inv, weights=nvol[good], minlength=nf)
    else:
        volume = np.full(nf, np.nan)
    order = np.lexsort((fid, -M))
    return FragmentTable(fid[order], M[order], count[order], com[order], vcom[order],
                         volume[order], extents[order], np.array(mass[~good], dtype=float),
                         float(np.sum(mass)), step, time, dict(params or {}))


_ROLE_HINT = {
    "h": "needed for the link length: name the smoothing-length column (CLI: --h COL) or use "
         "a fixed link length (--length)",
    "mass": "needed for the fragment masses: name the mass column (CLI: --mass COL) or give "
            "a default mass per node (--default-mass)",
}


def _resolve(frame, name, role, required):
    """Column name in frame for ``role`` ('auto' = aliases, None = unused)."""
    if name is None:
        return None
    if name == "auto":
        found = frame.first_of(*COLUMN_ALIASES[role]) if hasattr(frame, "first_of") else \
            next((a for a in COLUMN_ALIASES[role] if a in frame), None)
        if found is None and required:
            raise DumpColumnError(getattr(frame, "path", "<frame>"), COLUMN_ALIASES[role][0],
                                  getattr(frame, "columns", tuple(frame)),
                                  _ROLE_HINT.get(role, f"needed for the {role}"))
        return found
    if name not in frame:
        raise DumpColumnError(getattr(frame, "path", "<frame>"), name,
                              getattr(frame, "columns", tuple(frame)), f"given for the {role}")
    return name


def analyse_frame(frame, damage="auto", h="auto", rho="auto", mass="auto", vol=None,
                  threshold=DEFAULT_THRESHOLD, damaged_types=(), link=1.0,
                  eta_max=DEFAULT_ETA_MAX, length=None, default_mass=None, visibility=False,
                  prior=None):
    """Fragment ids and :class:`FragmentTable` of one dump frame.

    Column arguments name the dump columns to use; ``"auto"`` looks up
    :data:`COLUMN_ALIASES` (``damage``, ``h``, ``rho``, ``mass``...) and
    ``None`` means "not available".  An explicitly named column that is
    absent raises :class:`~sphfailure.dumps.DumpColumnError`.

    * ``damage``: without a damage column only ``damaged_types`` mark failed
      nodes.
    * ``h``: needed unless a fixed ``length`` is given.
    * ``mass``: without a mass column every node gets ``default_mass``
      (error when that is None as well).
    * ``vol`` / ``rho``: per-node volume, or density for m/rho.
    * ``visibility``, ``prior`` (a column name): see :func:`fragment_ids`.

    Returns ``(frag_ids, table)``; ``frag_ids`` is aligned with the frame's
    (id-sorted) rows.
    """
    pos = frame_positions(frame)
    n = len(pos)
    ids = frame["id"] if "id" in frame else np.arange(1, n + 1, dtype=np.int64)
    dcol = _resolve(frame, damage, "damage", False)
    hcol = None if length is not None and h == "auto" else _resolve(frame, h, "h",
                                                                     length is None)
    rcol = _resolve(frame, rho, "rho", False)
    vcol = _resolve(frame, vol, "vol", False)
    mcol = _resolve(frame, mass, "mass", default_mass is None)
    tcol = "type" if "type" in frame else None
    if damaged_types and tcol is None:
        raise DumpColumnError(getattr(frame, "path", "<frame>"), "type",
                              getattr(frame, "columns", tuple(frame)),
                              "needed for damaged_types")
    m = frame[mcol] if mcol else np.full(n, float(default_mass))
    volumes = None
    if visibility:
        if vcol:
            volumes = frame[vcol]
        elif rcol:
            volumes = m / frame[rcol]
        else:
            raise ValueError("visibility needs a volume or density column")
    frag = fragment_ids(pos, ids, frame[hcol] if hcol else None,
                        frame[dcol] if dcol else None, frame[tcol] if tcol else None,
                        threshold, damaged_types, link, eta_max, length, visibility=visibility,
                        volumes=volumes, prior=frame[prior] if prior else None)
    params = {"threshold": threshold, "damage": dcol or "", "link": link, "eta_max": eta_max,
              "length": length if length is not None else "",
              "damaged_types": " ".join(str(t) for t in damaged_types)}
    table = fragment_table(frag, m, pos, frame_velocities(frame, required=False),
                           rho=frame[rcol] if rcol else None, vol=frame[vcol] if vcol else None,
                           step=getattr(frame, "step", None), time=getattr(frame, "time", None),
                           params=params)
    return frag, table


# --------------------------------------------------------------------------
# Cumulative mass distribution
# --------------------------------------------------------------------------

def cumulative_mass_distribution(fragment_masses, failed_masses=(), total_mass=None):
    """Cumulative fragment mass distribution (Owen 2005, figs. 7, 10, 16).

    ``F(m)`` = (mass contained in fragments of mass <= m) / ``total_mass``,
    every failed node counted as an individual fragment of its own mass.

    Returns ``(m, F)``: the distinct fragment masses in increasing order and
    ``F`` at each of them (so ``F`` is non-decreasing and ``F[-1] == 1`` when
    ``total_mass`` is the default, the sum of all masses; pass the initial
    mass of the body to normalise by it instead).  Plot it as a step
    function (``where="post"``).
    """
    masses = np.concatenate([np.ravel(np.asarray(fragment_masses, dtype=float)),
                             np.ravel(np.asarray(failed_masses, dtype=float))])
    if np.any(masses < 0) or not np.all(np.isfinite(masses)):
        raise ValueError("fragment masses must be finite and >= 0")
    if len(masses) == 0:
        return np.zeros(0), np.zeros(0)
    masses.sort()
    csum = np.cumsum(masses)
    total = csum[-1] if total_mass is None else float(total_mass)
    if not total > 0:
        raise ValueError("total mass must be > 0")
    # last index of each distinct mass value
    last = np.flatnonzero(np.append(masses[1:] != masses[:-1], True))
    return masses[last], csum[last] / total


# --------------------------------------------------------------------------
# Fragment sizes
# --------------------------------------------------------------------------

def fragment_linear_size(volumes, dimension=3, width=None):
    """Linear size of fragments from their volumes (areas in 2-D).

    The Grady-Kipp size L (Grady & Kipp 1980; Owen 2005 eq. 7) is the linear
    dimension of a fragment: a fragment of a body much wider than L has a
    volume of order L^d.  A fragment of a bar of width ``width`` that is
    longer than the bar is wide spans the bar, and its size is then the
    spacing of the cracks along the bar, volume / width^(d-1).  So

        s = V^(1/d)                 if V < width^d   (or width is None),
        s = V / width^(d-1)         otherwise,

    which is continuous at V = width^d.  ``volumes`` are per unit depth in
    2-D (areas).  Returns an array of sizes, same shape as ``volumes``.
    """
    if dimension not in (1, 2, 3):
        raise ValueError(f"dimension must be 1, 2 or 3, not {dimension!r}")
    v = np.asarray(volumes, dtype=float)
    if np.any(v < 0) or not np.all(np.isfinite(v)):
        raise ValueError("fragment volumes must be finite and >= 0")
    if width is not None and not width > 0:
        raise ValueError(f"width must be > 0, not {width!r}")
    compact = v ** (1.0 / dimension)
    if width is None or dimension == 1:
        return compact
    slab = v / width ** (dimension - 1)
    return np.where(v < width ** dimension, compact, slab)


def mass_weighted_mean(values, masses):
    """Mass-weighted mean sum(m_i v_i) / sum(m_i): the mean over the material
    of the value of the fragment each piece of mass belongs to (insensitive
    to small chips, no size threshold needed).  NaN when there is no mass."""
    v = np.asarray(values, dtype=float)
    m = np.asarray(masses, dtype=float)
    if v.shape != m.shape:
        raise ValueError(f"values and masses differ in shape: {v.shape} vs {m.shape}")
    if np.any(m < 0):
        raise ValueError("masses must be >= 0")
    total = m.sum()
    return float((m * v).sum() / total) if total > 0 else float("nan")


# --------------------------------------------------------------------------
# Expanding-tube probes
# --------------------------------------------------------------------------

def _radial(frame, axis):
    pos = frame_positions(frame)
    vel = frame_velocities(frame, required=True)
    dx = pos[:, 0] - axis[0]
    dy = pos[:, 1] - axis[1]
    r = np.hypot(dx, dy)
    with np.errstate(invalid="ignore", divide="ignore"):
        vr = np.where(r > 0, (dx * vel[:, 0] + dy * vel[:, 1]) / r, 0.0)
    return pos[:, 2], r, vr


def _band(z, r, zp, dz, dr, r_out, mask):
    inband = mask & (np.abs(z - zp) < dz)
    if r_out is None:
        if not np.any(inband):
            return inband, np.nan
        r_out = float(r[inband].max())
    return inband & (r > r_out - dr), r_out


def probe_velocity(frame, z_probe, dz, dr, r_out=None, axis=(0.0, 0.0), types=None):
    """Mean radial velocity of the outer surface of a tube (axis along z).

    Selects nodes with ``|z - z_probe| < dz`` and ``r > r_out - dr`` (``r``
    the distance to the axis through ``axis = (x0, y0)``; ``r_out`` default:
    the largest ``r`` in the band in this frame), optionally only of
    ``types``.  Returns ``(mean v_r, number of nodes, their ids)``; the mean
    is NaN when no node is selected.
    """
    z, r, vr = _radial(frame, axis)
    mask = np.ones(len(z), dtype=bool)
    if types is not None:
        mask &= np.isin(frame.column("type") if hasattr(frame, "column") else frame["type"],
                        list(types))
    sel, _ = _band(z, r, z_probe, dz, dr, r_out, mask)
    ids = frame["id"] if "id" in frame else np.arange(1, len(z) + 1)
    n = int(sel.sum())
    return (float(vr[sel].mean()) if n else float("nan")), n, ids[sel]


@dataclass
class ProbeHistory:
    """Probe time histories: ``vr[k, p]`` = mean radial velocity at frame k, probe p;
    ``count[k, p]`` the number of nodes averaged.  :meth:`to_csv` writes a header line
    ``step,time,vr_z<z>...,n_z<z>...``, one ``#`` comment line, then one row per frame."""

    z: np.ndarray
    step: np.ndarray
    time: np.ndarray
    vr: np.ndarray
    count: np.ndarray
    select: str

    def to_csv(self, path_or_file=None):
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(["step", "time"] + [f"vr_z{z:g}" for z in self.z]
                   + [f"n_z{z:g}" for z in self.z])
        buf.write(f"# sphfailure probe velocities (mean radial velocity of the outer surface),"
                  f" selection {self.select}; probes at z = "
                  + " ".join(repr(float(z)) for z in self.z) + "\n")
        for k in range(len(self.step)):
            w.writerow([int(self.step[k]), repr(float(self.time[k]))]
                       + [repr(float(v)) for v in self.vr[k]] + [int(c) for c in self.count[k]])
        text = buf.getvalue()
        if path_or_file is None:
            return text
        if hasattr(path_or_file, "write"):
            path_or_file.write(text)
        else:
            with open(path_or_file, "w") as fh:
                fh.write(text)
        return None


def probe_histories(frames, z_probes, dz, dr, r_out=None, axis=(0.0, 0.0), types=None,
                    select="initial", progress=None):
    """Probe velocities over a sequence of frames.

    ``frames``: iterable of frames or of ``(step, frame)`` pairs (e.g. a
    :class:`~sphfailure.dumps.LammpsDump`).  ``select="initial"`` picks the
    surface nodes of each probe in the first frame and follows them by atom id
    (a Lagrangian probe, insensitive to debris flying off later);
    ``select="current"`` re-selects the band in every frame.  ``progress``:
    optional callable ``progress(k, step)`` called after each frame.
    """
    if select not in ("initial", "current"):
        raise ValueError("select must be 'initial' or 'current'")
    z_probes = np.atleast_1d(np.asarray(z_probes, dtype=float))
    steps, times, vrs, counts = [], [], [], []
    chosen = None
    for k, item in enumerate(frames):
        frame = item[1] if isinstance(item, tuple) else item
        z, r, vr = _radial(frame, axis)
        ids = frame["id"] if "id" in frame else np.arange(1, len(z) + 1)
        mask = np.ones(len(z), dtype=bool)
        if types is not None:
            mask &= np.isin(frame["type"], list(types))
        row_v, row_n = [], []
        if select == "initial" and chosen is None:
            chosen = [ids[_band(z, r, zp, dz, dr, r_out, mask)[0]] for zp in z_probes]
        for p, zp in enumerate(z_probes):
            if select == "initial":
                sel = np.isin(ids, chosen[p])
            else:
                sel = _band(z, r, zp, dz, dr, r_out, mask)[0]
            nsel = int(sel.sum())
            row_v.append(float(vr[sel].mean()) if nsel else np.nan)
            row_n.append(nsel)
        steps.append(getattr(frame, "step", k))
        t = getattr(frame, "time", None)
        times.append(np.nan if t is None else t)
        vrs.append(row_v)
        counts.append(row_n)
        if progress is not None:
            progress(k, steps[-1])
    return ProbeHistory(z_probes, np.array(steps, dtype=np.int64), np.array(times, dtype=float),
                        np.array(vrs, dtype=float).reshape(-1, len(z_probes)),
                        np.array(counts, dtype=np.int64).reshape(-1, len(z_probes)), select)
