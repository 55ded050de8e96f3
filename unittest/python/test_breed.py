"""fix sph/damage mode breed (Owen 2005, eqs. 4-5).

A free steel rod, 40 x 10 nodes, 8 x 2 cm, with v_x = 100 m/s x / (L/2) and
no held ends, breaks up within 400 steps; about 300 of its 400 nodes breed a
damaged node.  Nothing acts on the rod from outside, so its mass and
momentum are constant to round-off and its energy (kinetic plus internal) to
the time-integration error; breeding moves mass, momentum, energy, volume and
the shares of the last forces and rates from parent to bred node, so it must
not change any of them.  Each parent keeps m = (1 - D) m0 while it is linked
to its bred node, and the parent with all its bred nodes (IDs parent ID + k
x 400) holds exactly the original mass m0.
"""

import numpy as np
import pytest

from sphfailure.dumps import read_frame
from sphtest import expect_error, run_lammps

NX, NY = 40, 10
NATOMS = NX * NY

BOX = """
variable L equal 0.08
variable W equal 0.02
variable nx equal {nx}
variable dx equal ${{L}}/${{nx}}
units si
dimension 2
boundary s s p
atom_style atomic
atom_modify map array
{rmass}
lattice sq ${{dx}} origin 0.5 0.5 0.0
region box block $(-0.5*v_L) $(0.5*v_L) 0 ${{W}} -0.5 0.5 units box
create_box 2 box
create_atoms 1 box
mass * $(7900*v_dx*v_dx)
{setmass}
reset_atoms id sort yes
variable vx0 atom 100.0*x/(0.5*${{L}})
velocity all set v_vx0 0 0 units box
"""

STYLES = """
compute frag all sph/fragment/atom damaged_types 2
pair_style sph/solid kernel cubic formulation standard tensile 0.3 4 separate frag 50 {cracks}
pair_coeff * * steinberg1996.sphmat steel_304 steel_304
fix sph all sph/solid h $(1.3*v_dx) cfl 0.25
fix 2d all enforce2d
fix flaws all sph/flaws seed 4242
# growth count: nodes hold a partial damage 0 < D < 1 for long (a node fails at its
# strongest flaw), so the run ends with many parents still breeding
fix dmg all sph/damage flaws flaws convert 1 2 strain pseudoplastic mode {mode} &
    growth count radius support
neighbor $(0.5*v_dx) bin
neigh_modify every 1 delay 0 check yes
compute st all sph/property/atom mass e damage
compute frags all sph/fragments frag
"""

OUTPUT = """
variable mvx atom c_st[1]*vx
variable mvy atom c_st[1]*vy
variable mv atom c_st[1]*sqrt(vx*vx+vy*vy)
variable eint atom c_st[1]*c_st[2]
compute mtot all reduce sum c_st[1]
compute px all reduce sum v_mvx
compute py all reduce sum v_mvy
compute pabs all reduce sum v_mv
compute ei all reduce sum v_eint
variable etot equal ke+c_ei
thermo_style custom step atoms ke c_mtot c_px c_py c_pabs v_etot f_dmg[1] f_dmg[3] f_dmg[4] f_dmg[5]
thermo_modify format float %.17g
thermo 50
"""

RUN = """
run {steps}
write_dump all custom final.dump id type x y vx vy c_st[1] c_st[3] c_frag f_dmg[*] &
    modify sort id format float %.17g
"""

GHOST_MASS = "fix rm all property/atom rmass ghost yes"
SET_MASS = "set group all mass $(7900*v_dx*v_dx)"


def script(mode="breed", steps=400, cracks="", rmass=GHOST_MASS, extra=""):
    box = BOX.format(nx=NX, rmass=rmass, setmass=SET_MASS if rmass else "")
    return (box + STYLES.format(mode=mode, cracks=cracks) + OUTPUT + extra +
            RUN.format(steps=steps))


def final(run):
    return read_frame(f"{run.workdir}/final.dump")[1]


def assert_same_continuation(a, b):
    """A continued run (restart or data file) against the uninterrupted one:
    the same atoms, bred ones included, and the same state to round-off."""
    assert len(a["id"]) > NATOMS + 100
    np.testing.assert_array_equal(a["id"], b["id"])
    for col in ("x", "vx", "c_st[1]", "c_st[3]", "f_dmg[5]", "f_dmg[6]"):
        np.testing.assert_allclose(a[col], b[col], rtol=1e-12, atol=0, err_msg=col)


@pytest.fixture(scope="module")
def breed_run(tmp_path_factory):
    return run_lammps(script(), str(tmp_path_factory.mktemp("breed")))


def test_breeding_conserves_mass_momentum_and_energy(breed_run):
    th = breed_run.thermo[0]
    bred = np.asarray(th["f_dmg[4]"])
    assert bred[-1] > 200, "the rod should breed most of its nodes"
    assert th["Atoms"][-1] == NATOMS + bred[-1]
    mass = np.asarray(th["c_mtot"])
    assert np.abs(mass / mass[0] - 1).max() < 1e-13
    # momentum: zero at the start (v antisymmetric in x), round-off of the
    # sum of |m v| since
    scale = np.asarray(th["c_pabs"]).max()
    assert np.abs(th["c_px"]).max() < 1e-12 * scale
    assert np.abs(th["c_py"]).max() < 1e-12 * scale
    # energy: the time-integration error, measured at most 1.2e-5 of the total
    # (mode convert on the same rod: 3.7e-5); without the shares of the last
    # rates that a parent passes on with its mass, 1e-3
    etot = np.asarray(th["v_etot"])
    assert np.abs(etot / etot[0] - 1).max() < 5e-5
    # the mass passed on (f_dmg[5]) is the mass of the nodes of type 2
    f = final(breed_run)
    m2 = f["c_st[1]"][f["type"] == 2].sum()
    assert th["f_dmg[5]"][-1] <= m2 * (1 + 1e-12)


def test_each_parent_keeps_one_minus_d_and_its_family_keeps_m0(breed_run):
    f = final(breed_run)
    ids = f["id"].astype(int)
    mass = f["c_st[1]"]
    damage = f["c_st[3]"]
    m0 = 7900 * (0.08 / NX) ** 2
    parent = (ids - 1) % NATOMS + 1
    family = np.bincount(parent, weights=mass, minlength=NATOMS + 1)[1:]
    np.testing.assert_allclose(family, m0, rtol=1e-12)
    # bred nodes: IDs parent + k x 400, damaged type, partner = the parent
    bred = ids > NATOMS
    assert (f["type"][bred] == 2).all()
    np.testing.assert_array_equal(f["f_dmg[5]"][bred].astype(int), parent[bred])
    # a parent of type 1 linked to its bred node owes nothing: m = (1 - D) m0
    linked = (ids <= NATOMS) & (f["type"] == 1) & (f["f_dmg[5]"] > 0)
    assert linked.sum() > 20
    np.testing.assert_allclose(mass[linked], (1 - damage[linked]) * f["f_dmg[4]"][linked],
                               rtol=1e-12)
    np.testing.assert_allclose(f["f_dmg[4]"][linked], m0, rtol=1e-15)
    # the generation count is the number of bred nodes of the parent
    nbred = np.bincount(parent[bred], minlength=NATOMS + 1)[1:]
    gen = np.zeros(NATOMS)
    gen[ids[~bred] - 1] = f["f_dmg[6]"][~bred]
    np.testing.assert_array_equal(gen, nbred)


def test_fragments_count_undamaged_mass(tmp_path):
    extra = 'fix fm all ave/time 400 1 400 c_frags[1] mode vector format " %.17g" file frag_mass.txt\n'
    run = run_lammps(script(extra=extra), str(tmp_path))
    f = final(run)
    # the last block of the file: a line 'step nrows', then the rows
    lines = [l.split() for l in open(f"{tmp_path}/frag_mass.txt") if not l.startswith("#")]
    blocks, k = [], 0
    while k < len(lines):
        n = int(lines[k][1])
        blocks.append([float(r[1]) for r in lines[k + 1:k + 1 + n]])
        k += 1 + n
    fragment_mass = sum(blocks[-1])
    undamaged = f["c_st[1]"][(f["type"] == 1) & (f["c_frag"] > 0)].sum()
    assert undamaged > 0
    np.testing.assert_allclose(fragment_mass, undamaged, rtol=1e-12)


def test_one_and_two_ranks_give_the_same_nodes(tmp_path, breed_run):
    two = run_lammps(script(), str(tmp_path), nprocs=2)
    a, b = final(breed_run), final(two)
    np.testing.assert_array_equal(a["id"], b["id"])
    np.testing.assert_array_equal(a["type"], b["type"])
    np.testing.assert_array_equal(a["c_frag"], b["c_frag"])
    np.testing.assert_allclose(a["x"], b["x"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(a["c_st[1]"], b["c_st[1]"], rtol=1e-12)


def test_restart_continues_the_breeding(tmp_path):
    split = script(steps=150).replace("write_dump", "write_restart rs.bin\nrun 150\nwrite_dump")
    whole = run_lammps(split, str(tmp_path / "whole"))
    reread = """
variable L equal 0.08
variable nx equal {nx}
variable dx equal ${{L}}/${{nx}}
read_restart ../whole/rs.bin
{ghost}
""".format(nx=NX, ghost=GHOST_MASS) + STYLES.format(mode="breed", cracks="") + OUTPUT + RUN.format(
        steps=150)
    cont = run_lammps(reread, str(tmp_path / "cont"))
    assert_same_continuation(final(whole), final(cont))


def test_breed_errors(tmp_path):
    s = script(steps=10)
    expect_error(s.replace("convert 1 2 ", ""), str(tmp_path / "noconv"),
                 r"mode breed: keyword 'convert TYPE DAMAGEDTYPE' is required")
    expect_error(script(steps=10, rmass=""), str(tmp_path / "normass"),
                 r"mode breed: .*needs per-atom masses")
    expect_error(s.replace("atom_modify map array", ""), str(tmp_path / "nomap"),
                 r"mode breed: .*needs an atom map")
    expect_error(s.replace("mode breed", "mode split"), str(tmp_path / "badmode"),
                 r"keyword mode: expected convert or breed, got 'split'")
    for cracks in ("visibility", "pair"):
        expect_error(script(steps=10, cracks=f"cracks {cracks}"), str(tmp_path / cracks),
                     rf"keyword cracks {cracks}: cannot be combined with fix sph/damage 'dmg' in "
                     r"mode breed")


@pytest.mark.parametrize("mode", ["breed", "convert"])
def test_per_atom_masses_must_reach_the_ghosts(tmp_path, mode):
    # without 'ghost yes' the pair would read unset masses of the ghosts (a
    # 2-rank convert run gained 1.7 % of its energy in 40 steps)
    s = script(mode=mode, steps=10, rmass="fix rm all property/atom rmass")
    expect_error(s, str(tmp_path), r"Fix sph/solid: ghost atoms have no per-atom mass",
                 nprocs=2)


def test_data_file_continues_the_breeding(tmp_path):
    """write_data in the middle of the breaking, read_data in a fresh script:
    the same atoms (new bred atoms get the IDs of the uninterrupted run) and
    the same state to round-off."""
    first = script(steps=150).replace(
        "write_dump", 'write_data state.data\nprint "DT $(dt:%.17g)"\nrun 50\nwrite_dump')
    whole = run_lammps(first, str(tmp_path / "whole"))
    dt = [l.split()[1] for l in whole.output.splitlines() if l.startswith("DT ")][0]
    box = BOX.format(nx=NX, rmass=GHOST_MASS, setmass="").split("lattice")[0]
    region = ("region box block $(-0.5*v_L) $(0.5*v_L) 0 ${W} -0.5 0.5 units box\n"
              "create_box 2 box\nmass * 1.0\n")
    second = (box + region + STYLES.format(mode="breed", cracks="") + OUTPUT +
              "read_data ../whole/state.data add append fix rm NULL rm fix sph NULL sph "
              "fix flaws NULL flaws fix flaws NULL flaws_strains fix dmg NULL dmg\n"
              f"timestep {dt}\n" + RUN.format(steps=50))
    cont = run_lammps(second, str(tmp_path / "cont"))
    assert_same_continuation(final(whole), final(cont))
