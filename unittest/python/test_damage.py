"""Weibull flaws (fix sph/flaws) and Grady-Kipp damage (fix sph/damage).

References: the seeding prescription eps_j = (j/(kV))^(1/m) (Owen 2005,
sec. 2) and its Weibull law k V eps^m; the closed-form integration of
d(D^(1/3))/dt = c_g / R_s for a homogeneously strained node; the exact
conservation of mass, momentum and energy across the type conversion.
"""

import math
import re

import numpy as np
import pytest

from sphfailure.dumps import read_frame
from sphtest import DATA, expect_error, run_lammps

K, G, RHO0 = 1.6e11, 8.0e10, 7850.0

SINGLE = """
units si
dimension 2
boundary p p p
atom_style atomic
atom_modify map array
variable dx equal 1.0e-3
region box block 0 ${{dx}} 0 ${{dx}} -0.5 0.5 units box
create_box 2 box
create_atoms 1 single $(0.5*v_dx) $(0.5*v_dx) 0 units box
mass * $(7850*v_dx*v_dx)
pair_style sph/solid kernel cubic formulation standard gradient corrected
pair_coeff * * {data}/solids.sphmat elastic_steel elastic_steel
fix sph all sph/solid h $(1.3*v_dx)
fix def all deform 1 x erate 100.0 remap v
fix 2d all enforce2d
# one node, one flaw: eps_1 = (1/(k V))^(1/m) = (1/(1e12 * 1e-6))^(1/2) = 1e-3
fix flaws all sph/flaws seed 7 weibull 1.0e12 2.0
fix dmg all sph/damage flaws flaws convert 1 2{radius}
compute st all sph/property/atom sigxx damage rho
compute r all reduce max c_st[1] c_st[2] c_st[3] f_flaws[2] f_dmg[1]
variable tp equal type[1]
thermo_style custom step time c_r[1] c_r[2] c_r[3] c_r[4] c_r[5] f_dmg[3] v_tp
thermo_modify format float %.12g
thermo 5
timestep 1e-8
run 1200
"""


@pytest.mark.parametrize("radius", ["", "support", "spacing"])
def test_single_node_damage_follows_closed_form(tmp_path, radius):
    text = SINGLE.format(data=DATA, radius=f" radius {radius}" if radius else "")
    if radius != "support":    # spacing (the default): 2.6 times faster, output every 2 steps
        text = text.replace("thermo 5\n", "thermo 2\n")
    th = run_lammps(text, str(tmp_path)).thermo[0]
    t, sxx, dmg, rho = th["Time"], th["c_r[1]"], th["c_r[2]"], th["c_r[3]"]
    flaw, strain, ntype = th["c_r[4]"][0], th["c_r[5]"], th["v_tp"]
    assert flaw == pytest.approx(1.0e-3, rel=1e-12)
    # uniaxial tensile strain ln(1 + rate t): sigma_xx = -P + S_xx with the
    # linear EOS, E from K = rho c^2 and G (eq. 2)
    eps = np.log(1.0 + 100.0 * t)
    p = K * (1.0 / (1.0 + 100.0 * t) - 1.0)
    sig = -p + 4.0 / 3.0 * G * eps
    intact = dmg == 0
    assert np.max(np.abs(sxx[intact][1:] / sig[intact][1:] - 1)) < 2e-3
    k_eff = rho * K / RHO0
    young = 9 * k_eff * G / (3 * k_eff + G)
    # onset when the strain reaches the flaw
    t_on = np.interp(flaw, sig / young, t)
    c_l = math.sqrt((K + 4 * G / 3) / RHO0)
    grown = (dmg > 0) & (dmg < 1)
    if radius != "support":
        # R_s = sqrt(m / rho), the node spacing (the default): 1 mm stretched by 0.1 %
        r_s = np.mean(1.0e-3 * np.sqrt(RHO0 / rho[grown]))
        assert r_s == pytest.approx(1.0e-3, rel=2e-3)
    else:
        r_s = 2.0 * 1.3e-3    # R_s = eta_max h, the kernel support
    growth = 0.4 * c_l / r_s    # c_g / R_s
    t_fail = t_on + 1.0 / growth
    assert grown.sum() >= 10
    assert t[grown].min() >= t_on - 2e-8
    expected = ((t[grown] - t_on) * growth) ** 3
    assert np.max(np.abs(np.cbrt(dmg[grown]) - np.cbrt(expected))) < 0.02
    # converted to the damaged type at D = 1, then it carries no stress
    failed = ntype == 2
    assert failed.any()
    assert abs(t[failed].min() - t_fail) < 0.03 / growth
    assert np.all(dmg[failed] == 1.0) and np.all(sxx[failed] == 0.0)
    assert th["f_dmg[3]"][-1] == 1
    # the strain reported by the fix is the one of eq. 2
    before = t < t_on
    assert np.allclose(strain[before][1:], (sig / young)[before][1:], rtol=2e-3)


BLOCK = """
units si
dimension 2
boundary {boundary}
atom_style atomic
atom_modify map array
variable dx equal 2.0e-3
lattice sq ${{dx}} origin 0.5 0.5 0.0
region box block 0 {nx} 0 {ny} -0.5 0.5
create_box 2 box
create_atoms 1 box
mass * $(7900*v_dx*v_dx)
reset_atoms id sort yes
pair_style sph/solid kernel cubic tensile 0.3 4
pair_coeff * * steinberg1996.sphmat steel_304 steel_304
fix sph all sph/solid h $(1.3*v_dx)
fix 2d all enforce2d
fix flaws all sph/flaws seed {seed} {flawopts}
neighbor $(0.5*v_dx) bin
"""


def test_flaws_match_weibull_and_do_not_depend_on_ranks(tmp_path):
    nx, ny = 60, 40
    script = BLOCK.format(boundary="s s p", nx=nx, ny=ny, seed=12345, flawopts="bins 30") + """
run 0
write_dump all custom flaws.dump id f_flaws[1] f_flaws[2] modify format float %.17g
fix out all ave/time 1 1 1 f_flaws[1] f_flaws[2] f_flaws[3] mode vector file dist.txt
run 0
"""
    dumps = {}
    for n in (1, 2):
        run_lammps(script, str(tmp_path / f"np{n}"), nprocs=n)
        dumps[n] = read_frame(str(tmp_path / f"np{n}" / "flaws.dump"))[1]
    assert np.array_equal(dumps[1]["f_flaws[1]"], dumps[2]["f_flaws[1]"])
    assert np.array_equal(dumps[1]["f_flaws[2]"], dumps[2]["f_flaws[2]"])
    count, weakest = dumps[1]["f_flaws[1]"], dumps[1]["f_flaws[2]"]
    nodes = nx * ny
    assert count.min() >= 1
    # about N ln N flaws (coupon collector: N H_N)
    assert 0.7 < count.sum() / (nodes * math.log(nodes)) < 1.6
    # the weakest flaw of the material: (1/(kV))^(1/m), V = area x thickness 1
    k, m = 8.8e10, 2.63
    volume = nodes * 2.0e-3 ** 2
    assert weakest.min() == pytest.approx((1.0 / (k * volume)) ** (1.0 / m), rel=1e-12)
    # fix ave/time mode vector file: '# ...' header, 'step nrows', then nrows rows
    lines = [l.split() for l in open(tmp_path / "np1" / "dist.txt") if not l.startswith("#")]
    rows = np.array([[float(v) for v in l] for l in lines if len(l) == 4])[-30:]
    eps, seeded, weibull = rows[:, 1], rows[:, 2], rows[:, 3]
    assert np.allclose(weibull, k * volume * eps ** m, rtol=1e-5)    # 6 printed digits
    # below the cutoff the seeded count follows k V eps^m (counts of at least
    # 20 flaws, where the integer count can be within 5 %)
    below = (eps < 0.9 * eps.max()) & (weibull >= 20)
    assert below.sum() > 10
    assert np.max(np.abs(seeded[below] / weibull[below] - 1)) < 0.05
    # the flaws are spread at random: the weakest flaw of a node follows
    # P(weakest > e) = exp(-k (V/N) e^m) (Poisson thinning of the seeding)
    e_med = (math.log(2.0) / (k * volume / nodes)) ** (1.0 / m)
    assert abs(np.mean(weakest > e_med) - 0.5) < 0.05


ROD = """
units si
dimension 2
boundary s s p
atom_style atomic
atom_modify map array
variable L equal 0.20
variable dx equal ${{L}}/{nx}
lattice sq ${{dx}} origin 0.5 0.5 0.0
region box block $(-0.5*v_L) $(0.5*v_L) 0 $(v_L/4) -0.5 0.5 units box
create_box 2 box
create_atoms 1 box
mass * $(7900*v_dx*v_dx)
variable vx0 atom {v0}*x/(0.5*${{L}})
velocity all set v_vx0 0 0 units box
region lend block EDGE $(-0.5*v_L+2*v_dx) EDGE EDGE EDGE EDGE units box
region rend block $(0.5*v_L-2*v_dx) EDGE EDGE EDGE EDGE EDGE units box
group lendg region lend
group rendg region rend
group ends union lendg rendg
pair_style sph/solid kernel cubic tensile 0.3 4
pair_coeff * * steinberg1996.sphmat steel_304 steel_304
fix sph all sph/solid h $(1.3*v_dx) cfl 0.25
fix hold ends setforce 0 0 0
fix 2d all enforce2d
fix flaws all sph/flaws seed 4242 {flawopts}
fix dmg all sph/damage flaws flaws convert 1 2 strain pseudoplastic
neighbor $(0.5*v_dx) bin
thermo_style custom step time f_dmg[1] f_dmg[2] f_dmg[3]
thermo 200
variable tnow equal time
fix stop all halt 10 v_tnow > {tend} error continue
run 100000
"""


@pytest.mark.parametrize("flaws", [True, False], ids=["flaws", "no_flaws"])
def test_pulled_bar_fails_only_with_flaws(tmp_path, flaws):
    # k -> 0 moves every flaw to an unreachable strain
    opts = "" if flaws else "weibull 1.0e-30 2.63"
    th = run_lammps(ROD.format(nx=50, v0=10.0, tend=150e-6, flawopts=opts), str(tmp_path)).thermo[0]
    converted = th["f_dmg[3]"][-1]
    if flaws:
        assert converted >= 20    # a crack through the width: ~13 nodes across
    else:
        assert converted == 0 and th["f_dmg[1]"][-1] == 0


EXPANDING = BLOCK + """
variable xc equal 0.5*(xlo+xhi)
variable yc equal 0.5*(ylo+yhi)
variable vx0 atom 300.0*(x-${{xc}})/(xhi-xlo)
variable vy0 atom 300.0*(y-${{yc}})/(yhi-ylo)
velocity all set v_vx0 v_vy0 0 units box
fix dmg all sph/damage flaws flaws convert 1 2 strain pseudoplastic
group intact type 1
group failed type 2
variable px equal mass(all)*vcm(all,x)
variable py equal mass(all)*vcm(all,y)
variable mtot equal mass(all)
thermo_style custom step ke pe etotal v_px v_py v_mtot f_dmg[3]
thermo_modify format float %.15g
thermo 50
timestep 4e-8
run 600
"""


def test_conversion_conserves_mass_momentum_energy(tmp_path):
    script = EXPANDING.format(boundary="s s p", nx=30, ny=30, seed=99, flawopts="")
    th = run_lammps(script, str(tmp_path)).thermo[0]
    assert th["f_dmg[3]"][-1] > 10    # conversions happened
    e0 = th["TotEng"][0]
    assert np.max(np.abs(th["TotEng"] / e0 - 1)) < 2e-3
    assert np.all(th["v_mtot"] == th["v_mtot"][0])
    pscale = math.sqrt(2 * th["KinEng"][0] * th["v_mtot"][0])
    assert np.max(np.abs(th["v_px"])) < 1e-9 * pscale
    assert np.max(np.abs(th["v_py"])) < 1e-9 * pscale


def test_damage_state_survives_restart(tmp_path):
    base = EXPANDING.replace("run 600\n", "").format(boundary="s s p", nx=20, ny=20, seed=5,
                                                     flawopts="")
    dump = ("write_dump all custom {name} id type xu yu vx c_st[1] c_st[2] f_dmg[2] "
            "modify format float %.17g\n")
    probe = "compute st all sph/property/atom damage epsp\n"
    run_lammps(base + probe + "run 400\n" + dump.format(name="ref.dump"), str(tmp_path))
    run_lammps(base + probe + "run 250\nwrite_restart d.restart\n", str(tmp_path))
    cont = f"""
read_restart d.restart
pair_style sph/solid kernel cubic tensile 0.3 4
pair_coeff * * steinberg1996.sphmat steel_304 steel_304
fix sph all sph/solid
fix 2d all enforce2d
fix flaws all sph/flaws seed 5
fix dmg all sph/damage flaws flaws convert 1 2 strain pseudoplastic
neighbor $(0.5*2.0e-3) bin
compute st all sph/property/atom damage epsp
timestep 4e-8
run 150
""" + dump.format(name="cont.dump")
    run_lammps(cont, str(tmp_path))
    a = read_frame(str(tmp_path / "ref.dump"))[1]
    b = read_frame(str(tmp_path / "cont.dump"))[1]
    assert a["c_st[1]"].max() > 0.5    # damage happened before the restart
    assert np.array_equal(a["type"], b["type"])
    # round-off level: the restarted run builds its neighbour lists at other
    # steps, and damage thresholds amplify summation-order differences
    for col in ("xu", "yu", "vx", "c_st[1]", "c_st[2]", "f_dmg[2]"):
        scale = max(np.abs(a[col]).max(), 1e-300)
        assert np.abs(a[col] - b[col]).max() <= 1e-8 * scale, col


BAD = BLOCK.replace("fix flaws all sph/flaws seed {seed} {flawopts}\n", "{extra}run 0\n")


@pytest.mark.parametrize("extra,pattern", [
    ("fix f all sph/flaws\n", r"'seed N'.*is required"),
    ("fix f all sph/flaws seed -3\n", r"keyword seed: expected an integer > 0"),
    ("fix f all sph/flaws seed 1 thickness 0\n", r"keyword thickness: expected a length > 0"),
    ("fix f all sph/flaws seed 1 weibull 1e10\n", r"expected 'weibull K M'"),
    ("fix f all sph/flaws seed 1 colour red\n", r"Unknown fix sph/flaws keyword 'colour'"),
    ("fix f all sph/flaws seed 1\nfix d all sph/damage convert 1 2\n",
     r"'flaws FIX_ID'.*is required"),
    ("fix f all sph/flaws seed 1\nfix d all sph/damage flaws nope\n",
     r"keyword flaws: 'nope' is not the ID of a fix sph/flaws"),
    ("fix f all sph/flaws seed 1\nfix d all sph/damage flaws f convert 1 5\n",
     r"keyword convert: types 1 5 must be in 1..2"),
    ("fix f all sph/flaws seed 1\nfix d all sph/damage flaws f convert\n",
     r"keyword convert: expected pairs of atom types"),
    ("fix f all sph/flaws seed 1\nfix d all sph/damage flaws f crack_speed 2\n",
     r"keyword crack_speed: expected a factor in \(0, 1\]"),
    ("fix f all sph/flaws seed 1\nfix d all sph/damage flaws f strain total\n",
     r"keyword strain: expected stress or pseudoplastic"),
    ("fix f all sph/flaws seed 1\nfix d all sph/damage flaws f radius node\n",
     r"keyword radius: expected support or spacing, got 'node'"),
    ("mass 2 1.0\nfix f all sph/flaws seed 1\nfix d all sph/damage flaws f convert 1 2\n",
     r"types 1 and 2 have different masses"),
])
def test_bad_damage_input(tmp_path, extra, pattern):
    expect_error(BAD.format(boundary="s s p", nx=6, ny=6, extra=extra), str(tmp_path), pattern)


def test_missing_weibull_parameters(tmp_path):
    text = BLOCK.replace("steinberg1996.sphmat steel_304 steel_304",
                         f"{DATA}/solids.sphmat elastic_steel elastic_steel")
    expect_error(text.format(boundary="s s p", nx=6, ny=6, seed=1, flawopts="") + "run 0\n",
                 str(tmp_path), r"material 'elastic_steel' has no Weibull parameters")


def test_damaged_type_needs_material(tmp_path):
    text = BLOCK.replace("steel_304 steel_304", "steel_304 NULL")
    expect_error(text.format(boundary="s s p", nx=6, ny=6, seed=1, flawopts="") +
                 "fix d all sph/damage flaws flaws convert 1 2\nrun 0\n", str(tmp_path),
                 r"damaged type 2 has no material")


def _conversion_run(tmp_path, lump_h):
    """The damaging strip of sphtest, 300 steps, conversions counted per step.
    lump_h: None, or the h / dx of one atom of the strip made of the damaged
    type at the start (it sets the smoothing-length cap, so the cutoff, of
    that type)."""
    from sphtest import STRIP_ATOMS, STRIP_BOX, strip_styles

    lump = ""
    h = "h $(1.3*v_dx)"
    if lump_h is not None:
        lump = "set atom 1 type 2\n"
        h = "h v_hv"
    script = (STRIP_BOX + STRIP_ATOMS + lump +
              f"variable hv atom (type==1)*1.3*v_dx+(type==2)*{lump_h or 0}*v_dx\n" +
              strip_styles(h=h) + """
neigh_modify every 1 delay 0 check yes
timestep 2e-8
thermo_style custom step f_dmg[3]
thermo 1
run 300
""")
    run = run_lammps(script, str(tmp_path))
    converted = run.thermo[-1]["f_dmg[3]"]
    steps = sum(1 for a, b in zip(converted[:-1], converted[1:]) if b > a)
    builds = int(re.search(r"Neighbor list builds = (\d+)", run.output).group(1))
    return steps, builds


def test_conversion_rebuilds_lists_only_when_the_cutoff_changes(tmp_path):
    # same cutoff for the damaged type: the lists stay valid, no rebuild per conversion
    steps, builds = _conversion_run(tmp_path / "same", None)
    assert steps >= 10, steps
    assert builds < steps / 2, (builds, steps)
    # the damaged type has a larger cutoff: every step that converts rebuilds
    steps2, builds2 = _conversion_run(tmp_path / "larger", 2.6)
    assert steps2 >= 10, steps2
    assert builds2 >= steps2, (builds2, steps2)
