"""The input scripts shown in README.md and doc/*.rst, run as they are written.

Every LAMMPS code block of the README (```lammps fences) and of the doc
pages (``.. code-block:: LAMMPS``) that is a complete input script (it
creates or reads a box and has a ``run``) is extracted and run verbatim,
with one change: the length of its ``run`` commands is replaced by the
length given in SCRIPTS below (a textual substitution of ``run N`` by ``run
M``), so that the suite stays short.  Each script then has one physical
number checked against its expected value.  A complete script shown in the
docs without an entry in SCRIPTS fails the test, so that a new one gets a
check too.  The command lines of the doc page of the Python package that
post-process the dump of such a script are run as well.
"""

import glob
import os
import re
import shlex

import numpy as np
import pytest

from sphtest import ROOT, run_lammps
from sphfailure.dumps import LammpsDump

_FENCE = re.compile(r"^```lammps\s*$\n(.*?)^```\s*$", re.M | re.S | re.I)
_RUN = re.compile(r"^(\s*run\s+)(\d+)(.*)$", re.M)


def _rst_blocks(text, language):
    """Contents of the ``.. code-block:: <language>`` blocks of an rst text."""
    lines = text.split("\n")
    blocks = []
    i = 0
    head = re.compile(r"^(\s*)\.\. code-block::\s*" + re.escape(language) + r"\s*$")
    while i < len(lines):
        m = head.match(lines[i])
        if not m:
            i += 1
            continue
        indent = len(m.group(1))
        j = i + 1
        body = []
        while j < len(lines) and (not lines[j].strip() or
                                  len(lines[j]) - len(lines[j].lstrip()) > indent):
            body.append(lines[j])
            j += 1
        pad = min((len(l) - len(l.lstrip()) for l in body if l.strip()), default=0)
        blocks.append("\n".join(l[pad:] for l in body).strip("\n") + "\n")
        i = j
    return blocks


def _is_script(block):
    return (re.search(r"^\s*(create_box|read_data|read_restart)\s", block, re.M) is not None
            and _RUN.search(block) is not None)


def doc_scripts():
    """{name: script}: the complete input scripts, named ``FILE#k`` (k-th of the file)."""
    found = {}
    sources = [("README.md", _FENCE.findall(open(os.path.join(ROOT, "README.md")).read()))]
    for path in sorted(glob.glob(os.path.join(ROOT, "doc", "*.rst"))):
        sources.append((os.path.relpath(path, ROOT),
                        _rst_blocks(open(path).read(), "LAMMPS")))
    for name, blocks in sources:
        k = 0
        for b in blocks:
            if _is_script(b):
                k += 1
                found[f"{name}#{k}"] = b
    return found


def _shorten(script, steps):
    """``run N`` -> ``run steps`` (the one change made to a shown script)."""
    out, n = _RUN.subn(lambda m: f"{m.group(1)}{steps}{m.group(3)}", script)
    assert n >= 1
    return out


# --------------------------------------------------------------------------
# the checks, one per shown script
# --------------------------------------------------------------------------

def check_readme_impact(run):
    """Copper flyer on a copper target: the flyer moves at 400 m/s (box
    units), and behind the two shocks both plates move at u_p = v/2 under the
    pressure of the symmetric-impact Hugoniot, p = rho0 (C0 + S1 u_p) u_p
    (Mie-Grueneisen copper of potentials/steinberg1996.sphmat): 7.6 GPa."""
    dump = LammpsDump(os.path.join(run.workdir, "impact.dump"))
    first = dump[0]
    flyer = first["type"] == 1
    assert np.allclose(first["vx"][flyer], 400.0) and np.allclose(first["vx"][~flyer], 0.0)
    assert first.time == 0.0 and dump[-1].time > 0.0  # dump_modify time yes
    rho0, c0, s1, up = 8930.0, 3940.0, 1.489, 200.0
    p_hugoniot = rho0 * (c0 + s1 * up) * up
    last = dump[-1]
    pcol = last.columns[last.columns.index("vx") + 2]  # c_state[2] = p
    x, vx, p = last["x"], last["vx"], last[pcol]
    # the shocked region at the last frame: from the interface (x = 0) to
    # well inside both shock fronts (Us = C0 + S1 u_p = 4.24 km/s)
    us = c0 + s1 * up
    shocked = np.abs(x) < 0.6 * (us - up) * last.time
    assert shocked.sum() > 100
    assert np.median(p[shocked]) == pytest.approx(p_hugoniot, rel=0.1)
    assert np.median(vx[shocked]) == pytest.approx(up, rel=0.05)
    # ahead of the shock in the target: at rest, unloaded
    ahead = x > 1.3 * us * last.time
    assert ahead.sum() > 100 and np.all(np.abs(vx[ahead]) < 1.0)


def check_damage_square(run):
    """Expanding steel square (fix sph/damage page): the edges move apart at
    +-150 m/s and the square fails in tension: damage reaches 1 and nodes
    are converted to the damaged type 2."""
    dump = LammpsDump(os.path.join(run.workdir, "dump.dmg"))
    first, last = dump[0], dump[-1]
    assert float(np.max(first["vx"])) == pytest.approx(150.0, rel=0.05)
    assert float(np.min(first["vx"])) == pytest.approx(-150.0, rel=0.05)
    assert first.time == 0.0 and last.time == pytest.approx(run.last("Step") * 4e-8, rel=1e-9)
    assert float(np.max(last["damage"])) == pytest.approx(1.0)
    assert int(np.sum(last["type"] == 2)) > 0
    assert run.last("f_dmg[3]") == int(np.sum(last["type"] == 2))


#: name -> (steps of each run command, check)
SCRIPTS = {
    "README.md#1": (600, check_readme_impact),
    "doc/fix_sph_damage.rst#1": (600, check_damage_square),
}


def test_every_shown_script_has_a_check():
    found = doc_scripts()
    assert set(found) == set(SCRIPTS), (
        f"complete input scripts in the docs: {sorted(found)}; with a check here: "
        f"{sorted(SCRIPTS)}")


def _python_rst_commands_on(dump_name):
    """The lines of the bash blocks of doc/python.rst that run sphfailure on ``dump_name``."""
    text = open(os.path.join(ROOT, "doc", "python.rst")).read()
    cmds = []
    for b in _rst_blocks(text, "bash"):
        for line in b.splitlines():
            if line.startswith("sphfailure ") and dump_name in line.split():
                cmds.append(line)
    return cmds


@pytest.mark.parametrize("name", sorted(SCRIPTS))
def test_shown_script_runs_verbatim(tmp_path, name):
    script = doc_scripts()[name]
    steps, check = SCRIPTS[name]
    run = run_lammps(_shorten(script, steps), str(tmp_path))
    assert not run.error_lines()
    check(run)
    if name == "doc/fix_sph_damage.rst#1":
        # the post-processing commands of the Python page, on this run's dump
        from sphfailure.cli import main

        cmds = _python_rst_commands_on("dump.dmg")
        assert len(cmds) >= 4
        cwd = os.getcwd()
        os.chdir(tmp_path)
        try:
            for line in cmds:
                assert main(shlex.split(line)[1:] + ["-q"]) == 0, line
        finally:
            os.chdir(cwd)
        from sphfailure.catalog import read_catalog

        tables = read_catalog(str(tmp_path / "cat.h5"))
        assert len(tables) == len(LammpsDump(str(tmp_path / "dump.dmg")))
