"""compute sph/fragment/atom and compute sph/fragments.

Fragment IDs are checked against a reference connected-components labelling
computed here from the dumped positions (scipy), on known configurations
(separated blocks, a chain with a gap, damaged bands, periodic wrap, random
percolation clusters), for 1 and 2 MPI ranks and for shuffled atom IDs.  The
fragment table and the cumulative mass distribution are checked against hand
sums over the dumped atoms.
"""

import os
import random
import re

import numpy as np
import pytest
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from sphfailure import fragments
from sphfailure.dumps import read_frame
from sphtest import DATA, expect_error, run_lammps

MAT = os.path.join(DATA, "fragments_steel.sphmat")
DX = 1.0e-3           # lattice spacing
MASS = 7.85e-3        # per atom
RHO0 = 7850.0
H = 1.2e-3            # link distance 2 h = 2.4 dx: neighbours up to one missing node apart

RANKS = [1, 2]


def header(box="-5 45 -5 15", ntypes=2, boundary="f f p"):
    return f"""units si
dimension 2
boundary {boundary}
atom_style atomic
atom_modify map array
lattice sq {DX} origin 0.5 0.5 0
region box block {box} -0.5 0.5
create_box {ntypes} box
"""


def sph(ntypes=2, fix_extra=""):
    return f"""mass * {MASS}
pair_style sph/solid
pair_coeff * * {MAT} {' '.join(['steel'] * ntypes)}
fix s all sph/solid h {H} {fix_extra}
"""


def reference_ids(x, y, ids, active, rc, xperiod=None, singletons=False, z=None, h=None, link=1.0):
    """Smallest atom ID of each connected component, 0 if inactive.  Linked: distance
    < rc, or with per-atom h given, distance < link * (h_i + h_j) (= link 2 (h_i+h_j)/2)."""
    cols = [x, y] if z is None else [x, y, z]
    pts = np.column_stack(cols)
    if xperiod is not None:
        lo = pts[:, 0].min() - 0.5 * DX
        pts = pts.copy()
        pts[:, 0] = np.mod(pts[:, 0] - lo, xperiod)
        big = 1e9
        tree = cKDTree(pts, boxsize=[xperiod] + [big] * (pts.shape[1] - 1))
    else:
        tree = cKDTree(pts)
    reach = rc if h is None else 2.0 * link * np.max(h)
    pairs = np.array(sorted(tree.query_pairs(reach * (1 - 1e-9))), dtype=int).reshape(-1, 2)
    if h is not None and len(pairs):
        r = np.linalg.norm(pts[pairs[:, 0]] - pts[pairs[:, 1]], axis=1)
        pairs = pairs[r < link * (h[pairs[:, 0]] + h[pairs[:, 1]])]
    keep = active[pairs[:, 0]] & active[pairs[:, 1]] if len(pairs) else np.zeros(0, bool)
    pairs = pairs[keep]
    n = len(ids)
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, lab = connected_components(graph, directed=False)
    out = np.zeros(n, dtype=np.int64)
    minid = {}
    for k in range(n):
        if active[k]:
            minid[lab[k]] = min(minid.get(lab[k], ids[k]), ids[k])
    for k in range(n):
        if active[k]:
            out[k] = minid[lab[k]]
        elif singletons:
            out[k] = ids[k]
    return out


def frame(workdir, name="frag.dump"):
    return read_frame(os.path.join(workdir, name))[1]


def shuffle_data(src, dst, seed):
    """Permute the atom IDs of a LAMMPS data file (atomic style, no velocities)."""
    with open(src) as fh:
        lines = fh.read().split("\n")
    start = next(i for i, l in enumerate(lines) if l.startswith("Atoms")) + 2
    end = start
    while end < len(lines) and lines[end].strip():
        end += 1
    rows = [l.split() for l in lines[start:end]]
    ids = [r[0] for r in rows]
    rng = random.Random(seed)
    perm = ids[:]
    rng.shuffle(perm)
    for r, new in zip(rows, perm):
        r[0] = new
    rng.shuffle(rows)
    lines[start:end] = [" ".join(r) for r in rows]
    v = [i for i, l in enumerate(lines) if l.startswith("Velocities")]
    if v:
        lines = lines[:v[0]]
    with open(dst, "w") as fh:
        fh.write("\n".join(lines) + "\n")


def read_ave_time_vector(path):
    """Blocks of a fix ave/time mode vector file: list of (step, rows array)."""
    blocks = []
    with open(path) as fh:
        lines = [l for l in fh.read().splitlines() if l.strip() and not l.startswith("#")]
    i = 0
    while i < len(lines):
        step, nrows = (int(v) for v in lines[i].split())
        rows = np.array([[float(v) for v in lines[i + 1 + k].split()[1:]] for k in range(nrows)])
        blocks.append((step, rows.reshape(nrows, -1)))
        i += 1 + nrows
    return blocks


BLOCKS = """region b1 block 0 10 0 5 -0.5 0.5
region b2 block 13 20 0 5 -0.5 0.5
region b3 block 25 40 0 8 -0.5 0.5
create_atoms 1 region b1
create_atoms 1 region b2
create_atoms 1 region b3
"""


# ---------------------------------------------------------------------------
# per-atom fragment IDs
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("nprocs", RANKS)
def test_separated_blocks(tmp_path, nprocs):
    script = (header() + BLOCKS + sph() +
              "compute fa all sph/fragment/atom\ncompute f all sph/fragments fa\n"
              "dump d all custom 1 frag.dump id type x y c_fa\n"
              "thermo_style custom step atoms c_f\nrun 0\n")
    run = run_lammps(script, str(tmp_path), nprocs)
    assert run.last("c_f") == 3
    d = frame(str(tmp_path))
    ids = d["id"].astype(int)
    block = np.digitize(d["x"], [0.0115, 0.0225])
    for b in range(3):
        sel = block == b
        assert np.all(d["c_fa"][sel] == ids[sel].min())


@pytest.mark.parametrize("nprocs", RANKS)
@pytest.mark.parametrize("gap,expected", [(1, 1), (2, 2)])
def test_chain_with_gap(tmp_path, nprocs, gap, expected):
    # one row of nodes; removing one node leaves a 2 dx hole (< 2h = 2.4 dx: still
    # linked), removing two leaves 3 dx (split)
    script = (header() + "region chain block 0 40 0 1 -0.5 0.5\ncreate_atoms 1 region chain\n"
              f"region gap block 19.9 {19.9 + gap} EDGE EDGE EDGE EDGE\n"
              "delete_atoms region gap compress no\n" + sph() +
              "compute fa all sph/fragment/atom\ncompute f all sph/fragments fa\n"
              "dump d all custom 1 frag.dump id x y c_fa\n"
              "thermo_style custom step atoms c_f\nrun 0\n")
    run = run_lammps(script, str(tmp_path), nprocs)
    assert run.last("c_f") == expected
    d = frame(str(tmp_path))
    ref = reference_ids(d["x"], d["y"], d["id"].astype(int), np.ones(len(d["id"]), bool), 2 * H)
    assert np.array_equal(d["c_fa"].astype(int), ref)


@pytest.mark.parametrize("nprocs", RANKS)
def test_damaged_band_splits_bar(tmp_path, nprocs):
    band = "variable dmg atom (x>0.0195)*(x<0.0220)"    # columns x = 20.5, 21.5 dx
    script = (header() + "region bar block 0 40 0 5 -0.5 0.5\ncreate_atoms 1 region bar\n" +
              band + "\n" + sph(fix_extra="damage v_dmg") +
              "compute fa all sph/fragment/atom\ncompute fs all sph/fragment/atom singletons yes\n"
              "compute f all sph/fragments fa\ncompute g all sph/fragments fs\n"
              "dump d all custom 1 frag.dump id x y c_fa c_fs\n"
              "thermo_style custom step atoms c_f c_g\nrun 0\n")
    run = run_lammps(script, str(tmp_path), nprocs)
    d = frame(str(tmp_path))
    failed = (d["x"] > 0.0195) & (d["x"] < 0.0220)
    assert failed.sum() == 10
    assert run.last("c_f") == 2
    assert run.last("c_g") == 2 + 10
    assert np.all(d["c_fa"][failed] == 0)
    assert np.all(d["c_fs"][failed] == d["id"][failed])
    ids = d["id"].astype(int)
    left, right = d["x"] < 0.0195, d["x"] > 0.0220
    assert np.all(d["c_fa"][left] == ids[left].min())
    assert np.all(d["c_fa"][right] == ids[right].min())
    assert np.array_equal(d["c_fa"][~failed], d["c_fs"][~failed])


@pytest.mark.parametrize("damage,threshold,expected", [(0.5, None, 1), (0.5, 0.4, 2), (1.0, 1.0, 2),
                                                        (0.995, None, 2)])
def test_threshold(tmp_path, damage, threshold, expected):
    band = f"variable dmg atom {damage}*(x>0.0195)*(x<0.0220)"
    kw = f" threshold {threshold}" if threshold is not None else ""
    script = (header() + "region bar block 0 40 0 5 -0.5 0.5\ncreate_atoms 1 region bar\n" +
              band + "\n" + sph(fix_extra="damage v_dmg") +
              f"compute fa all sph/fragment/atom{kw}\ncompute f all sph/fragments fa\n"
              "thermo_style custom step atoms c_f\nrun 0\n")
    run = run_lammps(script, str(tmp_path), 1)
    assert run.last("c_f") == expected


@pytest.mark.parametrize("below", [True, False])
def test_python_defaults_are_the_computes(tmp_path, below):
    """The offline analysis (sphfailure.fragments) with its defaults gives the
    fragment IDs of compute sph/fragment/atom with its defaults: the same
    failure threshold (a band of nodes just below it / at it) and the same
    link distance eta_max (h_i + h_j)/2 of the default kernel."""
    t = fragments.DEFAULT_THRESHOLD
    d = t * (1.0 - 1e-9) if below else t
    band = f"variable dmg atom {d!r}*(x>0.0195)*(x<0.0220)"
    script = (header() + "region bar block 0 40 0 5 -0.5 0.5\ncreate_atoms 1 region bar\n" +
              band + "\n" + sph(fix_extra="damage v_dmg") +
              "compute fa all sph/fragment/atom\ncompute f all sph/fragments fa\n"
              "compute p all sph/property/atom damage h\n"
              "dump d all custom 1 frag.dump id x y c_fa c_p[1] c_p[2]\n"
              "dump_modify d format float %.17g\n"
              "thermo_style custom step atoms c_f\nrun 0\n")
    run = run_lammps(script, str(tmp_path), 1)
    fr = frame(str(tmp_path))
    assert run.last("c_f") == (1 if below else 2)
    pos = np.column_stack([fr["x"], fr["y"], np.zeros_like(fr["x"])])
    ours = fragments.fragment_ids(pos, fr["id"], h=fr["c_p[2]"], damage=fr["c_p[1]"])
    np.testing.assert_array_equal(ours, fr["c_fa"].astype(np.int64))


@pytest.mark.parametrize("nprocs", RANKS)
def test_damaged_types(tmp_path, nprocs):
    script = (header(ntypes=3) + "region bar block 0 40 0 5 -0.5 0.5\ncreate_atoms 1 region bar\n"
              "region band block 19.9 22.1 EDGE EDGE EDGE EDGE\nset region band type 2\n"
              "region band2 block 29.9 32.1 EDGE EDGE EDGE EDGE\nset region band2 type 3\n" +
              sph(ntypes=3) +
              "compute fa all sph/fragment/atom damaged_types 2\n"
              "compute fb all sph/fragment/atom damaged_types 2*3\n"
              "compute fc all sph/fragment/atom damaged_types 3 2\n"
              "compute f all sph/fragments fa\ncompute g all sph/fragments fb\n"
              "compute h all sph/fragments fc\n"
              "thermo_style custom step atoms c_f c_g c_h\nrun 0\n")
    run = run_lammps(script, str(tmp_path), nprocs)
    assert run.last("c_f") == 2
    assert run.last("c_g") == 3
    assert run.last("c_h") == 3


def test_group_restricts_nodes(tmp_path):
    # atoms outside the group are no nodes: the group's two halves are separate
    script = (header() + "region bar block 0 40 0 5 -0.5 0.5\ncreate_atoms 1 region bar\n"
              "region mid block 19.9 22.1 EDGE EDGE EDGE EDGE\ngroup mid region mid\n"
              "group ends subtract all mid\n" + sph() +
              "compute fa ends sph/fragment/atom\ncompute f all sph/fragments fa\n"
              "dump d all custom 1 frag.dump id x y c_fa\n"
              "thermo_style custom step atoms c_f\nrun 0\n")
    run = run_lammps(script, str(tmp_path), 1)
    assert run.last("c_f") == 2
    d = frame(str(tmp_path))
    mid = (d["x"] > 0.0199) & (d["x"] < 0.0221)
    assert np.all(d["c_fa"][mid] == 0)


@pytest.mark.parametrize("nprocs", RANKS)
def test_periodic_wrap(tmp_path, nprocs):
    # a bar across the whole periodic x extent with one cut in the middle is one
    # fragment (joined through the periodic boundary); with two cuts it is two
    script = (header(box="0 40 -5 10", boundary="p f p") +
              "region bar block 0 40 0 5 -0.5 0.5\ncreate_atoms 1 region bar\n"
              "region cut1 block 19.9 22.1 EDGE EDGE EDGE EDGE\n"
              "delete_atoms region cut1 compress no\n" + sph() +
              "compute fa all sph/fragment/atom\ncompute f all sph/fragments fa\n"
              "dump d all custom 1 frag.dump id x y c_fa\n"
              "thermo_style custom step atoms c_f\nrun 0\n"
              "region cut2 block 4.9 7.1 EDGE EDGE EDGE EDGE\n"
              "delete_atoms region cut2 compress no\nrun 0\n")
    run = run_lammps(script, str(tmp_path), nprocs)
    assert run.thermo[0]["c_f"][-1] == 1
    assert run.thermo[1]["c_f"][-1] == 2
    d = read_frame(os.path.join(str(tmp_path), "frag.dump"), 0)[1]
    assert np.all(d["c_fa"] == d["id"].min())


def random_config(workdir, nx=60, ny=30, fraction=0.82, seed=7, boundary="f f p", box=None):
    """A rod with random holes (many fragments of all sizes), atom IDs shuffled."""
    box = box or f"-3 {nx + 3} -3 {ny + 3}"
    make = (header(box=box, ntypes=2, boundary=boundary) +
            f"region bar block 0 {nx} 0 {ny} -0.5 0.5\ncreate_atoms 1 region bar\n"
            f"delete_atoms random fraction {fraction} yes all NULL {seed} compress no\n"
            f"mass * {MASS}\nwrite_data ordered.data\n")
    run_lammps(make, workdir, 1)
    shuffle_data(os.path.join(workdir, "ordered.data"), os.path.join(workdir, "shuffled.data"), seed)


def read_config_script(datafile, computes, dump_cols, processors=""):
    return f"""units si
dimension 2
atom_style atomic
atom_modify map array
{processors}
read_data {datafile}
pair_style sph/solid
pair_coeff * * {MAT} steel steel
fix s all sph/solid h {H}
{computes}
dump d all custom 1 frag.dump id x y {dump_cols}
dump_modify d format float %.10g
thermo_style custom step atoms
run 0
"""


@pytest.mark.parametrize("numbering", ["minid", "compressed"])
def test_random_clusters_any_order_any_ranks(tmp_path, numbering):
    """Percolation clusters: reference labels, and identical results for lattice-order and
    shuffled IDs (as partitions) and for 1 rank and 2 decompositions on 2 ranks (by ID)."""
    wd = str(tmp_path)
    random_config(wd)
    computes = f"compute fa all sph/fragment/atom numbering {numbering}\n"
    results = {}
    for name, data, nprocs, procs in [("ordered1", "ordered.data", 1, ""),
                                       ("shuffled1", "shuffled.data", 1, ""),
                                       ("shuffled2x", "shuffled.data", 2, "processors 2 1 1"),
                                       ("shuffled2y", "shuffled.data", 2, "processors 1 2 1")]:
        sub = os.path.join(wd, name)
        os.makedirs(sub)
        os.symlink(os.path.join(wd, data), os.path.join(sub, data))
        run_lammps(read_config_script(data, computes, "c_fa", procs), sub, nprocs)
        results[name] = frame(sub)
    d = results["shuffled1"]
    ids = d["id"].astype(int)
    ref = reference_ids(d["x"], d["y"], ids, np.ones(len(ids), bool), 2 * H)
    nfrag = len(np.unique(ref))
    assert nfrag > 20    # a demanding case: many fragments of many sizes
    if numbering == "minid":
        assert np.array_equal(d["c_fa"].astype(int), ref)
    else:
        # 1..Nfrag ordered by smallest atom ID
        rank = {v: k + 1 for k, v in enumerate(np.unique(ref))}
        assert np.array_equal(d["c_fa"].astype(int), np.array([rank[v] for v in ref]))
    for name in ("shuffled2x", "shuffled2y"):
        assert np.array_equal(results[name]["id"], d["id"])
        assert np.array_equal(results[name]["c_fa"], d["c_fa"]), name
    # the lattice-order run: the same partition of positions
    o = results["ordered1"]
    key = lambda f: {(round(xx / DX * 2), round(yy / DX * 2)): c for xx, yy, c in zip(f["x"], f["y"], f["c_fa"])}
    ko, ks = key(o), key(d)
    assert ko.keys() == ks.keys()
    pairs = {(ko[k], ks[k]) for k in ko}
    assert len(pairs) == len({a for a, _ in pairs}) == len({b for _, b in pairs}) == nfrag


def test_merge_rounds_do_not_grow_with_fragment_size(tmp_path):
    """A long rod split across 2 ranks: the rounds of the cross-rank merge stay at the
    number of processor hops (2: exchange, then confirm), whatever the rod length and
    with shuffled IDs; a serpentine threading back and forth across the rank boundary
    needs more rounds, one per pair of crossings, and is still one fragment."""
    wd = str(tmp_path)
    rounds = {}
    for nx in (40, 320):
        sub = os.path.join(wd, f"rod{nx}")
        os.makedirs(sub)
        make = (header(box=f"-3 {nx + 3} -3 8", ntypes=2) +
                f"region bar block 0 {nx} 0 5 -0.5 0.5\ncreate_atoms 1 region bar\n"
                f"mass * {MASS}\nwrite_data ordered.data\n")
        run_lammps(make, sub, 1)
        shuffle_data(os.path.join(sub, "ordered.data"), os.path.join(sub, "shuffled.data"), nx)
        run = run_lammps(read_config_script("shuffled.data",
                                            "compute fa all sph/fragment/atom stats yes\n",
                                            "c_fa", "processors 2 1 1"), sub, 2)
        m = re.findall(r"fragments (\d+) merge rounds (\d+)", run.output)
        assert m and m[-1][0] == "1"
        rounds[nx] = int(m[-1][1])
    # (1 when the smallest ID is a ghost on both ranks already)
    assert max(rounds.values()) <= 2
    # serpentine: 6 horizontal strips spanning both halves, joined alternately at the
    # left and right ends
    strips = "".join(f"region s{k} block 0 40 {4 * k} {4 * k + 2} -0.5 0.5\ncreate_atoms 1 region s{k}\n"
                     for k in range(6))
    joins = "".join(f"region j{k} block {0 if k % 2 else 38} {2 if k % 2 else 40} {4 * k + 1} {4 * k + 5} "
                    f"-0.5 0.5\ncreate_atoms 1 region j{k}\n" for k in range(5))
    script = ("units si\ndimension 2\nboundary f f p\natom_style atomic\natom_modify map array\n"
              "processors 2 1 1\n"
              f"lattice sq {DX} origin 0.5 0.5 0\nregion box block -3 43 -3 27 -0.5 0.5\n"
              "create_box 2 box\n" + strips + joins + sph() + "delete_atoms overlap 0.0001 all all\n" +
              "compute fa all sph/fragment/atom stats yes\ncompute f all sph/fragments fa\n"
              "thermo_style custom step atoms c_f\nrun 0\n")
    run = run_lammps(script, wd, 2)
    assert run.last("c_f") == 1
    m = re.findall(r"fragments (\d+) merge rounds (\d+)", run.output)
    assert 3 <= int(m[-1][1]) <= 8


@pytest.mark.parametrize("nprocs", RANKS)
def test_random_clusters_3d(tmp_path, nprocs):
    """3D percolation clusters on a simple cubic lattice, shuffled IDs."""
    wd = str(tmp_path)
    make = ("units si\ndimension 3\nboundary f f f\natom_style atomic\natom_modify map array\n"
            f"lattice sc {DX} origin 0.5 0.5 0.5\nregion box block -3 33 -3 19 -3 15\n"
            "create_box 2 box\nregion bar block 0 30 0 16 0 12\ncreate_atoms 1 region bar\n"
            "delete_atoms random fraction 0.955 yes all NULL 11 compress no\n"
            f"mass * {MASS}\nwrite_data ordered.data\n")
    run_lammps(make, wd, 1)
    shuffle_data(os.path.join(wd, "ordered.data"), os.path.join(wd, "shuffled.data"), 11)
    script = f"""units si
dimension 3
atom_style atomic
atom_modify map array
read_data shuffled.data
pair_style sph/solid
pair_coeff * * {MAT} steel steel
fix s all sph/solid h {H}
compute fa all sph/fragment/atom
dump d all custom 1 frag.dump id x y z c_fa
dump_modify d format float %.10g
thermo_style custom step atoms
run 0
"""
    run_lammps(script, wd, nprocs)
    d = frame(wd)
    ids = d["id"].astype(int)
    ref = reference_ids(d["x"], d["y"], ids, np.ones(len(ids), bool), 2 * H, z=d["z"])
    assert len(np.unique(ref)) > 20
    assert np.array_equal(d["c_fa"].astype(int), ref)


@pytest.mark.parametrize("dim", [2, 3])
def test_sparse_cell_grid(tmp_path, dim):
    """Small clusters scattered through a box much larger than their total volume (the
    hashed cell path of fragments flying apart), on 2 ranks."""
    wd = str(tmp_path)
    rng = np.random.default_rng(dim)
    size = 400 if dim == 2 else 120    # (LAMMPS bins the whole 3D box: keep it modest)
    zb = "-0.5 0.5" if dim == 2 else f"0 {size}"
    regions = ""
    for k in range(12):
        cx, cy = rng.integers(0, size - 4, size=2)
        cz = rng.integers(0, size - 4) if dim == 3 else None
        zr = "-0.5 0.5" if dim == 2 else f"{cz} {cz + 3}"
        regions += f"region c{k} block {cx} {cx + 3} {cy} {cy + 3} {zr}\ncreate_atoms 1 region c{k}\n"
    # two clusters 2 dx apart (linked) and one 4 dx further (not)
    zr = "-0.5 0.5" if dim == 2 else "0 2"
    regions += (f"region p1 block 60 62 60 62 {zr}\ncreate_atoms 1 region p1\n"
                f"region p2 block 63 65 60 62 {zr}\ncreate_atoms 1 region p2\n"
                f"region p3 block 68 70 60 62 {zr}\ncreate_atoms 1 region p3\n")
    lattice = f"lattice sq {DX} origin 0.5 0.5 0" if dim == 2 else f"lattice sc {DX} origin 0.5 0.5 0.5"
    script = (f"units si\ndimension {dim}\nboundary f f {'p' if dim == 2 else 'f'}\n"
              "atom_style atomic\natom_modify map array\n"
              f"{lattice}\nregion box block 0 {size} 0 {size} {zb}\ncreate_box 2 box\n" + regions + sph() +
              "delete_atoms overlap 0.0001 all all\n"
              "compute fa all sph/fragment/atom\ndump d all custom 1 frag.dump id x y z c_fa\n"
              "dump_modify d format float %.10g\nthermo_style custom step atoms\nrun 0\n")
    run_lammps(script, wd, 2)
    d = frame(wd)
    ids = d["id"].astype(int)
    ref = reference_ids(d["x"], d["y"], ids, np.ones(len(ids), bool), 2 * H,
                        z=d["z"] if dim == 3 else None)
    assert np.array_equal(d["c_fa"].astype(int), ref)


@pytest.mark.parametrize("nprocs", RANKS)
@pytest.mark.parametrize("link,fraction", [(1.0, 0.6), (0.5, 0.6), (1.0, 0.2), (0.5, 0.2)])
def test_variable_h_and_link_factor(tmp_path, nprocs, link, fraction):
    """h varying fivefold across the rod (the stencil reach is capped, cells of
    small h in the denser rod are no cliques: not all their nodes are linked) and
    the link factor: links r < link (h_i + h_j)."""
    wd = str(tmp_path)
    random_config(wd, nx=60, ny=20, fraction=fraction, seed=5)
    hvar = "variable hv atom 0.0006+0.0024*(x/0.06)^2"    # 0.6 .. 3 dx
    script = f"""units si
dimension 2
atom_style atomic
atom_modify map array
read_data shuffled.data
{hvar}
pair_style sph/solid
pair_coeff * * {MAT} steel steel
fix s all sph/solid h v_hv
compute fa all sph/fragment/atom link {link}
compute p all sph/property/atom h
dump d all custom 1 frag.dump id x y c_fa c_p
dump_modify d format float %.15g
thermo_style custom step atoms
run 0
"""
    run_lammps(script, wd, nprocs)
    d = frame(wd)
    ids = d["id"].astype(int)
    assert d["c_p"].max() / d["c_p"].min() > 4
    ref = reference_ids(d["x"], d["y"], ids, np.ones(len(ids), bool), None, h=d["c_p"], link=link)
    assert len(np.unique(ref)) > (5 if fraction > 0.5 else 0)
    assert np.array_equal(d["c_fa"].astype(int), ref)


def test_constant_h_without_sph(tmp_path):
    """Keyword h: no fix sph/solid needed (pair zero provides the ghost cutoff); the same
    IDs as with fix sph/solid's h."""
    wd = str(tmp_path)
    random_config(wd, nx=40, ny=20, seed=3)
    run_lammps(read_config_script("shuffled.data", "compute fa all sph/fragment/atom\n", "c_fa"), wd, 2)
    sph_ids = frame(wd)["c_fa"].copy()
    script = f"""units si
dimension 2
atom_style atomic
atom_modify map array
read_data shuffled.data
pair_style zero {2 * H}
pair_coeff * *
compute fa all sph/fragment/atom h {H}
dump d all custom 1 frag.dump id x y c_fa
thermo_style custom step atoms
run 0
"""
    run_lammps(script, wd, 2)
    assert np.array_equal(frame(wd)["c_fa"], sph_ids)


def test_chunk_atom_accepts_fragment_ids(tmp_path):
    """compute chunk/atom c_ID: per-fragment centres of mass from com/chunk equal
    those of compute sph/fragments (rows in the same order by fragment ID)."""
    script = (header() + BLOCKS + sph() +
              "compute fa all sph/fragment/atom\ncompute f all sph/fragments fa\n"
              "compute ch all chunk/atom c_fa compress yes\ncompute com all com/chunk ch\n"
              "fix ac all ave/time 1 1 1 c_com[*] mode vector file com.txt format \" %.12g\"\n"
              "fix af all ave/time 1 1 1 c_f[*] mode vector file frags.txt format \" %.12g\"\n"
              "thermo_style custom step atoms c_f\nrun 0\n")
    run_lammps(script, str(tmp_path), 2)
    com = read_ave_time_vector(os.path.join(str(tmp_path), "com.txt"))[-1][1]
    table = read_ave_time_vector(os.path.join(str(tmp_path), "frags.txt"))[-1][1]
    by_id = table[np.argsort(table[:, 12])]
    assert com.shape[0] == 3
    assert np.allclose(com[:, 0:2], by_id[:, 2:4], rtol=1e-10, atol=1e-12)


# ---------------------------------------------------------------------------
# compute sph/fragments: table and distribution
# ---------------------------------------------------------------------------

def hand_table(d, fid):
    rows = []
    for f in np.unique(fid[fid > 0]):
        sel = fid == f
        n = sel.sum()
        m = MASS * n
        pos = np.column_stack([d["x"][sel], d["y"][sel], np.zeros(n)])
        vel = np.column_stack([d["vx"][sel], d["vy"][sel], np.zeros(n)])
        com = pos.mean(axis=0)
        dev = pos - com
        shape = dev.T @ dev / n
        ext = np.sqrt(np.clip(np.sort(np.linalg.eigvalsh(shape))[::-1], 0, None))
        rows.append([m, n, *com, *vel.mean(axis=0), m / RHO0, *ext, d["id"][sel].min()])
    rows.sort(key=lambda r: (-r[0], r[-1]))
    return np.array(rows)


@pytest.mark.parametrize("nprocs", RANKS)
def test_fragment_table_against_hand_sums(tmp_path, nprocs):
    script = (header() + BLOCKS + sph() +
              "region sq block 26 30 1 4 -0.5 0.5\ndelete_atoms region sq compress no\n"
              "group g1 region b1\ngroup g2 region b2\ngroup g3 region b3\n"
              "velocity g1 set 1.0 -2.0 0.0\nvelocity g2 set 0.5 0.0 0.0\n"
              "velocity g3 set -3.0 4.0 0.0\n"
              "compute fa all sph/fragment/atom\ncompute f all sph/fragments fa\n"
              "fix af all ave/time 1 1 1 c_f[*] mode vector file frags.txt format \" %.15g\"\n"
              "dump d all custom 1 frag.dump id type x y vx vy c_fa\n"
              "dump_modify d format float %.15g\n"
              "thermo_style custom step atoms c_f c_f[1][1] c_f[1][13] c_f[3][2]\nrun 0\n")
    run = run_lammps(script, str(tmp_path), nprocs)
    d = frame(str(tmp_path))
    expect = hand_table(d, d["c_fa"].astype(int))
    table = read_ave_time_vector(os.path.join(str(tmp_path), "frags.txt"))[-1][1]
    assert table.shape == (3, 13)
    assert np.array_equal(table[:, 1], expect[:, 1])          # node counts, heaviest first
    assert np.array_equal(table[:, 12], expect[:, 12])        # fragment IDs
    assert np.allclose(table, expect, rtol=1e-10, atol=1e-13)
    assert run.last("c_f") == 3
    assert run.last("c_f[1][1]") == pytest.approx(expect[0, 0], rel=1e-5)
    assert run.last("c_f[1][13]") == expect[0, 12]
    assert run.last("c_f[3][2]") == expect[2, 1]


def test_extents_of_a_rotated_bar(tmp_path):
    """Principal extents do not depend on orientation: a 30 x 4 bar rotated by 30 deg."""
    script = (header(box="-40 40 -40 40") + "region bar block 0 30 0 4 -0.5 0.5\ncreate_atoms 1 region bar\n" +
              "displace_atoms all rotate 0 0 0 0 0 1 30\n" + sph() +
              "compute fa all sph/fragment/atom\ncompute f all sph/fragments fa\n"
              "thermo_style custom step atoms c_f c_f[1][10] c_f[1][11] c_f[1][12]\nrun 0\n")
    run = run_lammps(script, str(tmp_path), 1)
    # uniform lattice: variance (n^2 - 1)/12 dx^2 along each side
    assert run.last("c_f[1][10]") == pytest.approx(DX * np.sqrt((30 ** 2 - 1) / 12), rel=1e-4)
    assert run.last("c_f[1][11]") == pytest.approx(DX * np.sqrt((4 ** 2 - 1) / 12), rel=1e-4)
    assert run.last("c_f[1][12]") == pytest.approx(0.0, abs=1e-12)


def hand_cdf(masses, grid):
    masses = np.asarray(masses, float)
    total = masses.sum()
    return np.array([masses[masses / total <= g * (1 + 1e-12)].sum() / total for g in grid])


@pytest.mark.parametrize("nprocs", RANKS)
def test_cumulative_mass_distribution(tmp_path, nprocs):
    """Blocks of 50, 35 and 120 nodes, two failed columns cutting the 35 into 5 + 20 and
    10 failed nodes counted one by one: the distribution on a custom grid equals a hand
    sum, ends at 1 and is monotone."""
    band = "variable dmg atom (x>0.014)*(x<0.016)"    # two failed columns in block 2
    script = (header() + BLOCKS + band + "\n" + sph(fix_extra="damage v_dmg") +
              "compute fa all sph/fragment/atom\n"
              "compute f all sph/fragments fa cdf 9 0.001 1.0\n"
              "compute g all sph/fragments fa\n"
              "fix av all ave/time 1 1 1 c_f mode vector file cdf.txt format \" %.15g\"\n"
              "dump d all custom 1 frag.dump id x y c_fa\n"
              "thermo_style custom step atoms c_f c_f[9] c_g[31]\nrun 0\n")
    run = run_lammps(script, str(tmp_path), nprocs)
    d = frame(str(tmp_path))
    fid = d["c_fa"].astype(int)
    masses = [MASS * (fid == f).sum() for f in np.unique(fid[fid > 0])] + [MASS] * int((fid == 0).sum())
    assert (fid == 0).sum() == 10
    grid = 0.001 * (1000.0 ** (np.arange(9) / 8))
    cdf = read_ave_time_vector(os.path.join(str(tmp_path), "cdf.txt"))[-1][1][:, 0]
    assert np.allclose(cdf, hand_cdf(masses, grid), rtol=1e-12, atol=1e-14)
    assert np.all(np.diff(cdf) >= 0)
    assert cdf[-1] == pytest.approx(1.0, abs=1e-12)
    assert run.last("c_f[9]") == pytest.approx(1.0, abs=1e-6)
    assert run.last("c_g[31]") == pytest.approx(1.0, abs=1e-6)
    # grid 0.001 0.00237 0.00562 0.0133 0.0316 0.075 0.178 0.422 1; the failed
    # nodes (fraction 1/205 = 0.0049 each) come in at 0.00562, the fragments of
    # 5, 20, 50 and 120 nodes at 0.0316, 0.178, 0.422 and 1
    assert run.last("c_f") == 4
    expect = np.array([0, 0, 10, 10, 15, 15, 35, 85, 205]) / 205
    assert np.allclose(cdf, expect, rtol=1e-12, atol=1e-15)


def test_cdf_all_failed_and_all_intact(tmp_path):
    script = (header() + "region bar block 0 10 0 2 -0.5 0.5\ncreate_atoms 1 region bar\n" +
              sph(fix_extra="damage 1.0") +
              "compute fa all sph/fragment/atom\ncompute f all sph/fragments fa cdf 4 0.01 1\n"
              "compute fb all sph/fragment/atom threshold 1.0 damaged_types 2\n"
              "compute g all sph/fragments fb cdf 4 0.01 1\n"
              "thermo_style custom step atoms c_f c_f[2] c_f[3] c_f[4] c_g c_g[3]\nrun 0\n")
    run = run_lammps(script, str(tmp_path), 1)
    assert run.last("c_f") == 0
    # 20 single nodes of 5 % each: grid 0.01 0.046 0.22 1
    assert run.last("c_f[2]") == 0.0
    assert run.last("c_f[3]") == pytest.approx(1.0)
    assert run.last("c_f[4]") == pytest.approx(1.0)
    assert run.last("c_g") == 0                         # D = 1 >= threshold 1: failed too
    assert run.last("c_g[3]") == pytest.approx(1.0)


def test_rows_padding(tmp_path):
    """Without rows, thermo stops on a row beyond the table; rows N pads with zeros."""
    base = (header() + "region bar block 0 10 0 5 -0.5 0.5\ncreate_atoms 1 region bar\n" + sph() +
            "compute fa all sph/fragment/atom\n")
    expect_error(base + "compute f all sph/fragments fa\n"
                 "thermo_style custom step c_f c_f[2][1]\nrun 0\n", str(tmp_path), r"out-of-range")
    run = run_lammps(base + "compute f all sph/fragments fa rows 3\n"
                     "fix af all ave/time 1 1 1 c_f[*] mode vector file frags.txt\n"
                     "thermo_style custom step c_f c_f[1][2] c_f[2][1] c_f[3][13]\nrun 0\n",
                     str(tmp_path), 1)
    assert run.last("c_f") == 1
    assert run.last("c_f[1][2]") == 50
    assert run.last("c_f[2][1]") == 0.0 and run.last("c_f[3][13]") == 0.0
    table = read_ave_time_vector(os.path.join(str(tmp_path), "frags.txt"))[-1][1]
    assert table.shape == (3, 13) and np.all(table[1:] == 0.0)


def test_table_file_over_a_run(tmp_path):
    """The documented way to write the table at chosen times: fix ave/time with Nrepeat 1."""
    script = (header() + BLOCKS + sph() +
              "compute fa all sph/fragment/atom\ncompute f all sph/fragments fa\n"
              "fix af all ave/time 2 1 2 c_f[*] mode vector file frags.txt\n"
              "timestep 1e-9\nthermo_style custom step atoms c_f\nthermo 2\nrun 4\n")
    run_lammps(script, str(tmp_path), 1)
    blocks = read_ave_time_vector(os.path.join(str(tmp_path), "frags.txt"))
    assert [b[0] for b in blocks] == [0, 2, 4]
    assert all(b[1].shape == (3, 13) for b in blocks)


# ---------------------------------------------------------------------------
# bad input
# ---------------------------------------------------------------------------

BASE = header() + "region bar block 0 10 0 5 -0.5 0.5\ncreate_atoms 1 region bar\n" + sph()


@pytest.mark.parametrize("args,pattern", [
    ("bogus 1", r"Unknown compute sph/fragment/atom keyword 'bogus'"),
    ("threshold", r"keyword threshold: missing value"),
    ("threshold 1.5", r"keyword threshold: expected a damage in \(0, 1\]"),
    ("threshold abc", r"Expected floating point parameter|abc"),
    ("link 0", r"keyword link: expected a factor > 0"),
    ("h -1", r"keyword h: expected a smoothing length > 0"),
    ("numbering dense", r"keyword numbering: expected minid or compressed, got 'dense'"),
    ("singletons maybe", r"maybe|Expected boolean"),
    ("damaged_types", r"keyword damaged_types: missing value"),
    ("damaged_types 7", r"keyword damaged_types: type 7 in '7' is not in 1..2"),
    ("damaged_types 1*5", r"keyword damaged_types: type 5 in '1\*5' is not in 1..2"),
    ("damaged_types x", r"keyword damaged_types: missing value|'x' is not an atom type"),
])
def test_bad_fragment_atom_arguments(tmp_path, args, pattern):
    expect_error(BASE + f"compute fa all sph/fragment/atom {args}\nrun 0\n", str(tmp_path), pattern)


def test_fragment_atom_needs_h(tmp_path):
    script = (header() + "region bar block 0 10 0 5 -0.5 0.5\ncreate_atoms 1 region bar\n"
              f"mass * {MASS}\npair_style zero 0.003\npair_coeff * *\n"
              "compute fa all sph/fragment/atom\nthermo_style custom step atoms\n"
              "dump d all custom 1 d.dump id c_fa\nrun 0\n")
    expect_error(script, str(tmp_path), r"requires fix sph/solid .* or the keyword 'h VALUE'")


def test_link_beyond_ghost_cutoff(tmp_path):
    script = BASE + "compute fa all sph/fragment/atom link 2\ndump d all custom 1 d.dump id c_fa\nrun 0\n"
    expect_error(script, str(tmp_path), r"link distance .* exceeds the ghost cutoff.*comm_modify cutoff")
    # and a larger ghost cutoff makes it legal
    run_lammps(BASE + "comm_modify cutoff 0.006\ncompute fa all sph/fragment/atom link 2\n"
               "dump d all custom 1 d.dump id c_fa\nrun 0\n", str(tmp_path), 1)


@pytest.mark.parametrize("args,pattern", [
    ("", r"expected the ID of a compute sph/fragment/atom"),
    ("nope", r"compute ID 'nope' does not exist"),
    ("prop", r"compute 'prop' is a compute sph/property/atom, not sph/fragment/atom"),
    ("fa bogus", r"Unknown compute sph/fragments keyword 'bogus' \(expected cdf or rows\)"),
    ("fa rows -1", r"keyword rows: expected a row count >= 0"),
    ("fa rows", r"keyword rows: missing value"),
    ("fa cdf 5 0.1", r"keyword cdf: expected 3 values"),
    ("fa cdf 1 0.1 1", r"keyword cdf: expected N >= 2"),
    ("fa cdf 5 0.5 0.1", r"keyword cdf: expected 0 < fmin < fmax"),
])
def test_bad_fragments_arguments(tmp_path, args, pattern):
    script = (BASE + "compute prop all sph/property/atom rho\ncompute fa all sph/fragment/atom\n"
              f"compute f all sph/fragments {args}\nrun 0\n")
    expect_error(script, str(tmp_path), pattern)


def test_table_cannot_be_averaged(tmp_path):
    script = (BASE + "compute fa all sph/fragment/atom\ncompute f all sph/fragments fa\n"
              "fix af all ave/time 1 2 2 c_f[*] mode vector file frags.txt\nrun 0\n")
    expect_error(script, str(tmp_path), r"cannot be averaged; use fix ave/time with Nrepeat = 1")


def test_history_yes_needs_fix_sph_solid(tmp_path):
    script = (header() + "region bar block 0 10 0 5 -0.5 0.5\ncreate_atoms 1 region bar\n"
              f"mass * {MASS}\npair_style zero 0.003\npair_coeff * *\n"
              "compute fa all sph/fragment/atom h 0.0012 history yes\n"
              "dump d all custom 1 d.dump id c_fa\nrun 0\n")
    expect_error(script, str(tmp_path), r"keyword history yes needs fix sph/solid")
