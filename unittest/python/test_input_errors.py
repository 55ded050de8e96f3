"""Bad input must stop with a LAMMPS ERROR that names the bad argument;
legal but suspicious input must give a WARNING that names it."""

import math
import re

import pytest

from sphtest import DATA, expect_error, run_lammps

BOX = """
units {units}
dimension 2
boundary p p p
atom_style atomic
lattice sq 1.0e-3
region box block 0 6 0 6 -0.5 0.5
create_box 2 box
create_atoms 1 box
mass * 7.85e-3
"""

GOOD_PAIR = f"pair_style sph/solid\npair_coeff * * {DATA}/hydro.sphmat stiff NULL\n"
GOOD_FIX = "fix sph all sph/solid h 1.3e-3\n"


def script(body, units="si"):
    return BOX.format(units=units) + body + "run 0\n"


CASES = [
    ("pair_style sph/solid kernel gauss\n", r"kernel.*'gauss'.*cubic, wendland2, wendland4"),
    ("pair_style sph/solid alpha -1\n", r"keyword alpha.*>= 0"),
    ("pair_style sph/solid density sum\n", r"keyword density.*continuity or summation.*'sum'"),
    ("pair_style sph/solid alpha\n", r"keyword alpha: missing value"),
    ("pair_style sph/solid visc 1\n", r"Unknown pair style sph/solid keyword 'visc'"),
    ("pair_style sph/solid\npair_coeff * * hydro.sphmat stiff\n", r"one material name.*2 atom types"),
    ("pair_style sph/solid\npair_coeff 1 1 hydro.sphmat stiff stiff\n", r"must start with \* \*"),
    ("pair_style sph/solid\npair_coeff * * nofile.sphmat stiff stiff\n", r"cannot open material file 'nofile.sphmat'"),
    (f"pair_style sph/solid\npair_coeff * * {DATA}/hydro.sphmat steel stiff\n",
     r"no material named 'steel'.*copper_hydro, gas, stiff"),
    (f"pair_style sph/solid\npair_coeff * * {DATA}/hydro.sphmat NULL NULL\n", r"every atom type is NULL"),
    (GOOD_PAIR + "fix sph all sph/solid h -1\n", r"keyword h.*> 0"),
    (GOOD_PAIR + "fix sph all sph/solid h\n", r"keyword h: missing value"),
    (GOOD_PAIR + "fix sph all sph/solid h 1e-3 cfl 2\n", r"keyword cfl.*\(0, 1\]"),
    (GOOD_PAIR + "fix sph all sph/solid h 1e-3 hmax 0.5\n", r"keyword hmax.*>= 1"),
    (GOOD_PAIR + "fix sph all sph/solid h 1e-3 damage 2\n", r"keyword damage.*\[0, 1\]"),
    (GOOD_PAIR + "fix sph all sph/solid h 1e-3 stiffness 3\n", r"Unknown fix sph/solid keyword 'stiffness'"),
    (GOOD_PAIR + "fix sph all sph/solid\n", r"no smoothing length.*'h VALUE'"),
    (GOOD_PAIR + "fix sph all sph/solid h 1e-3 stress 1 2 3\n", r"keyword stress: expected 6 values"),
    (GOOD_PAIR + "fix sph all sph/solid h 1e-3 stress 1e8 0 0 0 0 0\n", r"keyword stress: .*traceless"),
    (GOOD_PAIR + "fix sph all sph/solid h 1e-3 motion maybe\n", r"motion|maybe"),
    (GOOD_PAIR + "fix sph all sph/solid h v_nothere\n", r"keyword h: variable 'nothere' does not exist"),
    (GOOD_PAIR + "variable hh equal 1e-3\nfix sph all sph/solid h v_hh\n", r"'hh' is not an atom-style variable"),
    ("pair_style zero 1.0\npair_coeff * *\n" + GOOD_FIX, r"requires pair_style sph/solid"),
    (GOOD_PAIR, r"requires fix sph/solid"),
    (GOOD_PAIR + GOOD_FIX + "compute c all sph/property/atom rho stress\n", r"unknown quantity 'stress'.*rho, e, p"),
    (GOOD_PAIR + GOOD_FIX + "compute c all sph/property/atom\n", r"expected at least one quantity"),
]


@pytest.mark.parametrize("body,pattern", CASES, ids=[f"case{i}" for i in range(len(CASES))])
def test_bad_input_gives_error(tmp_path, body, pattern):
    expect_error(script(body), str(tmp_path), pattern)


def test_wrong_units_rejected(tmp_path):
    expect_error(script(GOOD_PAIR + GOOD_FIX, units="metal"), str(tmp_path),
                 r"material units 'si' do not match the LAMMPS units 'metal'")


def write(tmp_path, text):
    path = tmp_path / "bad.sphmat"
    path.write_text(text)
    return str(path)


MATERIAL_CASES = [
    ("units si\nmaterial a\n  eos linear\n  rho0 1000\n  K 1e9\n  Kprime 4\nend\n",
     r"bad.sphmat' line 6: unknown key 'Kprime' for material 'a'"),
    ("units si\nmaterial a\n  eos linear\n  rho0 1000\nend\n",
     r"bad.sphmat' line 2: material 'a' is missing required key 'K'"),
    ("units si\nmaterial a\n  eos linear\n  rho0 1000\n  K 1e9x\nend\n",
     r"line 5: value '1e9x' of key 'K'"),
    ("units si\nmaterial a\n  eos vdw\n  rho0 1000\nend\n", r"unknown eos 'vdw'"),
    ("material a\n  eos linear\nend\n", r"line 1: material before the 'units' header"),
    ("units si\nmaterial a\n  eos linear\n  rho0 1000\n  K 1e9\n", r"line 2: material 'a' has no 'end' line"),
]


@pytest.mark.parametrize("text,pattern", MATERIAL_CASES, ids=[f"mat{i}" for i in range(len(MATERIAL_CASES))])
def test_bad_material_file_gives_error(tmp_path, text, pattern):
    path = write(tmp_path, text)
    body = f"pair_style sph/solid\npair_coeff * * {path} a NULL\n" + GOOD_FIX
    expect_error(script(body), str(tmp_path), pattern)


# Inputs that LAMMPS accepts but the models cannot represent, or that make
# two commands contradict each other: each ran to a silently wrong result
# before it was refused.
FLAWS = "fix fl all sph/flaws seed 1 weibull 1e12 2\n"
REFUSED = [
    # an adaptive step with no atom to limit it
    (GOOD_PAIR + "group none empty\nfix sph none sph/solid h 1.3e-3 cfl 0.25\n",
     r"Fix sph/solid keyword cfl: the fix group 'none' has no atoms with a material"),
    (GOOD_PAIR + "fix sph all sph/solid h 1.3e-3\nrun_style respa 2 2\n",
     r"Fix sph/solid cannot be used with run_style respa.*run_style verlet"),
    # two damage integrators on the same atoms double the damage rate
    (GOOD_PAIR + GOOD_FIX + FLAWS + "fix d1 all sph/damage flaws fl\nfix d2 all sph/damage flaws fl\n",
     r"Fix sph/damage 'd1' and fix sph/damage 'd2' both act on 36 atoms"),
    (GOOD_PAIR + GOOD_FIX + FLAWS + "group one id 1\nfix d1 all sph/damage flaws fl\n"
     "fix d2 one sph/damage flaws fl\n", r"'d1' and fix sph/damage 'd2' both act on 1 atoms"),
    (GOOD_PAIR + GOOD_FIX + FLAWS + "fix d all sph/damage flaws fl growth number\n",
     r"Fix sph/damage keyword growth: expected fraction, count or unweighted, got 'number'"),
    # a damaged type that converts again
    (GOOD_PAIR + GOOD_FIX + FLAWS + "fix d all sph/damage flaws fl convert 1 2 2 1\n",
     r"keyword convert: type 2 is the damaged type of type 1 and cannot itself convert \(to type 1\)"),
    (GOOD_PAIR + GOOD_FIX + FLAWS + "fix d all sph/damage flaws fl convert 2 1 1 2\n",
     r"keyword convert: type 1 is the damaged type of type 2 and cannot itself convert \(to type 2\)"),
    # (a box of three types)
    (BOX.replace("create_box 2", "create_box 3").format(units="si") +
     f"pair_style sph/solid\npair_coeff * * {DATA}/hydro.sphmat stiff stiff stiff\n" + GOOD_FIX +
     FLAWS + "fix d all sph/damage flaws fl convert 1 2 1 3\n",
     r"keyword convert: type 1 is given twice \(to types 2 and 3\)"),
    # degenerate Weibull distributions: every flaw at strain 0 or at one strain
    (GOOD_PAIR + GOOD_FIX + "fix fl all sph/flaws seed 1 weibull 1e12 1e-300\n",
     r"Fix sph/flaws keyword weibull: M must be in \[0.5, 100\]"),
    (GOOD_PAIR + GOOD_FIX + "fix fl all sph/flaws seed 1 weibull 1e12 1e300\n",
     r"Fix sph/flaws keyword weibull: M must be in \[0.5, 100\]"),
    (GOOD_PAIR + GOOD_FIX + "fix fl all sph/flaws seed 1 weibull 1e-300 0.5\n",
     r"Fix sph/flaws: material 'stiff': flaw seeding: the activation strains of its \d+ flaws, "
     r"\(j / \(k V\)\)\^\(1/m\) = inf to inf, are not all finite and > 0"),
    # a viscosity that stalls the time step
    (f"pair_style sph/solid alpha 1e300\npair_coeff * * {DATA}/hydro.sphmat stiff NULL\n" + GOOD_FIX,
     r"Pair style sph/solid keyword alpha: expected a value >= 0 and <= 100, got 1e\+300"),
    (f"pair_style sph/solid beta 1e5\npair_coeff * * {DATA}/hydro.sphmat stiff NULL\n" + GOOD_FIX,
     r"Pair style sph/solid keyword beta: expected a value >= 0 and <= 100, got 100000"),
]


@pytest.mark.parametrize("body,pattern", REFUSED, ids=[f"refused{i}" for i in range(len(REFUSED))])
def test_meaningless_input_gives_error(tmp_path, body, pattern):
    text = body + "run 0\n" if body.startswith("\nunits") else script(body)
    expect_error(text, str(tmp_path), pattern)


def warnings_of(tmp_path, body):
    run = run_lammps(script(body), str(tmp_path))
    return [l for l in run.output.splitlines() if l.startswith("WARNING")]


STIFF_C = math.sqrt(1.6e11 / 7850.0)    # linear EOS: c = sqrt(K / rho0)
# the Courant limit of the lattice at rest, h / (c (1 + 1.2 alpha)), alpha = 1
CFL_LIMIT = 1.3e-3 / (STIFF_C * 2.2)

# legal input that is almost certainly a mistake: the run goes on, with a WARNING
WARNED = [
    # per-atom volume m/rho0 against (h / 1.3)^d: 1e-300/7850 vs 1e-6
    (GOOD_PAIR + "mass * 1e-300\n" + GOOD_FIX,
     r"Fix sph/solid: type 1: per-atom volume m/rho = 1.27e-304 .* \(h/1.3\)\^2 = 1e-06"),
    (GOOD_PAIR + "mass * 0.785\n" + GOOD_FIX,
     r"type 1: per-atom volume m/rho = 0.0001 but .* = 1e-06, a factor 100 apart \(more than 4\)"),
    # a fixed time step above the Courant limit of the initial state
    (GOOD_PAIR + GOOD_FIX + "timestep 1e-6\n",
     r"Fix sph/solid: the time step 1e-06 exceeds the Courant limit 1.3\d+e-07 of the state "
     r"at the start of the run .*timestep or keyword cfl"),
    (GOOD_PAIR + "group none empty\nfix sph none sph/solid h 1.3e-3\n",
     r"Fix sph/solid: the fix group 'none' has no atoms with a material"),
]


@pytest.mark.parametrize("body,pattern", WARNED, ids=[f"warned{i}" for i in range(len(WARNED))])
def test_suspicious_input_gives_warning(tmp_path, body, pattern):
    warnings = warnings_of(tmp_path, body)
    assert any(re.search(pattern, w) for w in warnings), (warnings, pattern)


@pytest.mark.parametrize("body", [
    GOOD_PAIR + GOOD_FIX + "timestep 1e-8\n",    # below the Courant limit
    GOOD_PAIR + "fix sph all sph/solid h 1.3e-3 cfl 0.3\ntimestep 1e-3\n",    # cfl sets the step
], ids=["small_dt", "cfl"])
def test_consistent_input_gives_no_warning(tmp_path, body):
    assert warnings_of(tmp_path, body) == []


@pytest.mark.parametrize("nprocs", [1, 2])
def test_adaptive_step_starts_from_the_courant_limit(tmp_path, nprocs):
    # timestep 1e-3 is 10^4 times the stable step: with cfl the first step
    # must already be the Courant step of the initial state, not 1e-3
    body = GOOD_PAIR + "fix sph all sph/solid h 1.3e-3 cfl 0.25\ntimestep 1e-3\n" \
        "thermo_style custom step dt time etotal\nthermo_modify format float %.15g\nthermo 1\n" \
        "run 3\n"
    run = run_lammps(script(body).replace("run 0\n", ""), str(tmp_path), nprocs=nprocs)
    th = run.thermo[-1]
    # the lattice is at rest and uniform: the limit is the sound-speed term
    assert th["Dt"][0] == pytest.approx(0.25 * CFL_LIMIT, rel=1e-9)
    assert th["Time"][1] == pytest.approx(0.25 * CFL_LIMIT, rel=1e-9)
    assert th["Dt"][-1] == pytest.approx(0.25 * CFL_LIMIT, rel=1e-6)


# a material file that is cut or unrepresentable where it looks fine
BAD_VALUE_CASES = [
    # a NUL byte ends a C string: the value read would be 1.6 and 78
    ("units si\nmaterial a\n  eos linear\n  rho0 7850\n  K 1.6\x00e11\nend\n",
     r"bad.sphmat' line 5: NUL byte in the line of key 'K' in material 'a'"),
    ("units si\nmaterial a\n  eos linear\n  rho0 78\x0050\n  K 1.6e11\nend\n",
     r"bad.sphmat' line 4: NUL byte in the line of key 'rho0'"),
    ("units si\nmaterial a\n  eos linear\n  rho0 7850\n  K 1.6e11\n  weibull_k 1e-400\nend\n",
     r"bad.sphmat' line 6: value '1e-400' of key 'weibull_k' in material 'a' underflows to 0"),
    ("units si\nmaterial a\n  eos linear\n  rho0 7850\n  K 1.6e11\n  weibull_k 1e12\n"
     "  weibull_m 1e-300\nend\n",
     r"bad.sphmat' line 7: key 'weibull_m' of material 'a' must be in \[0.5, 100\]"),
]


@pytest.mark.parametrize("text,pattern", BAD_VALUE_CASES, ids=[f"value{i}" for i in range(len(BAD_VALUE_CASES))])
def test_unrepresentable_material_file_gives_error(tmp_path, text, pattern):
    path = write(tmp_path, text)
    body = f"pair_style sph/solid\npair_coeff * * {path} a NULL\n" + GOOD_FIX
    expect_error(script(body), str(tmp_path), pattern)


@pytest.mark.parametrize("index", [0, 2, 3], ids=["empty_cfl_group", "two_damage", "two_damage_one_atom"])
def test_collective_checks_on_two_ranks(tmp_path, index):
    # the atom counts are sums over the ranks: the same message as on one rank
    body, pattern = REFUSED[index]
    expect_error(script(body), str(tmp_path), pattern, nprocs=2)


def test_sphere_default_masses_warned(tmp_path):
    # atom_style sphere gives each atom the mass of a sphere of diameter 1 and
    # density 1 (pi/6), not rho0 dx^2; with per-atom masses the mass command
    # does not apply
    text = script(GOOD_PAIR + GOOD_FIX).replace("atom_style atomic", "atom_style sphere") \
        .replace("mass * 7.85e-3\n", "")
    run = run_lammps(text, str(tmp_path))
    volume = math.pi / 6 / 7850.0
    warnings = [l for l in run.output.splitlines() if l.startswith("WARNING")]
    assert any(f"type 1: per-atom volume m/rho = {volume:.3g} but" in w and
               "(h/1.3)^2 = 1e-06" in w for w in warnings), warnings


def test_smaller_first_step_is_kept(tmp_path):
    # a timestep below the Courant step is the first step (a cold start may
    # need it); from the end of the first step on the step adapts
    body = GOOD_PAIR + "fix sph all sph/solid h 1.3e-3 cfl 0.25\ntimestep 1e-9\n" \
        "thermo_style custom step dt time\nthermo_modify format float %.15g\nthermo 1\nrun 2\n"
    th = run_lammps(script(body).replace("run 0\n", ""), str(tmp_path)).thermo[-1]
    assert th["Dt"][0] == 1e-9 and th["Time"][1] == pytest.approx(1e-9, rel=1e-12)
    assert th["Dt"][1] == pytest.approx(0.25 * CFL_LIMIT, rel=1e-6)
