"""Per-atom memory of the SPH-FAILURE styles.

- fix sph/solid reports at every run set-up, on rank 0, the doubles it holds
  per atom slot by part (state, derived, rates, integrator) and those of every
  other SPH-FAILURE style (their memory_usage()); the parts add up, and the
  fields a run does not need (the correction matrix without `gradient
  corrected`, the limiter's velocity gradients without formulation crk, the
  fragment IDs without `separate`, the stress fields of a fluid) are not
  allocated.
- fix sph/flaws keeps the flaws of all local atoms in one pool, each atom's
  range contiguous: its memory follows the mean flaw count, not the largest,
  and the ranges of atoms that migrated away are reclaimed.  Every atom keeps
  its flaws, bit for bit, through many migrations on 2 ranks.
"""

import os
import re

import pytest

from sphtest import ROOT, run_lammps

MEMORY_LINE = re.compile(
    r"SPH-FAILURE memory per atom slot \(doubles\): fix sph/solid (\d+) \(state (\d+), "
    r"derived (\d+), rates (\d+), integrator (\d+)\)(.*); all ([0-9.]+) \((\d+) bytes\)")


def memory_reports(output):
    out = []
    for m in MEMORY_LINE.finditer(output):
        others = dict((k.strip(), float(v)) for k, v in
                      re.findall(r", ((?:fix|compute|pair) [a-z/]+) ([0-9.]+)", m.group(6)))
        out.append(dict(solid=int(m.group(1)), state=int(m.group(2)), derived=int(m.group(3)),
                        rates=int(m.group(4)), integrator=int(m.group(5)), others=others,
                        total=float(m.group(7)), bytes=int(m.group(8))))
    return out


ROD = os.path.join(ROOT, "examples", "tensile_rod", "in.tensile_rod")


@pytest.mark.parametrize("cracks", ["auto"])
def test_memory_report_of_the_tensile_rod_chain(tmp_path, cracks):
    # the tensile rod example's whole chain, a few steps at 60x15
    script = open(ROD).read()
    run = run_lammps(script, str(tmp_path), variables=dict(
        nx=60, tend=2e-7, out=str(tmp_path / "rod"), cracks=cracks,
        matfile=os.path.join(ROOT, "potentials", "steinberg1996.sphmat")))
    reports = memory_reports(run.output)
    assert reports, run.output[-3000:]
    r = reports[-1]
    # the parts add up, and so does the whole chain
    assert r["state"] + r["derived"] + r["rates"] + r["integrator"] == r["solid"]
    assert r["total"] == pytest.approx(r["solid"] + sum(r["others"].values()), abs=0.1 * 8)
    assert r["bytes"] == pytest.approx(8 * r["total"], abs=1)
    for style in ("fix sph/flaws", "fix sph/damage", "compute sph/fragment/atom",
                  "pair sph/solid"):
        assert style in r["others"], r["others"]
    # formulation standard with separate, no gradient correction: the state
    # (rho e h S eps_p eps_p_rate D vest Y fragment = 17), P c G sigma (9),
    # the rates (rho e h: 3, L: 9, S: 6 = 18) and the Heun corrector base and
    # prediction of rho e h S (18) with eps_p and D of the step (4): 66,
    # without B (6) and the limiter's L of the last two evaluations (18)
    assert (r["state"], r["derived"], r["rates"], r["integrator"]) == (17, 9, 18, 22)
    # fix sph/damage: strain, largest strain, activated flaws
    assert r["others"]["fix sph/damage"] == pytest.approx(3.0)


def test_fluid_run_holds_no_stress_fields(tmp_path):
    script = """
units si
dimension 2
boundary s s p
atom_style atomic
atom_modify map array
lattice sq 0.001 origin 0.5 0.5 0.0
region box block 0 20 0 10 -0.5 0.5
create_box 1 box
create_atoms 1 box
mass 1 $(1000*0.001*0.001)
pair_style sph/solid kernel cubic formulation standard
pair_coeff * * water.sphmat water
fix sph all sph/solid h 0.0013
fix 2d all enforce2d
neighbor 0.0005 bin
timestep 1e-7
run 2
"""
    with open(tmp_path / "water.sphmat", "w") as fh:
        fh.write("units si\nmaterial water\n  eos linear\n  rho0 1000\n  K 2.2e9\n"
                 "  strength none\nend\n")
    run = run_lammps(script, str(tmp_path))
    r = memory_reports(run.output)[-1]
    # no sigma, L, dS, nor the corrector base and prediction of S (6 + 9 + 6
    # + 12); the state rho e h S eps_p eps_p_rate D vest Y (16), P c G (3),
    # the rates of rho e h (3), the corrector base and prediction of rho e h
    # (6) with eps_p and D of the step (4)
    assert r["state"] == 16 and r["derived"] == 3 and r["rates"] == 3, r
    assert r["integrator"] == 10, r


FLAW_TRAIN = """
units si
dimension 2
boundary p s p
atom_style atomic
atom_modify map array
variable L equal 0.05
variable dx equal ${L}/400
region box block $(-0.5*v_L) $(0.5*v_L) 0 $(v_L/3) -0.5 0.5 units box
create_box 1 box
lattice sq ${dx} origin 0.5 0.5 0.0
create_atoms 1 box
mass * $(7900*v_dx*v_dx)
reset_atoms id sort yes
pair_style sph/solid kernel cubic formulation standard
pair_coeff * * MATFILE steel_304
fix sph all sph/solid h $(1.3*v_dx) motion no
fix flaws all sph/flaws seed 77
neighbor $(0.5*v_dx) bin
neigh_modify every 1 delay 0 check yes
timestep 1e-7
run 0
write_data before.data nocoeff
# a rigid translation by twice the box in 50 steps: every atom crosses both
# rank boundaries four times, and each crossing appends its flaws on the new rank
fix move all move linear $(2*v_L/(50*1e-7)) 0 0 units box
run 50
unfix move
run 0
write_data after.data nocoeff
"""


def flaw_strains(path):
    """{atom ID: [strains...]} from the flaws_strains section of a data file."""
    out = {}
    section = False
    with open(path) as fh:
        for line in fh:
            s = line.strip()
            if s == "flaws_strains":
                section = True
                continue
            if section:
                if not s:
                    if out:
                        break
                    continue
                w = s.split()
                if len(w) != 3:
                    break
                out.setdefault(int(w[0]), []).append((int(w[1]), w[2]))
    return {k: [v for _, v in sorted(lst)] for k, lst in out.items()}


def test_flaws_survive_migration_and_the_pool_stays_compact(tmp_path):
    matfile = os.path.join(ROOT, "potentials", "steinberg1996.sphmat")
    run = run_lammps(FLAW_TRAIN.replace("MATFILE", matfile), str(tmp_path), nprocs=2)
    before = flaw_strains(tmp_path / "before.data")
    after = flaw_strains(tmp_path / "after.data")
    assert len(before) == 400 * 133
    # the same flaws, to the last digit, for every atom
    assert after == before
    total = sum(len(v) for v in before.values())
    mean = total / len(before)
    assert mean > 9
    # per atom slot: 4 (count, first, [count, weakest] for output) + the
    # pool; once seeded the pool holds the live flaws exactly
    reports = memory_reports(run.output)
    seeded = reports[1]["others"]["fix sph/flaws"] - 4
    final = reports[-1]["others"]["fix sph/flaws"] - 4
    assert seeded > 0.7 * mean, (seeded, mean)    # 26.6k atoms in 32768 slots per rank
    # after the migrations at most 1.25 x the live flaws (+ 1024 values),
    # growing by a quarter at a time; without the reclaiming of ranges the
    # pool would hold the flaws of every crossing, about 5 x the live ones
    assert final < 1.6 * seeded + 0.1, (final, seeded)
