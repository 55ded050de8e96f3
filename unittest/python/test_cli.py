"""Tests of the command line (python -m sphfailure ...)."""

import subprocess
import sys

import numpy as np
import pytest

from sphfailure import catalog
from sphfailure.cli import main
from test_postprocess import PNG, write_blocks, write_tube

SUBCOMMANDS = ("fragments", "massdist", "plot", "catalog", "h5md", "probes")


def run_module(*args, cwd=None):
    """``python -m sphfailure ARGS`` with the installed package (its compiled
    parts, the plugin and the model library, are not in the source tree)."""
    return subprocess.run([sys.executable, "-m", "sphfailure", *args], capture_output=True,
                          text=True, cwd=cwd, timeout=300)


def test_module_help_and_subcommand_help():
    r = run_module("--help")
    assert r.returncode == 0
    for sub in SUBCOMMANDS:
        assert sub in r.stdout
    for sub in SUBCOMMANDS:
        r = run_module(sub, "--help")
        assert r.returncode == 0, r.stderr
        assert "usage: sphfailure " + sub in r.stdout


def test_module_missing_dump_no_traceback(tmp_path):
    r = run_module("fragments", str(tmp_path / "absent.dump"))
    assert r.returncode == 1
    assert "Traceback" not in r.stderr
    assert r.stderr.strip() == f"sphfailure fragments: error: {tmp_path / 'absent.dump'}: " \
                               "no such file"


def test_usage_errors_exit_2(capsys):
    with pytest.raises(SystemExit) as e:
        main([])
    assert e.value.code == 2
    with pytest.raises(SystemExit) as e:
        main(["plot", "x.dump"])  # --output is required
    assert e.value.code == 2
    assert "--output" in capsys.readouterr().err


@pytest.mark.parametrize("sub", SUBCOMMANDS)
def test_malformed_dump_every_subcommand(tmp_path, capsys, sub):
    bad = tmp_path / "bad.dump"
    bad.write_text("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n5\nITEM: BOX BOUNDS pp pp pp\n"
                   "0 1\n0 1\n0 1\nITEM: ATOMS id type x y z\n1 1 0 0 0\n2 1 0.5 0 0\n")
    extra = {"fragments": [], "massdist": ["-o", str(tmp_path / "m.png")],
             "plot": ["-o", str(tmp_path / "p.png")], "catalog": ["-o", str(tmp_path / "c.h5")],
             "h5md": ["-o", str(tmp_path / "t.h5md")], "probes": ["--z", "0"]}[sub]
    rc = main([sub, str(bad), *extra])
    err = capsys.readouterr().err
    assert rc == 1
    assert f"sphfailure {sub}: error: {bad}: truncated dump: frame 0" in err
    assert "declares 5 atoms but the file ends after 2 atom lines" in err
    assert "Traceback" not in err


def test_fragments_table_csv_and_h5(tmp_path, capsys):
    path, exp = write_blocks(tmp_path)
    rc = main(["fragments", path, "--rho", "c_sph[1]"])
    out = capsys.readouterr()
    assert rc == 0
    assert "3 fragments, 6 failed nodes" in out.out
    csv = str(tmp_path / "t.csv")
    assert main(["fragments", path, "--frame", "0", "--rho", "c_sph[1]", "-o", csv, "-q"]) == 0
    arr = np.genfromtxt(csv, delimiter=",", names=True, comments="#")
    assert list(arr["mass"]) == [18.0, 16.0, 1.0]
    assert np.allclose(arr["com_x"], [11.0, 1.5, 20.5])  # frame 0: not moved
    assert np.allclose(arr["volume"], [0.009, 0.016, 0.002])
    assert list(arr["count"]) == [9, 16, 2]
    h5 = str(tmp_path / "t.h5")
    ids_out = str(tmp_path / "ids.txt")
    assert main(["fragments", path, "--step", "1000", "-o", h5, "--ids-output", ids_out]) == 0
    t = catalog.read_catalog(h5)[1000]
    assert list(t.mass) == [18.0, 16.0, 1.0]
    ids = np.loadtxt(ids_out, dtype=int)
    assert ids.shape == (33, 2) and np.sum(ids[:, 1] == 0) == 6
    # threshold above the bridge damage merges A, bridge and B
    assert main(["fragments", path, "--frame", "0", "--threshold", "1.5", "-o", csv, "-q"]) == 0
    arr = np.genfromtxt(csv, delimiter=",", names=True, comments="#")
    assert list(arr["mass"]) == [35.5, 1.0]
    # failed by type, damage ignored
    assert main(["fragments", path, "--damage", "none", "--damaged-types", "3", "-o", csv,
                 "-q"]) == 0
    assert list(np.genfromtxt(csv, delimiter=",", names=True)["mass"]) == [18.0, 16.0, 1.0]


def test_fragments_user_errors(tmp_path, capsys):
    path, _ = write_blocks(tmp_path)
    assert main(["fragments", path, "--h", "smooth"]) == 1
    err = capsys.readouterr().err
    assert "no column 'smooth' in the dump (available: id type x y z vx vy vz mass c_sph[1] " \
           "damage h)" in err
    assert main(["fragments", path, "--frame", "5"]) == 1
    assert "frame 5 out of range (the dump has 2 frames)" in capsys.readouterr().err
    assert main(["fragments", path, "--step", "3"]) == 1
    assert "no frame with timestep 3" in capsys.readouterr().err
    assert main(["fragments", path, "-o", str(tmp_path / "nodir" / "t.csv")]) == 1
    assert "does not exist" in capsys.readouterr().err
    assert main(["fragments", path, "-o", str(tmp_path / "t.xlsx")]) == 1
    assert "use a .csv or .h5" in capsys.readouterr().err


def test_massdist_png_and_csv(tmp_path, capsys):
    path, _ = write_blocks(tmp_path)
    cat = str(tmp_path / "cat.h5")
    assert main(["catalog", path, "-o", cat, "-q"]) == 0
    png = str(tmp_path / "m.png")
    csv = str(tmp_path / "m.csv")
    rc = main(["massdist", path, cat, "-o", png, "--csv", csv, "--labels", "dump", "catalog",
               "--gk-params", str(0.4 * 5821), "8.8e10", "2.63", "100", "--gk-factor", "10",
               "--normalise"])
    err = capsys.readouterr().err
    assert rc == 0, err
    assert "run 2/2" in err  # progress
    assert open(png, "rb").read(8) == PNG
    rows = np.genfromtxt(csv, delimiter=",", names=True, dtype=None, encoding="utf-8")
    for run in ("dump", "catalog"):
        r = rows[rows["run"] == run]
        assert np.allclose(r["mass"], [0.25, 1.0, 16.0, 18.0])
        assert np.allclose(r["cumulative_fraction"], np.array([1.5, 2.5, 18.5, 36.5]) / 36.5)
    assert main(["massdist", path, "-o", png, "--gk-size", "0.1"]) == 1
    assert "needs --gk-factor" in capsys.readouterr().err
    assert main(["massdist", path, path, "-o", png, "--labels", "one"]) == 1
    assert "1 labels for 2 runs" in capsys.readouterr().err


def test_plot_png(tmp_path, capsys):
    path, _ = write_blocks(tmp_path)
    for color in ("c_sph[1]", "fragment", "damage"):
        png = str(tmp_path / f"p_{color[:2]}.png")
        assert main(["plot", path, "--color", color, "-o", png, "-q"]) == 0
        assert open(png, "rb").read(8) == PNG
    assert main(["plot", path, "--color", "strain", "-o", png]) == 1
    assert "no column 'strain'" in capsys.readouterr().err


@pytest.mark.filterwarnings("ignore:there is no reference attributes")
def test_catalog_and_h5md(tmp_path, capsys):
    import MDAnalysis as mda

    path, _ = write_blocks(tmp_path)
    cat = str(tmp_path / "cat.h5")
    rc = main(["catalog", path, "-o", cat, "--snapshot-frames", "-1",
               "--snapshot-columns", "x", "y", "damage", "--rho", "c_sph[1]"])
    err = capsys.readouterr().err
    assert rc == 0 and "frame 2/2 (step 1000) done" in err
    tables = catalog.read_catalog(cat)
    assert sorted(tables) == [0, 1000]
    assert np.allclose(tables[0].volume, [0.009, 0.016, 0.002])
    snap = catalog.read_snapshot(cat, 1000)
    assert set(snap) == {"x", "y", "damage", "fragment", "attrs"}
    out = str(tmp_path / "t.h5md")
    rc = main(["h5md", path, "-o", out, "--columns", "damage", "--dt", "1e-7", "--mdanalysis"])
    err = capsys.readouterr().err
    assert rc == 0 and "assuming LAMMPS units si" in err
    u = mda.Universe(out)
    assert u.trajectory.n_frames == 2
    u.trajectory[1]
    assert u.trajectory.ts.data["step"] == 1000
    assert u.trajectory.ts.time == pytest.approx(1000 * 1e-7 * 1e12)  # ps
    assert set(u.trajectory.ts.data) >= {"damage"}
    import h5py

    with h5py.File(out, "r") as f:
        assert f["particles/trajectory/species/value"].shape == (2, 33)
    rc = main(["h5md", path, "-o", out, "--columns", "damage", "--dt", "1e-7"])
    assert rc == 0
    with h5py.File(out, "r") as f:
        assert f["particles/all/position/value"].attrs["unit"] == "m"
        assert f["particles/all/box"].attrs["dimension"] == 3
    assert main(["h5md", path, "-o", out, "--columns", "nope"]) == 1
    assert "no column 'nope'" in capsys.readouterr().err


def test_probes_csv(tmp_path, capsys):
    path = write_tube(tmp_path)
    out = str(tmp_path / "p.csv")
    rc = main(["probes", path, "--z", "2.0", "3.0", "--dz", "0.05", "--dr", "0.05",
               "--axis", "0.3", "-0.2", "--types", "1", "-o", out])
    assert rc == 0, capsys.readouterr().err
    arr = np.genfromtxt(out, delimiter=",", names=True, comments="#")
    assert list(arr["step"]) == [0, 500]
    assert np.allclose(arr["vr_z2"], [140.0, 260.0]) and np.allclose(arr["vr_z3"], [150, 270])
    assert list(arr["n_z2"]) == [36, 36]
    # default band sizes from h: eta_max * mean h = 2 * 0.05 = 0.1 (printed to stdout)
    rc = main(["probes", path, "--z", "2.0", "--axis", "0.3", "-0.2", "--types", "1"])
    cap = capsys.readouterr()
    assert rc == 0
    lines = [l for l in cap.out.splitlines() if not l.startswith("#")]
    assert lines[0] == "step,time,vr_z2,n_z2" and len(lines) == 3
    assert int(lines[1].split(",")[-1]) > 36  # a wider band than above
    rc = main(["probes", path, "--z", "99", "--dz", "0.05", "--dr", "0.05"])
    assert rc == 0 and "no nodes selected for probe(s) at z = 99" in capsys.readouterr().err
