"""What a new user meets first: the plugin loaded once, simulated time in every
dump and in everything made from it, the fragment catalogue of the demo's own
dumps, H5MD files that other readers understand, progress of long runs, and
figures labelled with units and times."""

import glob
import os
import re
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from sphtest import LMP, POTENTIALS, ROOT, run_lammps
from sphfailure import catalog
from sphfailure.cli import main
from sphfailure.dumps import DumpError, LammpsDump
from test_postprocess import BLOCK_COLUMNS, three_blocks, write_blocks, write_dump

# --------------------------------------------------------------------------
# the plugin is loaded once
# --------------------------------------------------------------------------

TINY = "units si\nprint 'tiny input done'\n"


def _env(**kw):
    env = dict(os.environ, OMP_NUM_THREADS="1", LAMMPS_POTENTIALS=POTENTIALS)
    env.pop("LAMMPS_PLUGIN_PATH", None)
    env.update(kw)
    return env


@pytest.mark.parametrize("preset", [False, True])
def test_lmp_loads_the_plugin_once(tmp_path, preset):
    import sphfailure

    (tmp_path / "in.tiny").write_text(TINY)
    env = _env(LAMMPS_PLUGIN_PATH=sphfailure.plugin_dir()) if preset else _env()
    out = subprocess.run([LMP, "-in", "in.tiny", "-log", "none"], cwd=tmp_path, env=env,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "tiny input done" in out.stdout
    assert out.stdout.count("Loaded 1 plugins") == 1, out.stdout


def test_python_lammps_loads_the_plugin_once(tmp_path):
    code = textwrap.dedent("""
        import sphfailure, lammps
        lmp = lammps.lammps(cmdargs=["-log", "none", "-nocite"])
        print("styles", sum(1 for s, n in lmp.available_plugins() if n == "sph/solid"))
        lmp.close()
    """)
    out = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=_env(),
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stdout + out.stderr
    assert out.stdout.count("Loaded 1 plugins") == 1, out.stdout
    assert "styles 2" in out.stdout  # pair and fix sph/solid


# --------------------------------------------------------------------------
# simulated time in every example dump
# --------------------------------------------------------------------------

def _commands(path):
    """Commands of an input file, continuation lines (&) joined, comments dropped."""
    cmds, cur = [], ""
    for line in open(path):
        line = line.split("#", 1)[0].rstrip()
        if line.endswith("&"):
            cur += line[:-1] + " "
            continue
        cur += line
        if cur.strip():
            cmds.append(cur.split())
        cur = ""
    return cmds


def test_every_example_dump_writes_time():
    inputs = sorted(glob.glob(os.path.join(ROOT, "examples", "*", "in.*")))
    assert len(inputs) >= 8
    n = 0
    for path in inputs:
        cmds = _commands(path)
        timed = set()
        for c in cmds:
            if c[0] == "dump_modify" and "time" in c and c[c.index("time") + 1] == "yes":
                timed.add(c[1])
        for c in cmds:
            if c[0] == "dump":
                n += 1
                assert c[1] in timed, f"{path}: dump {c[1]} has no 'dump_modify {c[1]} time yes'"
            elif c[0] == "write_dump":
                n += 1
                assert "modify" in c and "time" in c[c.index("modify"):] and \
                    c[c.index("time", c.index("modify")) + 1] == "yes", \
                    f"{path}: write_dump without 'modify time yes'"
    assert n >= 10


def test_problem_builder_dump_has_time(tmp_path):
    from sphfailure.problems import tensile_rod
    from sphfailure.session import Session

    path = str(tmp_path / "rod.dump")
    with Session() as s:
        tensile_rod(s, nx=12, v0=10.0, dump=path, dump_every=5)
        s.run(10)
    dump = LammpsDump(path)
    assert dump[0].time == 0.0
    assert dump[-1].time > 0.0 and dump[-1].step == 10


def test_no_time_warns_in_the_catalogue_and_h5md_refuses(tmp_path, capsys):
    path, _ = write_blocks(tmp_path)
    with pytest.warns(UserWarning, match="no simulated time"):
        catalog.dump_to_catalog(path, str(tmp_path / "c.h5"))
    with pytest.raises(DumpError, match="no simulated time.*time yes"):
        catalog.dump_to_h5md(path, str(tmp_path / "t.h5md"))
    assert not os.path.exists(tmp_path / "t.h5md")
    assert main(["catalog", path, "-o", str(tmp_path / "c2.h5"), "-q"]) == 0
    assert "no simulated time" in capsys.readouterr().err
    assert main(["h5md", path, "-o", str(tmp_path / "t.h5md"), "-q"]) == 1
    assert "no simulated time" in capsys.readouterr().err
    # with the time in the dump (or a dt) there is no complaint
    timed = str(tmp_path / "timed.dump")
    f0, _ = three_blocks(0.0)
    f1, _ = three_blocks(0.5)
    write_dump(timed, [(0, f0), (1000, f1)], BLOCK_COLUMNS, time_item=[0.0, 1.25e-4])
    assert main(["catalog", timed, "-o", str(tmp_path / "c3.h5"), "-q"]) == 0
    assert "no simulated time" not in capsys.readouterr().err
    tables = catalog.read_catalog(str(tmp_path / "c3.h5"))
    assert tables[1000].time == 1.25e-4


# --------------------------------------------------------------------------
# the demo's own dumps: catalogue, figures
# --------------------------------------------------------------------------

@pytest.fixture(scope="module")
def demo_run(tmp_path_factory):
    """examples/tensile_rod/in.tensile_rod, 20x5 nodes to 40 us: one snapshot
    (37.5 us) in rod.dump and the final state in rod.final.dump."""
    wd = str(tmp_path_factory.mktemp("demo"))
    script = open(os.path.join(ROOT, "examples", "tensile_rod", "in.tensile_rod")).read()
    run_lammps(script, wd, variables={"nx": 20, "tend": "40e-6", "out": "rod"})
    return wd


def test_catalog_of_the_demo_dumps(demo_run, tmp_path, capsys):
    import h5py

    snap, final = os.path.join(demo_run, "rod.dump"), os.path.join(demo_run, "rod.final.dump")
    cat = str(tmp_path / "rod.h5")
    assert main(["catalog", snap, final, "--snapshot-frames", "-1", "-o", cat]) == 0, \
        capsys.readouterr().err
    err = capsys.readouterr().err
    assert "no simulated time" not in err
    dump = LammpsDump([snap, final])
    assert len(dump) == 2 and "fragment" in dump.columns
    t_snap, t_final = dump[0].time, dump[1].time
    assert t_snap == pytest.approx(37.5e-6, rel=0.05) and t_final > 40e-6
    with h5py.File(cat, "r") as f:
        assert f.attrs["units"] == "si" and f.attrs["units_source"] == "dump"
        groups = sorted(f["fragments"].values(), key=lambda g: g.attrs["step"])
        assert [g.attrs["time"] for g in groups] == [t_snap, t_final]
        g = groups[-1]
        assert g.attrs["time_unit"] == "s"
        assert g["mass"].attrs["unit"] == "kg" and g["com"].attrs["unit"] == "m"
        assert g["vcom"].attrs["unit"] == "m/s" and g["volume"].attrs["unit"] == "m^3"
        (s,) = f["snapshots"].values()
        assert s.attrs["time"] == t_final
        assert "fragment" in s and "fragment_dump" in s
        assert list(s.attrs["renamed"]) == ["fragment -> fragment_dump"]
        # the dump's own column is kept as it was
        final_frame = LammpsDump(final)[0]
        assert np.array_equal(s["fragment_dump"][()], final_frame["fragment"])
        assert s["x"].attrs["unit"] == "m" and s["rho"].attrs["unit"] == "kg/m^3"
        assert len(s["fragment"]) == 100
    leftovers = [p for p in os.listdir(tmp_path) if p != "rod.h5"]
    assert leftovers == []


def test_catalog_write_is_atomic(tmp_path):
    import h5py

    path, _ = write_blocks(tmp_path)
    out = str(tmp_path / "cat.h5")
    with h5py.File(out, "w") as f:
        f.attrs["layout"] = catalog.LAYOUT
        f.attrs["marker"] = "older file"
    with pytest.raises(DumpError):  # fails in the middle: after the first table
        with pytest.warns(UserWarning):
            catalog.dump_to_catalog(path, out, snapshot_frames=[-1],
                                    snapshot_columns=["x", "no_such_column"])
    with h5py.File(out, "r") as f:
        assert f.attrs["marker"] == "older file" and "fragments" not in f
    assert sorted(os.listdir(tmp_path)) == ["blocks.dump", "cat.h5"]


def test_demo_figures_titled_by_time_with_units(demo_run):
    from sphfailure.plots import scatter_frame

    frame = LammpsDump(os.path.join(demo_run, "rod.dump"))[0]
    fig = scatter_frame(frame, color="rho")
    ax = fig.axes[0]
    assert ax.get_xlabel() == "x (m)" and ax.get_ylabel() == "y (m)"
    assert fig.axes[1].get_ylabel() == "rho (kg/m^3)"  # the colour bar
    m = re.fullmatch(r"rho, t = ([0-9.]+) us", ax.get_title())
    assert m and float(m.group(1)) == pytest.approx(frame.time * 1e6, rel=1e-3)
    assert "step" not in ax.get_title()
    # without a time the title says the step
    frame.time = None
    assert scatter_frame(frame, color="damage").axes[0].get_title() == \
        f"damage, step {frame.step}"


def test_demo_analysis_titles(demo_run, tmp_path):
    import importlib.util

    spec = importlib.util.spec_from_file_location(
        "rod_analyze", os.path.join(ROOT, "examples", "tensile_rod", "analyze.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    titles = []
    import sphfailure.plots as plots

    orig = plots.scatter_frame

    def spy(frame, **kw):
        titles.append(kw.get("title"))
        return orig(frame, **kw)

    mod.scatter_frame = spy
    res, _ = mod.analyse_run(os.path.join(demo_run, "rod"), 10.0, str(tmp_path))
    assert titles and all(re.search(r"t = [0-9.]+ us$", t) for t in titles), titles
    assert not any("t = 0 us" in t or "step" in t for t in titles)


def test_massdist_grady_kipp_legend_and_axis_units(tmp_path):
    from sphfailure import plots

    captured = {}
    orig = plots.plot_mass_distributions

    def spy(*a, **kw):
        fig = orig(*a, **kw)
        captured["fig"] = fig
        return fig

    path, _ = write_blocks(tmp_path)
    plots.plot_mass_distributions = spy
    try:
        rc = main(["massdist", path, "-o", str(tmp_path / "m.png"), "-q", "--gk-size", "2.5",
                   "--gk-factor", "4.0", "--rho", "c_sph[1]"])
    finally:
        plots.plot_mass_distributions = orig
    assert rc == 0
    ax = captured["fig"].axes[0]
    assert ax.get_xlabel() == "fragment mass (kg)"
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "Grady-Kipp L = 2.5 m, mass 10 kg" in labels


# --------------------------------------------------------------------------
# H5MD
# --------------------------------------------------------------------------

def _rod_like_dump(tmp_path):
    """A 2-D dump in si units with time (x y only, boundary ss ss pp), types that
    change between frames (conversion to the damaged species)."""
    path = str(tmp_path / "rod2d.dump")
    n = 12
    rng = np.random.default_rng(3)
    frames = []
    for k in range(3):
        frames.append((100 * k, {
            "id": np.arange(1, n + 1), "type": np.where(np.arange(n) < 2 * k, 2, 1),
            "x": 0.01 * np.arange(n) + 1e-9 * k + 1e-13 * rng.random(n),
            "y": 0.002 * (np.arange(n) % 3), "vx": np.linspace(-10, 10, n),
            "vy": np.zeros(n), "rho": np.full(n, 7900.0 + k), "damage": np.full(n, 0.1 * k)}))
    write_dump(path, frames, ["id", "type", "x", "y", "vx", "vy", "rho", "damage"],
               box=((-0.1, 0.2), (0.0, 0.05), (-0.5, 0.5)), boundary="ss ss pp",
               time_item=[0.0, 1.5e-6, 3.0e-6], units_item="si")
    return path, frames


def test_h5md_real_dimension_boundary_si_units_float64_species(tmp_path):
    import h5py

    path, frames = _rod_like_dump(tmp_path)
    out = str(tmp_path / "rod.h5md")
    assert catalog.dump_to_h5md(path, out, extra_columns=["rho", "damage"]) == 3
    with h5py.File(out, "r") as f:
        assert list(f["h5md"].attrs["version"]) == [1, 1]
        part = f["particles/all"]
        box = part["box"]
        assert box.attrs["dimension"] == 2
        assert [b.decode() for b in box.attrs["boundary"]] == ["none", "none"]
        assert np.allclose(box["edges/value"][0], [0.3, 0.05])
        pos = part["position/value"]
        assert pos.dtype == np.float64 and pos.shape == (3, 12, 2)
        assert pos.attrs["unit"] == "m"
        assert part["position/time"].attrs["unit"] == "s"
        assert list(part["position/time"][()]) == [0.0, 1.5e-6, 3.0e-6]
        assert list(part["position/step"][()]) == [0, 100, 200]
        assert part["velocity/value"].attrs["unit"] == "m s-1"
        for k, (_, fr) in enumerate(frames):
            assert np.array_equal(pos[k][:, 0], fr["x"])  # float64: bit for bit
            assert np.array_equal(part["species/value"][k], fr["type"])
        assert f["observables/rho/value"].attrs["unit"] == "kg m-3"
        assert "unit" not in f["observables/damage/value"].attrs
        assert np.allclose(f["observables/damage/value"][2], 0.2)
    assert sorted(os.listdir(tmp_path)) == ["rod.h5md", "rod2d.dump"]


def test_h5md_read_by_pyh5md(tmp_path):
    pyh5md = pytest.importorskip("pyh5md")
    path, frames = _rod_like_dump(tmp_path)
    out = str(tmp_path / "rod.h5md")
    catalog.dump_to_h5md(path, out)
    with pyh5md.File(out, "r") as f:
        part = f.particles_group("all")
        pos = pyh5md.element(part, "position")
        assert pos.value.shape == (3, 12, 2)
        assert np.array_equal(pos.value[1][:, 0], frames[1][1]["x"])
        assert list(pos.time[()]) == [0.0, 1.5e-6, 3.0e-6]
        box = part["box"]
        assert box.attrs["dimension"] == 2
        species = pyh5md.element(part, "species")
        assert np.array_equal(species.value[2], frames[2][1]["type"])


@pytest.mark.filterwarnings("ignore:there is no reference attributes")
def test_h5md_for_mdanalysis(tmp_path):
    import MDAnalysis as mda

    path, frames = _rod_like_dump(tmp_path)
    out = str(tmp_path / "rod_mda.h5md")
    catalog.dump_to_h5md(path, out, extra_columns=["rho"], mdanalysis=True)
    u = mda.Universe(out)
    assert u.trajectory.n_frames == 3 and u.atoms.n_atoms == 12
    assert u.trajectory.units["length"] == "Angstrom"
    for k, ts in enumerate(u.trajectory):
        fr = frames[k][1]
        assert ts.time == pytest.approx([0.0, 1.5e-6, 3.0e-6][k] * 1e12)  # ps
        assert np.allclose(ts.positions[:, 0], fr["x"] * 1e10, rtol=1e-6)
        assert np.all(ts.positions[:, 2] == 0.0)
        assert np.allclose(ts.velocities[:, 0], fr["vx"] * 1e-2, rtol=1e-6)
        assert np.allclose(ts.data["rho"], fr["rho"])
        assert ts.data["step"] == 100 * k
    # the documented read-back of a file with raw numbers
    raw = str(tmp_path / "raw.h5md")
    catalog.dump_to_h5md(path, raw, units="none", mdanalysis=True)
    from MDAnalysis.coordinates.H5MD import H5MDReader

    ts = H5MDReader(raw, convert_units=False)[2]
    assert np.allclose(ts.positions[:, 0], frames[2][1]["x"], atol=1e-7)
    assert ts.time == pytest.approx(3.0e-6)
    u = mda.Universe.empty(12, trajectory=False)
    u.load_new(raw, format="H5MD", convert_units=False)
    u.trajectory[1]
    assert np.allclose(u.atoms.positions[:, 0], frames[1][1]["x"], atol=1e-7)


# --------------------------------------------------------------------------
# progress of long runs
# --------------------------------------------------------------------------

LOG = """LAMMPS (22 Jul 2025 - Update 4)
variable tend index 500e-6
fix             stop all halt 10 v_tnow > ${tend} error continue
fix             stop all halt 10 v_tnow > 500e-6 error continue
thermo_style    custom step v_t_us dt ke
WARNING: something
   Step         v_t_us           Dt           KinEng
         0   0              1e-08          1.5
       500   100.5          2e-07          1.4
WARNING: a warning inside the thermo block
      1000   200.25         2e-07          1.3
"""


def test_progress_parser_any_chunking():
    from sphfailure.progress import ThermoFollower

    for size in (1, 7, 64, len(LOG)):
        f = ThermoFollower()
        for i in range(0, len(LOG), size):
            f.feed(LOG[i:i + size])
        assert f.tend == 500e-6 and f.halt_var == "v_tnow"
        assert f.step == 1000 and f.rows == 3
        assert f.time == pytest.approx(200.25e-6) and f.first == 0.0
    f.feed("Fix halt condition for fix-id stop met on step 2500 with value 0.000500001\n")
    assert f.step == 2500 and f.time == 0.000500001  # the halt step has no thermo row
    f = ThermoFollower(tend=1e-3, time_column="KinEng", time_scale=2.0)
    f.feed(LOG)
    assert f.tend == 1e-3 and f.time == pytest.approx(2.6)


def test_progress_line():
    from sphfailure.progress import format_duration, format_progress

    assert format_duration(3725.4) == "1:02:05"
    line = format_progress(1000, 100e-6, 500e-6, wall=50.0, t_first=0.0, wall_first=0.0)
    assert line == ("progress: step 1000, t = 100 us of 500 us (20 %), wall 0:00:50, "
                    "about 0:03:20 left")
    assert format_progress(5, None, None, 3.0) == "progress: step 5, wall 0:00:03"
    assert format_progress(2500, 500e-6, 500e-6, 60.0, 0.0, final=True) == \
        "progress: step 2500, t = 500 us of 500 us (100 %), wall 0:01:00 (finished)"


def test_progress_of_a_short_run(tmp_path):
    script = textwrap.dedent("""
        units lj
        lattice fcc 0.8442
        region box block 0 3 0 3 0 3
        create_box 1 box
        create_atoms 1 box
        mass 1 1.0
        velocity all create 1.0 87287 loop geom
        pair_style lj/cut 2.5
        pair_coeff 1 1 1.0 1.0 2.5
        fix 1 all nve
        variable tnow equal time
        variable tend index 40.0
        thermo_style custom step v_tnow pe
        thermo 200
        fix stop all halt 10 v_tnow > ${tend} error continue
        run 1000000
    """)
    (tmp_path / "in.lj").write_text(script)
    log = str(tmp_path / "log.lj")
    (tmp_path / "log.lj").write_text("Step v_tnow pe\n 999999 39.0 1.0\n")  # an older run
    out = subprocess.run([sys.executable, "-m", "sphfailure.progress", "--log", log,
                          "--every", "0", "--", LMP, "-in", "in.lj", "-log", log,
                          "-screen", "none"], cwd=tmp_path, capture_output=True, text=True,
                         env=_env(), timeout=300)
    assert out.returncode == 0, out.stdout + out.stderr
    lines = [l for l in out.stdout.splitlines() if l.startswith("progress:")]
    assert lines and lines[-1].endswith("(finished)"), out.stdout
    assert "999999" not in out.stdout
    last = lines[-1]
    m = re.match(r"progress: step (\d+), t = ([0-9.]+) s of 40 s \((\d+) %\), wall "
                 r"\d+:\d\d:\d\d", last)
    assert m, last
    assert int(m.group(1)) == 8010 and float(m.group(2)) == pytest.approx(40.05)
    assert m.group(3) == "100"
    for line in lines[1:-1]:  # lines while it ran (a fast machine may print none)
        assert re.search(r"about \d+:\d\d:\d\d left$", line), line
    # a failing run: its status and its ERROR line
    (tmp_path / "in.bad").write_text("units lj\nnot_a_command\n")
    out = subprocess.run([sys.executable, "-m", "sphfailure.progress", "--log", log, "--",
                          LMP, "-in", "in.bad", "-log", log, "-screen", "none"],
                         cwd=tmp_path, capture_output=True, text=True, env=_env(), timeout=300)
    assert out.returncode != 0
    assert "ERROR: Unknown command" in out.stdout and "exited with status" in out.stdout


def test_long_run_scripts_show_progress():
    scripts = [os.path.join(ROOT, "scripts", "run-demo.sh")] + \
        sorted(glob.glob(os.path.join(ROOT, "examples", "*", "run_validation.sh")))
    assert len(scripts) >= 6
    for path in scripts:
        text = open(path).read().replace("\\\n", " ")
        runs = [l for l in text.splitlines() if "/bin/mpirun" in l and "-screen none" in l]
        assert runs, path
        for line in runs:
            m = re.search(r'"\$\{PROGRESS\[@\]\}" --log (\S+) -- ', line)
            assert m, f"{path}: a run without progress output: {line.strip()[:80]}"
            assert f"-log {m.group(1)}" in line, f"{path}: progress follows another log"
        assert "sphfailure.progress" in text
