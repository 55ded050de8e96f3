"""SPH-FAILURE: SPH solid mechanics with material failure for LAMMPS.

Importing this package makes the plugin's styles (pair sph/solid, fix sph/solid,
compute sph/property/atom, ...) available to every ``lammps.lammps()`` instance
created afterwards: it puts the plugin's folder on LAMMPS_PLUGIN_PATH and loads
the MPI library of the LAMMPS wheel, which the ``lammps`` module otherwise only
finds when LD_LIBRARY_PATH was set before Python started.
"""

import ctypes
import os

__version__ = "0.1.0"

_HERE = os.path.dirname(os.path.abspath(__file__))


def plugin_dir():
    """Folder holding ``sphfailureplugin.so``."""
    return _HERE


def _entry_point_dir():
    """The ``lammps.plugins`` entry point: called by the LAMMPS wheel's ``lmp``
    launcher, which puts the returned folder in front of LAMMPS_PLUGIN_PATH
    itself.  Importing this package has already put it there (and a user may
    have too): removed here, or LAMMPS would find the folder twice and load
    the plugin twice ("Loaded 1 plugins" printed twice)."""
    paths = [p for p in os.environ.get("LAMMPS_PLUGIN_PATH", "").split(":")
             if p and os.path.realpath(p) != os.path.realpath(_HERE)]
    if paths:
        os.environ["LAMMPS_PLUGIN_PATH"] = ":".join(paths)
    else:
        os.environ.pop("LAMMPS_PLUGIN_PATH", None)
    return _HERE


def plugin_path():
    """Full path of the plugin shared object."""
    return os.path.join(_HERE, "sphfailureplugin.so")


def potentials_dir():
    """Folder of the material files installed with the package."""
    return os.path.join(_HERE, "potentials")


def _preload_mpi():
    """Load the mpich wheel's libmpi globally so that liblammps can be opened."""
    try:
        from importlib import metadata

        files = metadata.files("mpich") or []
        for f in files:
            if str(f).endswith("libmpi.so.12"):
                ctypes.CDLL(str(f.locate()), mode=ctypes.RTLD_GLOBAL)
                return str(f.locate())
    except Exception:  # an MPI from elsewhere (cluster install): nothing to do
        pass
    return None


def _register():
    paths = [p for p in os.environ.get("LAMMPS_PLUGIN_PATH", "").split(":") if p]
    if _HERE not in paths:
        os.environ["LAMMPS_PLUGIN_PATH"] = ":".join([_HERE] + paths)


_preload_mpi()
_register()

_SUBMODULES = ("analytic", "catalog", "dumps", "fragments", "logs", "plots", "problems",
               "progress", "session", "cli")


def __getattr__(name):
    # sphfailure.problems etc. without an explicit import of the submodule
    if name in _SUBMODULES:
        import importlib

        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
