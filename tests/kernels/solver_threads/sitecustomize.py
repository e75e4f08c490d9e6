"""IPOPT's bundled OpenBLAS on ``REPRO_SOLVER_BLAS_THREADS`` threads, for a developer check only.

``tests/kernels/run-under-openblas-kernels --solver-threads N`` puts this folder
on ``PYTHONPATH``, so every Python process of the run (pytest, and each
Snakemake job of its build) starts with it. The package pins that OpenBLAS to
one thread (``repro.blas.pin_solver_blas``) through ``openblas_set_num_threads``; here
that call asks for N instead, to show whether a result hinges on the pin.
"""

import ctypes
import os

_THREADS = int(os.environ.get("REPRO_SOLVER_BLAS_THREADS", "1"))
_CDLL = ctypes.CDLL


class _SolverBlasOnThreads(_CDLL):
    def __getattr__(self, name):
        attribute = super().__getattr__(name)
        if name == "openblas_set_num_threads" and "casadi-tp-openblas" in str(self._name):
            return lambda _requested: attribute(_THREADS)
        return attribute


ctypes.CDLL = _SolverBlasOnThreads
