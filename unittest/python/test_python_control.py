"""Control of SPH-FAILURE through the ``lammps`` Python module
(sphfailure.problems, sphfailure.session): build the standard problems in a
``lammps.lammps()`` instance from the examples' input scripts, run them,
extract per-atom fields ordered by atom ID and the fragment table, and report
LAMMPS errors as Python exceptions."""

import filecmp
import os
import subprocess
import sys

import numpy as np
import pytest

import sphfailure  # noqa: F401  (registers the plugin's styles with LAMMPS)
import lammps
from sphfailure import fragments, problems
from sphfailure.dumps import LammpsDump
from sphfailure.session import FRAGMENT_COLUMNS, LammpsError, Session, default_cmdargs
from sphtest import ROOT, run_lammps

CORE_STYLES = [("pair", "sph/solid"), ("fix", "sph/solid"), ("fix", "sph/flaws"),
               ("fix", "sph/damage"), ("compute", "sph/property/atom"),
               ("compute", "sph/fragment/atom"), ("compute", "sph/fragments")]

RHO0_STEEL = 7900.0     # rho0 of steel_304 in potentials/steinberg1996.sphmat
NX, V0, STEPS, EVERY = 40, 10.0, 300, 100


# --------------------------------------------------------------------------
# registration
# --------------------------------------------------------------------------

def test_import_registers_styles_for_plain_lammps(tmp_path):
    """``import sphfailure`` then a plain ``lammps.lammps()`` has the styles,
    with no plugin command and no LAMMPS_PLUGIN_PATH / LD_LIBRARY_PATH set."""
    code = ("import sphfailure, lammps\n"
            "lmp = lammps.lammps()\n"
            f"styles = {CORE_STYLES!r}\n"
            "print('HAS', *[int(lmp.has_style(c, n)) for c, n in styles])\n"
            "lmp.command('units si')\n"
            "lmp.command('region b block 0 1 0 1 0 1')\n"
            "lmp.command('create_box 1 b')\n"
            "lmp.command('pair_style sph/solid')\n"
            "print('OK')\n")
    env = {k: v for k, v in os.environ.items()
           if k not in ("LAMMPS_PLUGIN_PATH", "LD_LIBRARY_PATH", "PYTHONPATH")}
    proc = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    has = next(l for l in proc.stdout.splitlines() if l.startswith("HAS")).split()[1:]
    assert has == ["1"] * len(CORE_STYLES), proc.stdout
    assert "OK" in proc.stdout


@pytest.mark.parametrize("module,other", [("problems", "session"), ("session", "problems")])
def test_problems_and_session_do_not_import_each_other(module, other):
    code = (f"import sys, sphfailure.{module}\n"
            f"print(sorted(m for m in sys.modules if m.startswith('sphfailure.')))\n"
            f"assert 'sphfailure.{other}' not in sys.modules\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_session_instance_has_styles():
    with Session() as s:
        for cat, name in CORE_STYLES:
            assert s.lmp.has_style(cat, name), (cat, name)
        assert s.lmp.has_exceptions


# --------------------------------------------------------------------------
# tensile rod, run once for several tests
# --------------------------------------------------------------------------

@pytest.fixture(scope="module")
def rod_run(tmp_path_factory):
    dump = tmp_path_factory.mktemp("rod") / "rod.dump"
    s = Session()
    rod = problems.tensile_rod(s, nx=NX, v0=V0, seed=4242, strain="pseudoplastic",
                               dump=str(dump), dump_every=EVERY, thermo=EVERY)
    initial_atoms = {n: s.field(n) for n in ("id", "type", "x", "y", "vx", "vy", "mass")}
    initial = s.fields(["rho", "h", "damage", "e"])   # does "run 0": assigns the SPH state
    assert s.step == 0
    snaps, tables = [], []

    def grab(sess):
        snaps.append(sess.snapshot())
        tables.append(sess.fragment_table())
        return sess.step

    steps = s.run(STEPS, every=EVERY, callback=grab)
    yield dict(session=s, rod=rod, dump=str(dump), initial_atoms=initial_atoms,
               initial=initial, snaps=snaps, tables=tables, steps=steps)
    s.close()


def test_rod_problem_ids(rod_run):
    rod = rod_run["rod"]
    s = rod_run["session"]
    assert rod.solid_id == "sph" and s.lmp.has_id("fix", "sph")
    assert rod.state_id == "state" and s.lmp.has_id("compute", "state")
    assert rod.flaws_id == "flaws" and rod.damage_id == "dmg"
    assert rod.fixes["hold"] == "hold" and s.lmp.has_id("group", "ends")
    assert rod.damaged_types == (2,)
    assert rod.types == {1: "steel_304", 2: "steel_304"}
    assert rod.rho0 == {1: RHO0_STEEL, 2: RHO0_STEEL}
    assert os.path.isabs(rod.matfile) and os.path.isfile(rod.matfile)
    assert rod.reference("rho") == "c_state[1]" and rod.reference("damage") == "c_state[5]"
    assert rod.fragatom_id == "frag" and rod.fragments_id == "frags"
    assert rod.input.endswith("in.tensile_rod")
    assert rod_run["steps"] == [100, 200, 300]


def test_rod_initial_state(rod_run):
    rod, a, st = rod_run["rod"], rod_run["initial_atoms"], rod_run["initial"]
    L, dx = 0.20, 0.20 / NX
    assert rod.dx == pytest.approx(dx, rel=1e-15)
    assert rod.natoms == NX * 10 == rod.geometry["natoms_expected"]
    np.testing.assert_array_equal(a["id"], np.arange(1, rod.natoms + 1))
    assert np.all(a["type"] == 1)
    # the lattice: x = -L/2 + (i + 1/2) dx, y = (j + 1/2) dx
    np.testing.assert_allclose(np.unique(np.round(a["x"] / dx - 0.5)),
                               np.arange(-NX // 2, NX // 2), atol=1e-9)
    # velocity field v0 x / (L/2) at step 0
    np.testing.assert_allclose(a["vx"], V0 * a["x"] / (0.5 * L), rtol=0, atol=1e-12)
    assert np.all(a["vy"] == 0.0)
    np.testing.assert_allclose(a["mass"], RHO0_STEEL * dx * dx, rtol=1e-14)
    # initial SPH state from the material and fix sph/solid h
    np.testing.assert_array_equal(st["rho"], np.full(rod.natoms, RHO0_STEEL))
    np.testing.assert_allclose(st["h"], 1.3 * dx, rtol=1e-14)
    assert np.all(st["damage"] == 0.0) and np.all(st["e"] == 0.0)


def test_rod_fields_match_dump(rod_run):
    """Arrays extracted during the run equal the dump written in the same run."""
    snaps = rod_run["snaps"]
    with LammpsDump(rod_run["dump"]) as dump:
        assert list(dump.steps) == [0, 100, 200, 300]
        _, first = dump.read(0)
        np.testing.assert_array_equal(first["rho"], rod_run["initial"]["rho"])
        for snap in snaps:
            _, fr = dump.read(dump.index_of_step(snap.step))
            np.testing.assert_array_equal(fr["id"], snap["id"])
            np.testing.assert_array_equal(fr["type"], snap["type"])
            for col in ("x", "y", "vx", "vy", "rho", "damage", "h", "e", "epsp"):
                np.testing.assert_allclose(snap[col], fr[col], rtol=1e-14, atol=1e-300,
                                           err_msg=f"{col} at step {snap.step}")
            np.testing.assert_array_equal(snap["fragment"], fr["fragment"])
    last = snaps[-1]
    assert last.step == STEPS and last.time == pytest.approx(rod_run["session"].time)
    # the rod is being stretched: damage has grown (and nothing is NaN)
    assert last["damage"].max() > 0.0
    assert np.all(np.isfinite(last["rho"])) and np.all(last["rho"] > 0)
    assert np.all((last["damage"] >= 0) & (last["damage"] <= 1))
    # damaged species: converted atoms have D = 1
    conv = last["type"] == 2
    assert np.all(last["damage"][conv] == 1.0)
    # time is monotone and equals the thermo keyword
    s = rod_run["session"]
    assert s.time == pytest.approx(s.thermo("time"), rel=1e-12)
    assert [f.time for f in snaps] == sorted(f.time for f in snaps)


def test_rod_damage_fix_fields(rod_run):
    last = rod_run["snaps"][-1]
    for c in ("strain", "strain_max", "flaws_active"):
        assert c in last
    assert np.all(last["strain_max"] >= last["strain"] - 1e-300)
    assert last["flaws_active"].max() >= 1
    s = rod_run["session"]
    nd = s.lmp.extract_fix("dmg", 0, 1, 0)   # global vector [1]: atoms with D > 0
    assert nd == np.count_nonzero(last["damage"] > 0)


def test_rod_fragment_table_matches_offline_analysis(rod_run):
    """compute sph/fragments, read from Python, equals the offline analysis
    (sphfailure.fragments) of the same extracted snapshot, with the crack
    visibility that the run's compute applies (cracks auto with a damage fix)."""
    total = rod_run["snaps"][0]["mass"].sum()
    for snap, table in zip(rod_run["snaps"], rod_run["tables"]):
        frag, offline = fragments.analyse_frame(snap, visibility=True)
        np.testing.assert_array_equal(snap["fragment"], frag)
        np.testing.assert_array_equal(table.id, offline.id)
        np.testing.assert_array_equal(table.count, offline.count)
        np.testing.assert_allclose(table.mass, offline.mass, rtol=1e-12)
        np.testing.assert_allclose(table.com, offline.com, rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(table.volume, offline.volume, rtol=1e-12)
        np.testing.assert_allclose(table.extents, offline.extents, rtol=1e-6, atol=1e-9)
        assert table.n_failed == offline.n_failed
        assert table.total_mass == pytest.approx(total, rel=1e-12)
        assert table.step == snap.step


def test_run_until_the_rod_breaks():
    """until= stops the run when the rod has broken; the compute's table then
    has several fragments and still equals the offline analysis."""
    with Session() as s:
        problems.tensile_rod(s, nx=NX, v0=V0)
        counts = s.run(3000, every=100, callback=lambda s: s.fragment_count(),
                       until=lambda s: s.fragment_count() >= 2)
        assert counts[-1] >= 2 and all(c == 1 for c in counts[:-1]), counts
        assert s.step == 100 * len(counts)
        table = s.fragment_table()
        # the example cuts pairs across cracks (its fix sph/damage makes
        # pair_style sph/solid default to cracks visibility): so do the links
        _, offline = fragments.analyse_frame(s.snapshot(), visibility=True)
        assert len(table) == len(offline) == counts[-1]
        np.testing.assert_array_equal(table.id, offline.id)
        np.testing.assert_allclose(table.mass, offline.mass, rtol=1e-12)
        np.testing.assert_allclose(table.vcom, offline.vcom, rtol=1e-9, atol=1e-9)
        assert table.total_mass == pytest.approx(offline.total_mass, rel=1e-12)
        assert table.failed_mass == pytest.approx(offline.failed_mass, rel=1e-12)


def test_fragment_array_and_cdf(rod_run):
    s = rod_run["session"]
    arr = s.fragment_array()
    assert arr.dtype.names == FRAGMENT_COLUMNS
    assert len(arr) == s.fragment_count()
    assert np.all(np.diff(arr["mass"]) <= 0)
    fr, F = s.fragment_cdf()
    assert fr is not None and len(fr) == len(F) == 31
    assert fr[0] == 1e-6 and fr[-1] == 1.0
    assert F[-1] == pytest.approx(1.0) and np.all(np.diff(F) >= -1e-15)


# --------------------------------------------------------------------------
# running
# --------------------------------------------------------------------------

def test_chunked_run_equals_one_run():
    out = []
    for every in (None, 20):
        with Session() as s:
            problems.tensile_rod(s, nx=20, v0=V0)
            s.run(60, every=every)
            out.append(s.fields(["x", "vx", "rho", "damage", "h"]))
    for k in out[0]:
        np.testing.assert_array_equal(out[0][k], out[1][k], err_msg=k)


def test_run_until_time_and_callback():
    with Session() as s:
        rod = problems.build(s, "tensile_rod", nx=20, v0=V0)
        assert rod.name == "tensile_rod" and s.problem is rod
        assert rod.commands == problems.tensile_rod(None, nx=20, v0=V0).commands
        t_end = 20e-6
        seen = s.run_until(t_end, every=25, callback=lambda s: (s.step, s.time))
        assert s.time >= t_end and s.time < t_end + 2 * s.dt
        steps = [k for k, _ in seen]
        assert steps == sorted(steps) and all(b - a <= 25 for a, b in zip(steps, steps[1:]))
        assert seen[-1] == (s.step, s.time)
        assert not s.lmp.has_id("fix", "sphf_halt")
        # already there: nothing to do
        assert s.run_until(t_end) == [] and s.step == steps[-1]
        # in one run command (no every): fix halt ends it
        s.run_until(1.5 * t_end)
        assert 1.5 * t_end <= s.time < 1.5 * t_end + 2 * s.dt
        # until= stops early
        s0 = s.step
        s.run(1000, every=10, until=lambda s: s.step >= s0 + 30)
        assert s.step == s0 + 30


def test_plain_lammps_instance_and_script(tmp_path):
    """Builders work on a plain lammps.lammps() too; with None they only
    produce the input script (for lmp -in / MPI), which builds the same system."""
    lmp = lammps.lammps(cmdargs=default_cmdargs())
    rod = problems.tensile_rod(lmp, nx=10, v0=V0)
    # rows at y = (j + 1/2) dx up to the width, the top face included: 3 of dx = 2 cm
    assert rod.natoms == 10 * 3 == rod.geometry["natoms_expected"]
    lmp.command("run 5 post no")
    s = Session(lmp=lmp, problem=rod)
    rho_direct = s.field("rho")
    assert s.step == 5 and rho_direct.shape == (30,)
    s.close()          # does not close an instance it did not create
    assert lmp.get_natoms() == 30
    lmp.close()

    script = problems.tensile_rod(None, nx=10, v0=V0).script()
    assert script.startswith("# sphfailure.problems.tensile_rod:")
    assert f"variable matfile index {rod.matfile}\n" in script
    assert "variable nx index 10\nvariable v0 index 10.0\n" in script
    assert f"include {rod.input}\n" in script
    path = tmp_path / "in.rod"
    path.write_text(script + "run 5 post no\n")
    with Session() as s2:
        s2.lmp.file(str(path))
        np.testing.assert_array_equal(s2.compute_atom("state", 0), rho_direct)


@pytest.mark.parametrize("name", sorted(problems.BUILDERS))
def test_builders_run_the_installed_example_inputs(name):
    """The input each builder runs is the example's script of this
    repository, installed with the package (a stale or edited copy fails)."""
    path = problems.example_input(name)
    assert os.path.dirname(path) == os.path.join(os.path.dirname(problems.__file__), "inputs")
    assert filecmp.cmp(path, os.path.join(ROOT, "examples", name, f"in.{name}"), shallow=False)


@pytest.mark.parametrize("name,materials", [("tensile_rod", {1: "steel_304", 2: "steel_304"}),
                                            ("flyer_plate", {1: "copper", 2: "copper"})])
def test_example_default_masses_are_the_material_files(name, materials):
    """Run as users run them (no -var), the examples' inputs give masses rho0 dx^2
    with rho0 of their material file as the C++ parser reads it: their default
    rho0 variables agree with potentials/steinberg1996.sphmat."""
    with Session() as s:
        s.command("variable setup_only index 1")
        s.file(problems.example_input(name))
        dx = float(s.lmp.extract_variable("dx"))    # an equal- or an index-style variable
        t, m = s.field("type"), s.field("mass")
        assert set(np.unique(t)) == ({1} if name == "tensile_rod" else {1, 2})
        ntypes = int(s.lmp.extract_setting("ntypes"))
        per_type = s.lmp.numpy.extract_atom("mass", nelem=ntypes + 1)
        for typ, mat in materials.items():
            rho0 = problems.material_data(mat).rho0
            assert per_type[typ] == pytest.approx(rho0 * dx * dx, rel=1e-12), mat
            np.testing.assert_allclose(m[t == typ], rho0 * dx * dx, rtol=1e-12, err_msg=mat)


def _final_dump(path):
    with LammpsDump(path) as dump:
        assert len(dump) == 1
        return dump.read(0)


def test_rod_builder_is_the_example(tmp_path):
    """The example's input run by lmp (to its first fix halt check, step 10)
    and the builder run for 10 steps give the same state: same set-up, flaws,
    damage, fragment separation and pair options."""
    run_lammps(open(os.path.join(ROOT, "examples", "tensile_rod", "in.tensile_rod")).read(),
               str(tmp_path), variables={"nx": 20, "v0": 100.0, "seed": 7, "tend": 1e-12,
                                         "out": "rod"})
    step, ref = _final_dump(str(tmp_path / "rod.final.dump"))
    assert step == 10
    with Session() as s:
        problems.tensile_rod(s, nx=20, v0=100.0, seed=7)
        s.run(10)
        got = s.fields(["id", "type", "x", "y", "vx", "vy", "rho", "damage", "epsp", "h",
                        "fragment", "strain"])
    np.testing.assert_array_equal(got["id"], ref["id"])
    for col in ("x", "y", "vx", "vy", "rho", "damage", "epsp", "h", "strain"):
        np.testing.assert_allclose(got[col], ref[col], rtol=1e-9, atol=1e-12, err_msg=col)
    np.testing.assert_array_equal(got["fragment"], ref["fragment"])


# --------------------------------------------------------------------------
# other problems
# --------------------------------------------------------------------------

def test_tensile_disk(tmp_path):
    data = tmp_path / "disk.data"
    with Session() as s:
        disk = problems.tensile_disk(s, data=data, nr=6, v0=100.0, radius=0.01)
        assert disk.natoms == disk.geometry["natoms_expected"] == len(problems.disk_nodes(6, 0.01)[0])
        assert disk.input_variables["data"] == str(data) and data.is_file()
        x, y, vx, vy, m = (s.field(n) for n in ("x", "y", "vx", "vy", "mass"))
        r = np.hypot(x, y)
        np.testing.assert_allclose(r.max(), 0.01, rtol=1e-11)     # the outer ring at R
        np.testing.assert_allclose(vx, 100.0 * x / 0.01, atol=1e-9)
        np.testing.assert_allclose(vy, 100.0 * y / 0.01, atol=1e-9)
        np.testing.assert_allclose(m, RHO0_STEEL * (0.01 / 6) ** 2, rtol=1e-11)
        s.run(20)
        rho = s.field("rho")
        assert np.all(np.isfinite(rho)) and rho.mean() < RHO0_STEEL   # expanding


def test_flyer_plate():
    with Session() as s:
        fp = problems.flyer_plate(s, v0=400.0, dx=1e-4, tflyer=1e-3, ttarget=2e-3, ny=4)
        assert fp.natoms == fp.geometry["natoms_expected"] == 4 * 30
        assert fp.types == {1: "copper", 2: "copper"} and fp.computes["vrear"] == "vrear"
        t, vx = s.field("type"), s.field("vx")
        assert np.all(vx[t == 1] == 400.0) and np.all(vx[t == 2] == 0.0)
        s.run(60)
        rho = s.field("rho")
        assert rho[s.field("type") == 2].max() > 1.001 * fp.rho0[2]   # shocked target


# --------------------------------------------------------------------------
# errors
# --------------------------------------------------------------------------

def test_unknown_material_raises_key_error():
    """The material file is read with the plugin's C++ parser before LAMMPS
    runs: an unknown name is a KeyError listing the file's materials."""
    for target in (None, "session"):
        with Session() as s:
            with pytest.raises(KeyError) as ei:
                problems.tensile_rod(s if target else None, material="steel_305", nx=10)
            msg = str(ei.value)
            assert "no material named 'steel_305'" in msg and "steel_304" in msg
            assert s.natoms == 0                        # nothing was issued


def test_bad_keyword_and_missing_file_errors():
    with Session() as s:
        with pytest.raises(LammpsError, match="expected stress or pseudoplastic, got 'bogus'") \
                as ei:
            problems.tensile_rod(s, nx=10, strain="bogus")
        # the failing line of the example's input, before variable substitution
        assert ei.value.command == ("fix dmg body sph/damage flaws flaws convert 1 2 strain "
                                    "${strain} growth ${growth} mode ${mode} activation "
                                    "${activation} radius ${radius} crack_speed ${crack_speed}")
        assert ei.value.lammps_message.startswith("ERROR")
    with pytest.raises(FileNotFoundError, match="nosuch.sphmat"):
        problems.tensile_rod(None, matfile="nosuch.sphmat")
    with pytest.raises(ValueError, match="nx must be > 0"):
        problems.tensile_rod(None, nx=0)
    with pytest.raises(ValueError, match="cannot be passed to a LAMMPS input script"):
        problems.tensile_rod(None, strain="pseudo plastic")
    with Session() as s:
        with pytest.raises(LammpsError, match="ERROR") as ei:
            s.command("fix bad all sph/solid cfl 2")
        assert ei.value.command == "fix bad all sph/solid cfl 2"
        with pytest.raises(ValueError, match="unknown problem"):
            problems.build(s, "tensile_cube")
        with pytest.raises(KeyError, match="no compute"):
            s.compute_atom("nosuch")


# --------------------------------------------------------------------------
# the C API of the models: the numbers and the parser of the plugin
# --------------------------------------------------------------------------

def test_material_file_errors_are_those_of_pair_coeff(tmp_path):
    """Python reads material files with the parser of pair_coeff: a file
    LAMMPS refuses is refused with the same message."""
    bad = tmp_path / "bad.sphmat"
    bad.write_text("units si\nmaterial m\n  eos linear\n  rho0 1000\n  K 1e9\n  colour 3\nend\n")
    with pytest.raises(problems.MaterialFileError) as ei:
        problems.read_material_file(bad)
    assert "line 6: unknown key 'colour'" in str(ei.value)
    with Session() as s:
        s.commands(["units si", "region b block 0 1 0 1 0 1", "create_box 1 b",
                    "pair_style sph/solid"])
        with pytest.raises(LammpsError) as le:
            s.command(f"pair_coeff * * {bad} m")
    assert str(ei.value) in le.value.lammps_message
    units, blocks = problems.read_material_file(None)
    assert units == "si" and blocks["copper"]["eos"] == "mie_gruneisen"
    assert blocks["copper"]["rho0"] == 8930.0 and isinstance(blocks["copper"]["C0"], float)
    with pytest.raises(problems.MaterialFileError, match="do not match the LAMMPS units 'cgs'"):
        problems.read_material_file(None, units="cgs")


def test_kernel_names_are_those_of_the_pair_style():
    from sphfailure import _models

    names = _models.kernel_names()
    assert "cubic" in names and len(names) >= 3
    assert all(_models.kernel_eta_max(k, d) == fragments.DEFAULT_ETA_MAX
               for k in names for d in (1, 2, 3))
    with Session() as s:
        s.commands(["units si", "region b block 0 1 0 1 0 1", "create_box 1 b"])
        for k in names:
            s.command(f"pair_style sph/solid kernel {k}")
        with pytest.raises(LammpsError) as le:
            s.command("pair_style sph/solid kernel quintic")
    assert ", ".join(names) in le.value.lammps_message
    with pytest.raises(ValueError, match=r"unknown kernel 'quintic' \(expected one of "
                                         + ", ".join(names)):
        _models.kernel_eta_max("quintic")
