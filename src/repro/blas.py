"""BLAS threads, set from code: numpy's OpenBLAS and the one CasADi bundles for IPOPT.

Both libraries are OpenBLAS, reached through its C API with :mod:`ctypes`:
environment variables act only before a library is loaded, and the package's
results must not depend on what the caller exported. Snakemake already runs
each job with ``OPENBLAS_NUM_THREADS`` set to the job's threads; these helpers
give the same threading in the tests, the notebooks and any caller.
"""

from __future__ import annotations

import ctypes
import functools
from pathlib import Path

#: (get, set) symbol pairs of OpenBLAS's thread count: scipy-openblas (64-bit and 32-bit ints), plain OpenBLAS
_THREAD_SYMBOLS = (
    ("scipy_openblas_get_num_threads64_", "scipy_openblas_set_num_threads64_"),
    ("openblas_get_num_threads64_", "openblas_set_num_threads64_"),
    ("openblas_get_num_threads", "openblas_set_num_threads"),
)


def openblas_thread_controls(path):
    """The (get, set) thread-count functions of the OpenBLAS library at ``path``, or None.

    Parameters
    ----------
    path : str or Path
        A shared library; one that cannot be loaded or exports no OpenBLAS thread
        control gives None.

    Returns
    -------
    tuple of callable or None
        ``get()`` returns the thread count; ``set(n)`` sets it.
    """
    try:
        lib = ctypes.CDLL(str(path))
    except OSError:
        return None
    for get_name, set_name in _THREAD_SYMBOLS:
        getter, setter = getattr(lib, get_name, None), getattr(lib, set_name, None)
        if getter is not None and setter is not None:
            return getter, setter
    return None


#: file-name part of the OpenBLAS CasADi bundles (pinned by :func:`pin_solver_blas`, never numpy's)
_SOLVER_OPENBLAS = "libcasadi-tp-openblas"


def _numpy_openblas_controls():
    """(get, set) of the OpenBLAS this process has loaded for numpy, or None."""
    try:
        with open("/proc/self/maps", encoding="utf-8") as maps:
            paths = {line.split()[-1] for line in maps if "openblas" in line.lower() and line.split()[-1].startswith("/")}
    except OSError:
        return None
    paths = {path for path in paths if _SOLVER_OPENBLAS not in Path(path).name}
    for path in sorted(paths):
        controls = openblas_thread_controls(path)
        if controls is not None:
            return controls
    return None


class single_threaded_blas:
    """Context manager: run numpy's OpenBLAS on one thread, then restore.

    The ensemble gravity sum is a thin (3 x 561) by (561 x members) product
    repeated thousands of times; on a shared 2-core machine a multi-threaded
    BLAS spin-waits on a busy core and the product becomes 5-10x slower. Other
    BLAS builds are left alone (best effort, no effect on results).
    """

    def __enter__(self):
        self._controls = _numpy_openblas_controls()
        if self._controls is not None:
            self._previous = self._controls[0]()
            self._controls[1](1)
        return self

    def __exit__(self, *exc):
        if self._controls is not None:
            self._controls[1](self._previous)
        return False


@functools.cache
def pin_solver_blas(casadi_dir: str) -> bool:
    """Pin the OpenBLAS that CasADi bundles for IPOPT's MUMPS to one thread, for the process.

    Its threaded kernels split sums by the machine's core count, and on the flat
    costs (min power, min fuel) that moves IPOPT's path, so one thread gives the
    same numbers on any core count.

    Parameters
    ----------
    casadi_dir : str
        The installed ``casadi`` package's folder (``Path(casadi.__file__).parent``).

    Returns
    -------
    bool
        True if the bundled OpenBLAS was found and pinned.
    """
    for lib in sorted(Path(casadi_dir).glob(f"{_SOLVER_OPENBLAS}*")):
        controls = openblas_thread_controls(lib)
        if controls is not None:
            controls[1](1)
            return True
    return False
