"""Tests of the post-processing layer: dumps, fragments, catalog (HDF5, H5MD), plots.

Synthetic dumps with known fragments are generated in tmp_path; the helpers
``write_dump``, ``three_blocks`` and ``tube`` are also used by test_cli.py.
"""

import math
import os
import warnings

import numpy as np
import pytest

from sphfailure import catalog, fragments, plots
from sphfailure.dumps import (DumpColumnError, DumpError, LammpsDump, iter_frames,
                              positions, read_frame)

# --------------------------------------------------------------------------
# synthetic dumps
# --------------------------------------------------------------------------


def write_dump(path, frames, columns, box=((-50, 50), (-50, 50), (-50, 50)), seed=0,
               boundary="ss ss ss", time_item=None, units_item=None, fmt="%.17g"):
    """Write a LAMMPS text dump; frames = [(step, {col: array})]; rows are shuffled
    (as with several MPI ranks)."""
    rng = np.random.default_rng(seed)
    with open(path, "w") as fh:
        for k, (step, data) in enumerate(frames):
            n = len(data[columns[0]])
            # LAMMPS order: UNITS (first frame only), TIME, then TIMESTEP
            if units_item is not None and k == 0:
                fh.write(f"ITEM: UNITS\n{units_item}\n")
            if time_item is not None:
                fh.write(f"ITEM: TIME\n{time_item[k]!r}\n")
            fh.write(f"ITEM: TIMESTEP\n{step}\n")
            fh.write(f"ITEM: NUMBER OF ATOMS\n{n}\nITEM: BOX BOUNDS {boundary}\n")
            for lo, hi in box:
                fh.write(f"{lo!r} {hi!r}\n")
            fh.write("ITEM: ATOMS " + " ".join(columns) + "\n")
            for i in rng.permutation(n):
                vals = []
                for c in columns:
                    v = data[c][i]
                    if c in ("id", "type"):
                        vals.append(str(int(v)))
                    else:
                        vals.append(fmt % v)
                fh.write(" ".join(vals) + "\n")


BLOCK_COLUMNS = ["id", "type", "x", "y", "z", "vx", "vy", "vz", "mass", "c_sph[1]", "damage",
                 "h"]


def three_blocks(shift_time=0.0, bridge_damage=1.0):
    """Blocks A (4x4 nodes, mass 1, v=(1,0,0), rho 1000), B (3x3, mass 2, v=(0,2,0), rho
    2000), C (2 nodes, mass 0.5, v=(0,0,-1), rho 500), lattice spacing 1, h = 0.6 (link
    2*0.6 = 1.2), joined by a 6-node bridge of mass 0.25 with damage ``bridge_damage``.
    Positions are moved by v*shift_time.  Ids are 100 + 3k (not contiguous).  Returns
    (columns dict, expected dict)."""
    pos, vel, mass, rho, dmg, typ, block = [], [], [], [], [], [], []

    def add(p, v, m, r, d, b, t=1):
        pos.append(p), vel.append(v), mass.append(m), rho.append(r), dmg.append(d)
        block.append(b), typ.append(t)

    for i in range(4):
        for j in range(4):
            add((i, j, 0.0), (1.0, 0, 0), 1.0, 1000.0, 0.5 if (i, j) == (1, 1) else 0.0, "A")
    for i in range(3):
        for j in range(3):
            add((10 + i, j, 0.0), (0, 2.0, 0), 2.0, 2000.0, 0.0, "B")
    for i in range(2):
        add((20 + i, 0, 0.0), (0, 0, -1.0), 0.5, 500.0, 0.0, "C", t=2)
    for i in range(6):
        add((4 + i, 0, 0.0), (0, 0, 0.0), 0.25, 800.0, bridge_damage, "bridge", t=3)
    pos = np.array(pos, dtype=float)
    vel = np.array(vel, dtype=float)
    pos = pos + shift_time * vel
    n = len(pos)
    ids = 100 + 3 * np.arange(n)
    data = {"id": ids, "type": np.array(typ), "x": pos[:, 0], "y": pos[:, 1],
            "z": pos[:, 2], "vx": vel[:, 0], "vy": vel[:, 1], "vz": vel[:, 2],
            "mass": np.array(mass), "c_sph[1]": np.array(rho), "damage": np.array(dmg),
            "h": np.full(n, 0.6)}
    block = np.array(block)
    expected = {"block": block, "ids": ids}
    return data, expected


def write_blocks(tmp_path, name="blocks.dump", columns=BLOCK_COLUMNS, **kw):
    path = os.path.join(tmp_path, name)
    f0, exp = three_blocks(0.0)
    f1, _ = three_blocks(0.5)
    write_dump(path, [(0, f0), (1000, f1)], columns, **kw)
    return path, exp


def tube(n_theta=36, frame=0, axis=(0.3, -0.2)):
    """Tube of radii 1.0, 1.1, 1.2 (type 1) around an axis at ``axis``, z = 0..4 step 0.1,
    with an inner plug (type 2, r = 0.5, v_r = 1000).  Radial velocity of the tube
    v_r = A r0 + 10 z (A = 100 in frame 0, 200 in frame 1) plus a tangential 50.
    Frame 1: every radius grown by 0.1 and one debris node (type 1) at r = 5, z = 2,
    v_r = 1e4."""
    A = 100.0 if frame == 0 else 200.0
    dr = 0.0 if frame == 0 else 0.1
    rows = []
    for r0 in (1.0, 1.1, 1.2):
        for k in range(41):
            z = k * 0.1
            for t in range(n_theta):
                rows.append((1, r0, z, 2 * np.pi * t / n_theta, A * r0 + 10 * z, 50.0))
    for k in range(41):
        for t in range(n_theta):
            rows.append((2, 0.5, k * 0.1, 2 * np.pi * t / n_theta, 1000.0, 0.0))
    if frame == 1:
        rows.append((1, 5.0 - dr, 2.0, 0.3, 1e4, 0.0))
    rows = np.array(rows)
    typ, r0, z, th, vr, vt = rows.T
    r = r0 + dr
    c, s = np.cos(th), np.sin(th)
    data = {"id": np.arange(1, len(rows) + 1), "type": typ.astype(int),
            "x": axis[0] + r * c, "y": axis[1] + r * s, "z": z,
            "vx": vr * c - vt * s, "vy": vr * s + vt * c, "vz": np.zeros(len(rows)),
            "h": np.full(len(rows), 0.05)}
    return data


TUBE_COLUMNS = ["id", "type", "x", "y", "z", "vx", "vy", "vz", "h"]


def write_tube(tmp_path, name="tube.dump"):
    path = os.path.join(tmp_path, name)
    write_dump(path, [(0, tube(frame=0)), (500, tube(frame=1))], TUBE_COLUMNS)
    return path


# --------------------------------------------------------------------------
# dumps
# --------------------------------------------------------------------------

def test_read_sorted_by_id(tmp_path):
    path, exp = write_blocks(tmp_path)
    ref, _ = three_blocks(0.5)
    dump = LammpsDump(path)
    assert len(dump) == 2 and list(dump.steps) == [0, 1000]
    assert dump.columns == tuple(BLOCK_COLUMNS)
    step, fr = dump.read(-1)
    assert step == 1000 and fr.step == 1000 and fr.index == 1
    assert fr["id"].dtype == np.int64 and fr["type"].dtype == np.int64
    assert np.array_equal(fr["id"], ref["id"])  # sorted (ref ids are increasing)
    for c in BLOCK_COLUMNS:
        assert np.array_equal(fr[c], ref[c]), c
    assert np.allclose(fr.box_lo, -50) and np.allclose(fr.box_hi, 50)
    assert fr.boundary == ("ss", "ss", "ss")


def test_reader_agrees_with_mdanalysis(tmp_path):
    """An independent reader of the same file, MDAnalysis's DumpReader (in
    double precision through additional_columns, sorted by id), gives the
    same arrays."""
    import warnings

    from MDAnalysis.coordinates.LAMMPS import DumpReader

    path, _ = write_blocks(tmp_path)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        reader = DumpReader(path, additional_columns=list(BLOCK_COLUMNS))
        theirs = [{c: np.array(ts.data[c], dtype=float) for c in BLOCK_COLUMNS}
                  for ts in reader]
    reader.close()
    ours = [f for _, f in LammpsDump(path)]
    assert len(ours) == len(theirs) == 2
    for a, b in zip(ours, theirs):
        for c in BLOCK_COLUMNS:
            np.testing.assert_array_equal(a[c], b[c], err_msg=c)


def test_column_subset_and_helpers(tmp_path):
    path, _ = write_blocks(tmp_path)
    step, fr = read_frame(path, 0, columns=["x", "y", "z", "c_sph[1]"])
    assert set(fr) == {"id", "x", "y", "z", "c_sph[1]"}  # id always added
    assert positions(fr).shape == (len(fr["id"]), 3)
    assert [s for s, _ in iter_frames(path, columns=["x"])] == [0, 1000]


def test_missing_column_lists_available(tmp_path):
    path, _ = write_blocks(tmp_path)
    dump = LammpsDump(path)
    with pytest.raises(DumpColumnError) as err:
        dump.read(0, columns=["rho"])
    msg = str(err.value)
    assert path in msg and "'rho'" in msg and "c_sph[1]" in msg and "damage" in msg
    assert err.value.available == BLOCK_COLUMNS
    assert isinstance(err.value, DumpError) and isinstance(err.value, KeyError)
    fr = dump[0]
    with pytest.raises(DumpColumnError, match="available: id type x"):
        fr["nope"]


def test_missing_and_empty_files(tmp_path):
    with pytest.raises(DumpError, match="no such file") as err:
        LammpsDump(os.path.join(tmp_path, "absent.dump"))
    assert err.value.path.endswith("absent.dump")
    empty = os.path.join(tmp_path, "empty.dump")
    open(empty, "w").close()
    with pytest.raises(DumpError, match="empty file"):
        LammpsDump(empty)
    garbage = os.path.join(tmp_path, "log.lammps")
    with open(garbage, "w") as fh:
        fh.write("LAMMPS (22 Jul 2025)\nunits si\n")
    with pytest.raises(DumpError, match="not a LAMMPS text dump"):
        LammpsDump(garbage)


@pytest.mark.parametrize("cut,what", [(-10, "middle of its last atom line"),
                                      (-200, "declares 33 atoms"),
                                      ("header", "inside the box bounds")])
def test_truncated_dump(tmp_path, cut, what):
    path, _ = write_blocks(tmp_path)
    text = open(path).read()
    if cut == "header":
        second = text.index("ITEM: TIMESTEP", 10)
        text = text[:text.index("ITEM: BOX BOUNDS", second) + 30]
    else:
        text = text[:cut]
    bad = os.path.join(tmp_path, "trunc.dump")
    with open(bad, "w") as fh:
        fh.write(text)
    with pytest.raises(DumpError, match="truncated") as err:
        LammpsDump(bad)
    assert what in str(err.value) and "frame 1" in str(err.value)
    with pytest.warns(UserWarning, match="incomplete last frame"):
        d = LammpsDump(bad, allow_truncated=True)
    assert len(d) == 1 and d.read(0)[0] == 0


def test_malformed_atom_lines(tmp_path):
    path, _ = write_blocks(tmp_path)
    lines = open(path).read().splitlines(True)
    first_atom = lines.index("ITEM: ATOMS " + " ".join(BLOCK_COLUMNS) + "\n") + 1
    bad = lines.copy()
    f = bad[first_atom + 3].split()
    f[4] = "abc"
    bad[first_atom + 3] = " ".join(f) + "\n"
    p = os.path.join(tmp_path, "bad.dump")
    open(p, "w").writelines(bad)
    d = LammpsDump(p)
    with pytest.raises(DumpError, match=rf"line {first_atom + 4}: column 'z' has the "
                                        r"non-numeric value 'abc'"):
        d.read(0)
    d.read(1)  # the other frame is fine
    bad = lines.copy()
    bad[first_atom + 5] = " ".join(bad[first_atom + 5].split()[:-2]) + "\n"
    p = os.path.join(tmp_path, "short.dump")
    open(p, "w").writelines(bad)
    with pytest.raises(DumpError, match="atom line has 10 fields, the 'ITEM: ATOMS' "
                                        "header names 12 columns"):
        LammpsDump(p).read(0)
    # more atom lines than declared
    bad = lines.copy()
    bad.insert(first_atom + 1, bad[first_atom])
    p = os.path.join(tmp_path, "extra.dump")
    open(p, "w").writelines(bad)
    with pytest.raises(DumpError, match="expected 'ITEM: TIMESTEP'"):
        LammpsDump(p)


def test_time_units_items_varying_atoms_scaled_coordinates(tmp_path):
    f0, _ = three_blocks(0.0)
    f1 = {c: v[:-3] for c, v in three_blocks(0.5)[0].items()}  # 3 atoms lost
    p = os.path.join(tmp_path, "timed.dump")
    write_dump(p, [(0, f0), (10, f1)], BLOCK_COLUMNS, time_item=[0.0, 2.5e-6],
               units_item="si")
    d = LammpsDump(p)
    fr = d[1]
    assert fr.time == 2.5e-6 and fr.units == "si" and len(fr["id"]) == len(f0["id"]) - 3
    # dt gives time = step * dt without ITEM: TIME
    path, _ = write_blocks(tmp_path)
    assert LammpsDump(path, dt=1e-7)[1].time == pytest.approx(1e-4)
    # scaled coordinates: xs = (x - lo)/(hi - lo)
    box = ((-50, 50), (-20, 60), (-5, 5))
    sc = dict(f0)
    sc["xs"] = (f0["x"] + 50) / 100
    sc["ys"] = (f0["y"] + 20) / 80
    sc["zs"] = (f0["z"] + 5) / 10
    ps = os.path.join(tmp_path, "scaled.dump")
    write_dump(ps, [(0, sc)], ["id", "type", "xs", "ys", "zs"], box=box)
    got = positions(LammpsDump(ps)[0])
    assert np.allclose(got, np.column_stack([f0["x"], f0["y"], f0["z"]]), atol=1e-12)


def test_several_files_one_sequence(tmp_path):
    f0, _ = three_blocks(0.0)
    f1, _ = three_blocks(0.5)
    a, b = os.path.join(tmp_path, "d.0.txt"), os.path.join(tmp_path, "d.1000.txt")
    write_dump(a, [(0, f0)], BLOCK_COLUMNS)
    write_dump(b, [(1000, f1)], BLOCK_COLUMNS)
    d = LammpsDump([a, b])
    assert list(d.steps) == [0, 1000] and d.index_of_step(1000) == 1
    assert np.array_equal(d[1]["x"], f1["x"])
    with pytest.raises(DumpError, match="no frame with timestep 7"):
        d.index_of_step(7)


def test_gzipped_dump(tmp_path):
    import gzip
    import shutil

    path, _ = write_blocks(tmp_path)
    gz = path + ".gz"
    with open(path, "rb") as src, gzip.open(gz, "wb") as dst:
        shutil.copyfileobj(src, dst)
    a, b = LammpsDump(gz), LammpsDump(path)
    assert len(a) == 2
    for k in (1, 0, 1):  # out of order too
        fa, fb = a[k], b[k]
        assert all(np.array_equal(fa[c], fb[c]) for c in fb)


# --------------------------------------------------------------------------
# fragments
# --------------------------------------------------------------------------

def _hand_table(data, block, names):
    """Mass, count, com, vcom, volume, extents of named blocks by plain sums."""
    out = {}
    for b in names:
        m = block == b
        M = data["mass"][m].sum()
        x = np.column_stack([data["x"], data["y"], data["z"]])[m]
        v = np.column_stack([data["vx"], data["vy"], data["vz"]])[m]
        w = data["mass"][m]
        com = (w[:, None] * x).sum(0) / M
        S = sum(wi * np.outer(xi - com, xi - com) for wi, xi in zip(w, x)) / M
        out[b] = dict(mass=M, count=m.sum(), com=com, vcom=(w[:, None] * v).sum(0) / M,
                      volume=(w / data["c_sph[1]"][m]).sum(),
                      extents=np.sqrt(np.sort(np.linalg.eigvalsh(S))[::-1].clip(0)),
                      id=data["id"][m].min())
    return out


def test_fragment_table_three_blocks(tmp_path):
    path, exp = write_blocks(tmp_path)
    step, fr = read_frame(path, -1)
    ids, table = fragments.analyse_frame(fr, rho="c_sph[1]")
    data, _ = three_blocks(0.5)
    block = exp["block"]
    hand = _hand_table(data, block, ["B", "A", "C"])  # by mass: 18, 16, 1
    assert len(table) == 3 and table.step == 1000
    for k, b in enumerate(["B", "A", "C"]):
        h = hand[b]
        assert table.id[k] == h["id"]
        assert table.mass[k] == pytest.approx(h["mass"])
        assert table.count[k] == h["count"]
        assert np.allclose(table.com[k], h["com"])
        assert np.allclose(table.vcom[k], h["vcom"])
        assert table.volume[k] == pytest.approx(h["volume"])
        assert np.allclose(table.extents[k], h["extents"])
    # and the numbers themselves (not only the same formula twice)
    assert list(table.mass) == [18.0, 16.0, 1.0]
    assert np.allclose(table.com[1], [1.5 + 0.5, 1.5, 0.0])           # A moved by 0.5 vx
    assert np.allclose(table.vcom, [[0, 2, 0], [1, 0, 0], [0, 0, -1]])
    assert np.allclose(table.volume, [9 * 2 / 2000, 16 / 1000, 2 * 0.5 / 500])
    assert np.allclose(table.extents[1], [np.sqrt(1.25), np.sqrt(1.25), 0])  # 0..3 lattice
    assert np.allclose(table.extents[0], [np.sqrt(2 / 3), np.sqrt(2 / 3), 0])
    assert np.allclose(table.extents[2], [0.5, 0, 0])
    assert np.allclose(table.density, [2000, 1000, 500])
    # per-node ids: smallest atom id of the block, failed (bridge) nodes 0
    for b in ("A", "B", "C"):
        assert set(ids[block == b]) == {hand[b]["id"]}
    assert np.all(ids[block == "bridge"] == 0)
    assert table.n_failed == 6 and table.failed_mass == pytest.approx(1.5)
    assert table.total_mass == pytest.approx(36.5)
    assert table.params["damage"] == "damage"


def test_threshold_damaged_types_and_fixed_length(tmp_path):
    path, exp = write_blocks(tmp_path)
    fr = read_frame(path, 0)[1]
    block = exp["block"]
    # bridge counted as undamaged: A, bridge and B join into one fragment
    ids, t = fragments.analyse_frame(fr, threshold=1.1)
    assert len(t) == 2 and t.mass[0] == pytest.approx(16 + 18 + 1.5)
    assert t.id[0] == exp["ids"][block == "A"].min()
    # the damage-0.5 node of A breaks it only with a threshold below 0.5
    _, t = fragments.analyse_frame(fr, threshold=0.5)
    assert t.n_failed == 7 and t.mass[1] == pytest.approx(15.0)
    # types: bridge (type 3) failed by type even when damage is ignored
    _, t = fragments.analyse_frame(fr, damage=None, damaged_types=(3,))
    assert list(t.mass) == [18.0, 16.0, 1.0]
    # without damage and types the bridge links everything but C
    _, t = fragments.analyse_frame(fr, damage=None)
    assert len(t) == 2 and t.n_failed == 0
    # fixed link length: 0.9 < spacing 1 -> every node its own fragment; 1.01 -> blocks
    _, t = fragments.analyse_frame(fr, length=0.9)
    assert len(t) == 16 + 9 + 2
    _, t = fragments.analyse_frame(fr, length=1.01, h=None)
    assert list(t.mass) == [18.0, 16.0, 1.0]
    # link factor: 0.8 * 2 * 0.6 = 0.96 < 1 breaks all links
    _, t = fragments.analyse_frame(fr, link=0.8)
    assert len(t) == 27


def test_link_uses_mean_smoothing_length():
    pos = np.array([[0.0, 0, 0], [1.0, 0, 0]])
    # 2 * (0.3 + 0.8)/2 = 1.1 > 1: linked (min h would not link, max h would)
    assert list(fragments.fragment_ids(pos, [5, 3], h=[0.3, 0.8])) == [3, 3]
    # 2 * (0.3 + 0.6)/2 = 0.9 < 1: not linked (max h = 0.6 would give 1.2 and link)
    assert list(fragments.fragment_ids(pos, [5, 3], h=[0.3, 0.6])) == [5, 3]
    # strict inequality at exactly the link length
    assert list(fragments.fragment_ids(pos, [5, 3], length=1.0)) == [5, 3]
    assert list(fragments.fragment_ids(pos, [5, 3], length=1.0 + 1e-9)) == [3, 3]
    with pytest.raises(ValueError, match="atom ids must be > 0"):
        fragments.fragment_ids(pos, [0, 1], length=2)
    with pytest.raises(ValueError, match="smoothing lengths"):
        fragments.fragment_ids(pos)


def test_chain_is_one_fragment_and_2d():
    # a zig-zag chain: friends of friends are one fragment even when the ends are far apart
    x = np.arange(50, dtype=float)
    pos = np.column_stack([x, 0.3 * (x % 2)])
    ids = np.arange(50, 0, -1)
    f = fragments.fragment_ids(pos, ids, h=np.full(50, 0.55))
    assert np.all(f == 1)
    f[:] = fragments.fragment_ids(pos, ids, h=np.full(50, 0.55),
                                  damage=np.where(x == 20, 1.0, 0.0))
    assert np.all(f[:20] == 31) and np.all(f[21:] == 1) and f[20] == 0
    t = fragments.fragment_table(f, 1.0, pos)  # 2-D positions, scalar mass
    assert list(t.mass) == [29.0, 20.0] and np.all(np.isnan(t.vcom)) and np.all(np.isnan(t.volume))
    assert t.com[0] == pytest.approx([35.0, 0.3 * 15 / 29, 0.0])  # 15 odd x in 21..49


def test_cumulative_mass_distribution():
    m, F = fragments.cumulative_mass_distribution([3.0, 1.0, 2.0], [0.5, 0.5])
    assert np.allclose(m, [0.5, 1.0, 2.0, 3.0])
    assert np.allclose(F, [1 / 7, 2 / 7, 4 / 7, 1.0])
    # ties collapse: F(m) counts every fragment of mass <= m
    m, F = fragments.cumulative_mass_distribution([1.0, 1.0, 2.0])
    assert np.allclose(m, [1.0, 2.0]) and np.allclose(F, [0.5, 1.0])
    # normalised by an initial mass larger than what is left
    m, F = fragments.cumulative_mass_distribution([1.0, 3.0], total_mass=8.0)
    assert np.allclose(F, [1 / 8, 4 / 8])
    with pytest.raises(ValueError):
        fragments.cumulative_mass_distribution([-1.0])
    rng = np.random.default_rng(3)
    masses = rng.lognormal(size=500)
    failed = rng.uniform(0, 0.01, size=200)
    m, F = fragments.cumulative_mass_distribution(masses, failed)
    assert np.all(np.diff(m) > 0) and np.all(np.diff(F) > 0)
    assert F[-1] == pytest.approx(1.0, rel=1e-14)
    # F(m) = direct sum over masses <= m
    for q in (10, 300, 650):
        assert F[q] == pytest.approx(np.concatenate([masses, failed])[
            np.concatenate([masses, failed]) <= m[q]].sum() / (masses.sum() + failed.sum()))


def test_fragment_linear_size():
    # 2-D, bar 5 wide: a 3 x 3 piece is 3 across; a 12 x 5 slab spans the bar
    # and its size is its length 12; at the crossover (5 x 5) both give 5
    s = fragments.fragment_linear_size([9.0, 60.0, 25.0, 0.0], dimension=2, width=5.0)
    assert np.allclose(s, [3.0, 12.0, 5.0, 0.0])
    # 3-D, square bar 2 x 2: a 1 x 1 x 1 cube and a 2 x 2 x 7 slab
    s = fragments.fragment_linear_size([1.0, 28.0], dimension=3, width=2.0)
    assert np.allclose(s, [1.0, 7.0])
    # no width: V^(1/d) throughout; 1-D: the length itself
    assert np.allclose(fragments.fragment_linear_size([8.0, 27.0]), [2.0, 3.0])
    assert np.allclose(fragments.fragment_linear_size([4.0], dimension=1, width=9.0), [4.0])
    # continuous and increasing across the crossover
    v = np.linspace(20.0, 30.0, 101)
    s = fragments.fragment_linear_size(v, dimension=2, width=5.0)
    assert np.all(np.diff(s) > 0) and np.max(np.abs(np.diff(s))) < 0.03
    for bad in ({"dimension": 4}, {"dimension": 2, "width": -1.0}, {"dimension": 1, "width": 0.0}):
        with pytest.raises(ValueError):
            fragments.fragment_linear_size([1.0], **bad)
    with pytest.raises(ValueError):
        fragments.fragment_linear_size([-1.0], dimension=2)


def test_mass_weighted_mean():
    # pieces of mass 1, 1, 2 with sizes 1, 3, 6: (1 + 3 + 12) / 4
    assert fragments.mass_weighted_mean([1.0, 3.0, 6.0], [1.0, 1.0, 2.0]) == pytest.approx(4.0)
    # a chip of negligible mass does not move it; the number mean would halve
    assert fragments.mass_weighted_mean([10.0, 0.01], [1.0, 1e-9]) == pytest.approx(10.0)
    assert math.isnan(fragments.mass_weighted_mean([], []))
    with pytest.raises(ValueError):
        fragments.mass_weighted_mean([1.0, 2.0], [1.0])
    with pytest.raises(ValueError):
        fragments.mass_weighted_mean([1.0], [-1.0])


def test_table_mass_distribution_and_csv(tmp_path):
    path, _ = write_blocks(tmp_path)
    _, t = fragments.analyse_frame(read_frame(path)[1], rho="c_sph[1]")
    m, F = t.cumulative_mass_distribution()
    assert np.allclose(m, [0.25, 1.0, 16.0, 18.0])
    assert np.allclose(F, np.array([1.5, 2.5, 18.5, 36.5]) / 36.5)
    out = os.path.join(tmp_path, "t.csv")
    t.to_csv(out)
    arr = np.genfromtxt(out, delimiter=",", names=True, comments="#")
    assert list(arr["mass"]) == [18.0, 16.0, 1.0]
    assert list(arr["id"]) == list(t.id)
    assert np.allclose(arr["density"], [2000, 1000, 500])
    assert "failed_nodes 6" in open(out).read()


def test_probe_velocity(tmp_path):
    path = write_tube(tmp_path)
    d = LammpsDump(path)
    fr0 = d[0]
    axis = (0.3, -0.2)
    v, n, sel = fragments.probe_velocity(fr0, 2.0, 0.05, 0.05, axis=axis)
    assert n == 36 and v == pytest.approx(100 * 1.2 + 10 * 2.0)  # tangential part drops out
    v, n, _ = fragments.probe_velocity(fr0, 1.0, 0.05, 0.15, axis=axis)
    assert n == 72 and v == pytest.approx(100 * 1.15 + 10.0)
    # an explicit outer radius; only the plug (type 2) when asked for it
    v, n, _ = fragments.probe_velocity(fr0, 2.0, 0.05, 0.2, r_out=0.6, axis=axis, types=[2])
    assert n == 36 and v == pytest.approx(1000.0)
    # the wrong axis gives a different (wrong) answer: the test can fail
    v_bad, _, _ = fragments.probe_velocity(fr0, 2.0, 0.05, 0.05, axis=(0, 0))
    assert abs(v_bad - 140.0) > 1.0
    h = fragments.probe_histories(d, [2.0, 3.0], 0.05, 0.05, axis=axis, types=[1])
    assert list(h.step) == [0, 500]
    assert np.allclose(h.vr[0], [140.0, 150.0])
    # initial selection follows the same nodes (A = 200 in frame 1); the debris is ignored
    assert np.allclose(h.vr[1], [200 * 1.2 + 20, 200 * 1.2 + 30])
    assert np.all(h.count == 36)
    cur = fragments.probe_histories(d, [2.0], 0.05, 0.05, axis=axis, select="current")
    assert cur.vr[1, 0] == pytest.approx(1e4)  # re-selection picks the debris
    text = h.to_csv()
    assert text.splitlines()[0] == "step,time,vr_z2,vr_z3,n_z2,n_z3"


# --------------------------------------------------------------------------
# HDF5 catalogue and H5MD
# --------------------------------------------------------------------------

def test_catalog_round_trip(tmp_path):
    import h5py

    path, _ = write_blocks(tmp_path)
    out = os.path.join(tmp_path, "cat.h5")
    with pytest.warns(UserWarning, match="no simulated time"):
        n = catalog.dump_to_catalog(path, out, snapshot_frames=[-1], rho="c_sph[1]")
    assert n == 2
    with h5py.File(out, "r") as f:
        assert f.attrs["layout"] == catalog.LAYOUT and f.attrs["layout_version"] == 1
        assert sorted(f["fragments"]) == ["step_0", "step_1000"]
        g = f["fragments/step_1000"]
        assert g.attrs["step"] == 1000 and np.isnan(g.attrs["time"])
        assert g.attrs["n_fragments"] == 3 and g.attrs["n_failed"] == 6
        for name, shape in (("id", (3,)), ("mass", (3,)), ("count", (3,)), ("com", (3, 3)),
                            ("vcom", (3, 3)), ("volume", (3,)), ("extents", (3, 3)),
                            ("failed_masses", (6,))):
            assert g[name].shape == shape, name
        assert g["id"].dtype == np.int64 and g["count"].dtype == np.int64
        assert list(g["mass"][()]) == [18.0, 16.0, 1.0]
        s = f["snapshots/step_1000"]
        assert set(s) == set(BLOCK_COLUMNS) | {"fragment"}
        assert np.allclose(s.attrs["box_lo"], -50)
        assert list(f["snapshots"]) == ["step_1000"]
    tables = catalog.read_catalog(out)
    assert list(tables) == [0, 1000]
    _, ref = fragments.analyse_frame(read_frame(path)[1], rho="c_sph[1]")
    got = tables[1000]
    for a in ("id", "mass", "count", "com", "vcom", "volume", "extents", "failed_masses"):
        assert np.array_equal(getattr(got, a), getattr(ref, a)), a
    assert got.total_mass == ref.total_mass and got.step == 1000 and got.time is None
    assert got.params["damage"] == "damage"
    snap = catalog.read_snapshot(out, 1000)
    fr = read_frame(path)[1]
    assert np.array_equal(snap["c_sph[1]"], fr["c_sph[1]"])
    assert np.array_equal(snap["fragment"], fragments.analyse_frame(fr)[0])
    with pytest.raises(KeyError, match="no snapshot for step 0"):
        catalog.read_snapshot(out, 0)
    other = os.path.join(tmp_path, "other.h5")
    h5py.File(other, "w").close()
    with pytest.raises(ValueError, match="not a sphfailure fragment catalogue"):
        catalog.read_catalog(other)


def test_h5md_round_trip_si(tmp_path):
    import MDAnalysis as mda

    path, _ = write_blocks(tmp_path)
    out = os.path.join(tmp_path, "traj.h5md")
    n = catalog.dump_to_h5md(path, out, extra_columns=["c_sph[1]", "damage"], units="si",
                             dt=1e-7, mdanalysis=True)
    assert n == 2
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        u = mda.Universe(out)
    assert u.trajectory.n_frames == 2 and u.atoms.n_atoms == 33
    assert u.trajectory.units["length"] == "Angstrom"
    for k, ts in enumerate(u.trajectory):
        step, fr = read_frame(path, k)
        assert ts.data["step"] == step
        assert ts.time == pytest.approx(step * 1e-7 * 1e12, rel=1e-6)  # ps
        assert np.allclose(ts.positions, positions(fr) * 1e10, rtol=1e-6, atol=1e10 * 1e-6)
        assert np.allclose(ts.velocities,
                           np.column_stack([fr["vx"], fr["vy"], fr["vz"]]) * 1e-2, rtol=1e-6)
        assert np.allclose(ts.data["c_sph[1]"], fr["c_sph[1]"])
        assert "type" not in ts.data  # the H5MD species element, not an observable
        assert np.allclose(ts.data["box_lo"], -50e10)
        assert np.allclose(ts.dimensions, [100e10, 100e10, 100e10, 90, 90, 90], rtol=1e-6)


def test_h5md_raw_numbers(tmp_path):
    from MDAnalysis.coordinates.H5MD import H5MDReader

    path, _ = write_blocks(tmp_path)
    out = os.path.join(tmp_path, "raw.h5md")
    with pytest.raises(DumpError, match="no simulated time"):  # neither ITEM: TIME nor dt
        catalog.dump_to_h5md(path, out, units="none")
    catalog.dump_to_h5md(path, out, units="none", dt=2.0, mdanalysis=True)
    r = H5MDReader(out, convert_units=False)
    ts = r[1]
    fr = read_frame(path, 1)[1]
    assert np.allclose(ts.positions, positions(fr), atol=1e-6)
    assert ts.time == 2000.0  # step * dt
    assert set(ts.data) >= {"box_lo", "step"}
    with pytest.raises(DumpColumnError):
        catalog.dump_to_h5md(path, out, extra_columns=["nope"])


# --------------------------------------------------------------------------
# plots
# --------------------------------------------------------------------------

PNG = b"\x89PNG\r\n\x1a\n"


def test_scatter_plots_written(tmp_path):
    path, exp = write_blocks(tmp_path)
    fr = read_frame(path)[1]
    for color in ("c_sph[1]", "damage", "fragment"):
        out = os.path.join(tmp_path, f"scatter_{color[:3]}.png")
        fig = plots.scatter_frame(fr, color=color, output=out)
        assert open(out, "rb").read(8) == PNG and os.path.getsize(out) > 2000
    ax = fig.axes[0]
    assert "3 fragments" in [t.get_text() for t in ax.texts]
    with pytest.raises(DumpColumnError, match="colour column"):
        plots.scatter_frame(fr, color="strain", output=None)


def test_fragment_colors_categorical():
    ids = np.array([0, 5, 5, 9, 0, 12, 9])
    cols, n = plots.fragment_colors(ids)
    assert n == 3
    assert np.allclose(cols[ids == 0], plots.FAILED_COLOR)
    distinct = {tuple(c) for c in cols[ids > 0]}
    assert len(distinct) == 3
    assert tuple(cols[1]) == tuple(cols[2]) and tuple(cols[3]) == tuple(cols[6])


def test_mass_distribution_plot(tmp_path):
    path, _ = write_blocks(tmp_path)
    _, t = fragments.analyse_frame(read_frame(path)[1])
    m, F = fragments.cumulative_mass_distribution([1, 2, 3, 4])
    out = os.path.join(tmp_path, "massdist.png")
    fig = plots.plot_mass_distributions([("blocks", t), ("hand", m, F, 10.0)], out,
                                        marker=plots.grady_kipp_marker_mass(0.081, 100.0),
                                        marker_label="Grady-Kipp", normalise=True)
    assert open(out, "rb").read(8) == PNG
    ax = fig.axes[0]
    assert [l.get_label() for l in ax.get_lines()][:2] == ["blocks", "hand"]
    vline = ax.get_lines()[-1]
    assert vline.get_xdata()[0] == pytest.approx(8.1 / 36.5)  # normalised by the first run
    with pytest.raises(ValueError, match="total mass"):
        plots.plot_mass_distributions([("x", m, F)], None, normalise=True)


# --------------------------------------------------------------------------
# thermo output of logs
# --------------------------------------------------------------------------

LOG = """LAMMPS (22 Jul 2025 - Update 4)
units si
thermo_style custom step time c_frags v_x
run 20
   Step          Time          c_frags          v_x
         0   0                      1   1.5
WARNING: a warning inside the block (src/x.cpp:1)
        10   1e-07                  2   nan
1 2 3
        20   2e-07                  3   -inf
Loop time of 0.1 on 2 procs for 20 steps with 100 atoms

run 10
   Step          Time          c_frags          v_x
        20   2e-07                  3   4
        30   3e-07                  4   5
ERROR: something went wrong (src/y.cpp:2)
Last input line: run 10
"""


def test_thermo_reader(tmp_path):
    from sphfailure.logs import parse_thermo, read_thermo

    path = tmp_path / "log.lammps"
    path.write_text(LOG)
    runs = read_thermo(path)
    assert len(runs) == 2 and len(parse_thermo(LOG)) == 2
    first, second = runs
    assert list(first) == ["Step", "Time", "c_frags", "v_x"]
    np.testing.assert_array_equal(first["Step"], [0, 10, 20])
    np.testing.assert_array_equal(first["c_frags"], [1, 2, 3])
    # the NaN and inf rows are kept; the warning and the printed "1 2 3" are not rows
    assert first["v_x"][0] == 1.5 and np.isnan(first["v_x"][1]) and first["v_x"][2] == -np.inf
    # a run stopped by an error keeps the rows printed before it
    np.testing.assert_array_equal(second["Step"], [20, 30])
    assert parse_thermo("no thermo here\n") == []


def test_thermo_reader_agrees_with_lammps_logfile(tmp_path):
    """lammps.formats.LogFile reads the same numbers where it can (no NaN,
    no stray numeric lines)."""
    from lammps.formats import LogFile

    from sphfailure.logs import read_thermo

    text = "\n".join(l for l in LOG.splitlines()
                     if l.strip() not in ("1 2 3",) and "nan" not in l and "inf" not in l)
    path = tmp_path / "log.clean"
    path.write_text(text + "\n")
    ours, theirs = read_thermo(path), LogFile(str(path)).runs
    assert len(ours) == 2 and len(theirs) == 1     # LogFile drops a run without "Loop time"
    for k, v in theirs[0].items():
        np.testing.assert_array_equal(ours[0][k], v)


def test_offline_fragments_visibility_and_prior():
    """fragment_ids as compute sph/fragment/atom with cracks visibility and history"""
    from sphfailure.fragments import fragment_ids
    dx = 1.0e-3
    gx, gy = np.meshgrid(np.arange(20) + 0.5, np.arange(6) + 0.5)
    pos = np.column_stack([gx.ravel() * dx, gy.ravel() * dx, np.zeros(gx.size)])
    h = np.full(len(pos), 1.3 * dx)
    vol = np.full(len(pos), dx * dx)
    column = np.isclose(pos[:, 0], 10.5 * dx)
    damage = np.where(column, 1.0, 0.0)
    # the kernel reaches across a failed column one node wide: one fragment by distance
    assert len(np.unique(fragment_ids(pos, h=h, damage=damage))) == 2    # (0 and one ID)
    cut = fragment_ids(pos, h=h, damage=damage, visibility=True, volumes=vol)
    assert len(np.unique(cut[cut > 0])) == 2
    assert np.all(cut[pos[:, 0] < 10 * dx] == cut[0])
    # a hole (one failed node) does not split
    hole = np.zeros(len(pos))
    hole[np.flatnonzero(column)[2]] = 1.0
    one = fragment_ids(pos, h=h, damage=hole, visibility=True, volumes=vol)
    assert len(np.unique(one[one > 0])) == 1
    # prior IDs: two halves named apart earlier stay apart, though linked
    prior = np.where(pos[:, 0] < 10 * dx, 1, 2)
    two = fragment_ids(pos, h=h, prior=prior)
    assert len(np.unique(two)) == 2
    with pytest.raises(ValueError, match="volumes"):
        fragment_ids(pos, h=h, damage=damage, visibility=True)
