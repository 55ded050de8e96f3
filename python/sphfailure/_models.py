"""The numbers and the material-file parser of the C++ models, for Python.

Loads ``libsphfailure_models.so`` (the C API of ``src/SPH-FAILURE/sph_capi.h``,
built from the LAMMPS-free model layer and installed beside the plugin) with
:mod:`ctypes`, so that the kernel support, the fragment defaults and columns
and the reading of material files are written once, in C++, and Python
cannot drift from them.  No LAMMPS instance is needed.
"""

from __future__ import annotations

import ctypes
import functools
import json
import os

__all__ = ["MaterialFileError", "library_path", "kernel_names", "kernel_eta_max",
           "fragment_default_threshold", "crack_block_radius", "fragment_cdf_default",
           "fragment_columns", "read_material_file_json", "parse_material_text_json"]

_HERE = os.path.dirname(os.path.abspath(__file__))
_LIBNAME = "libsphfailure_models.so"
#: the interface version this module was written for (sphf_capi_version)
_CAPI_VERSION = 2


class MaterialFileError(ValueError):
    """A material file the C++ parser refuses; the message is the parser's
    (file, line, key), the text LAMMPS would report in its ERROR line."""


def library_path():
    """Path of the C API library of the installed package."""
    return os.path.join(_HERE, _LIBNAME)


@functools.lru_cache(maxsize=None)
def _lib():
    path = library_path()
    if not os.path.isfile(path):
        raise ImportError(f"{_LIBNAME} not found in {_HERE}: the sphfailure package must be "
                          "installed with its compiled parts (pip install .)")
    lib = ctypes.CDLL(path)
    # strings made by the library are taken as void pointers: they go back to sphf_free
    out = ctypes.POINTER(ctypes.c_void_p)
    lib.sphf_capi_version.restype = ctypes.c_int
    version = lib.sphf_capi_version()
    if version != _CAPI_VERSION:
        raise ImportError(f"{path}: C API version {version}, this module expects {_CAPI_VERSION}")
    lib.sphf_kernel_names.restype = ctypes.c_char_p
    lib.sphf_kernel_eta_max.argtypes = [ctypes.c_char_p, ctypes.c_int,
                                        ctypes.POINTER(ctypes.c_double), out]
    lib.sphf_kernel_eta_max.restype = ctypes.c_int
    lib.sphf_fragment_default_threshold.restype = ctypes.c_double
    lib.sphf_crack_block_radius.restype = ctypes.c_double
    lib.sphf_fragment_cdf_default.argtypes = [ctypes.POINTER(ctypes.c_int),
                                              ctypes.POINTER(ctypes.c_double),
                                              ctypes.POINTER(ctypes.c_double)]
    lib.sphf_fragment_cdf_default.restype = None
    lib.sphf_fragment_ncolumns.restype = ctypes.c_int
    lib.sphf_fragment_column_name.argtypes = [ctypes.c_int]
    lib.sphf_fragment_column_name.restype = ctypes.c_char_p
    lib.sphf_material_file_json.argtypes = [ctypes.c_char_p, ctypes.c_char_p, out, out]
    lib.sphf_material_file_json.restype = ctypes.c_int
    lib.sphf_material_text_json.argtypes = [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p,
                                            out, out]
    lib.sphf_material_text_json.restype = ctypes.c_int
    lib.sphf_free.argtypes = [ctypes.c_void_p]
    lib.sphf_free.restype = None
    return lib


def _take(ptr):
    """Text of a string returned by the library, which is then released."""
    if not ptr.value:
        return None
    try:
        return ctypes.string_at(ptr.value).decode()
    finally:
        _lib().sphf_free(ptr.value)


def _call_json(fn, *args):
    out, err = ctypes.c_void_p(), ctypes.c_void_p()
    rc = fn(*args, ctypes.byref(out), ctypes.byref(err))
    text, message = _take(out), _take(err)
    if rc == 1:
        raise MaterialFileError(message)
    if rc != 0:
        raise RuntimeError(f"sphfailure C API: {message}")
    return json.loads(text)


def _enc(s):
    return None if s is None else s.encode() if isinstance(s, str) else os.fsencode(s)


def kernel_names():
    """Kernel names of pair sph/solid (``('cubic', 'wendland2', 'wendland4')``)."""
    return tuple(n.strip() for n in _lib().sphf_kernel_names().decode().split(","))


@functools.lru_cache(maxsize=None)
def kernel_eta_max(name="cubic", dim=3):
    """Support radius, in units of h, of kernel ``name`` in ``dim`` dimensions
    (``SPHFailure::Kernel::eta_max()``); :class:`ValueError` for an unknown
    kernel or dimension."""
    value, err = ctypes.c_double(), ctypes.c_void_p()
    rc = _lib().sphf_kernel_eta_max(_enc(name), int(dim), ctypes.byref(value), ctypes.byref(err))
    message = _take(err)
    if rc != 0:
        raise ValueError(message or f"kernel {name!r}: error {rc}")
    return value.value


def fragment_default_threshold():
    """Default damage threshold of compute sph/fragment/atom."""
    return float(_lib().sphf_fragment_default_threshold())


def crack_block_radius():
    """Blocking radius of a failed node of the crack visibility criterion, in
    units of its spacing (m/rho)^(1/d)."""
    return float(_lib().sphf_crack_block_radius())


def fragment_cdf_default():
    """``(N, fmin, fmax)``: the default sample grid of the cumulative mass
    distribution of compute sph/fragments."""
    n, lo, hi = ctypes.c_int(), ctypes.c_double(), ctypes.c_double()
    _lib().sphf_fragment_cdf_default(ctypes.byref(n), ctypes.byref(lo), ctypes.byref(hi))
    return n.value, lo.value, hi.value


@functools.lru_cache(maxsize=None)
def fragment_columns():
    """Names of the columns of the compute sph/fragments table, in order."""
    lib = _lib()
    return tuple(lib.sphf_fragment_column_name(k).decode()
                 for k in range(lib.sphf_fragment_ncolumns()))


def read_material_file_json(path, units=None):
    """The materials of a material file as the C++ parser reads them, for
    the LAMMPS units ``units`` (None: the file's own): the JSON object of
    ``sphf_material_file_json`` as a dict.  :class:`MaterialFileError` with
    the parser's message for a file it refuses."""
    return _call_json(_lib().sphf_material_file_json, _enc(os.fspath(path)), _enc(units))


def parse_material_text_json(text, filename="(text)", units=None):
    """As :func:`read_material_file_json` for the text of a material file."""
    return _call_json(_lib().sphf_material_text_json, _enc(text), _enc(filename), _enc(units))
