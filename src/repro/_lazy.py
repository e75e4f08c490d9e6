"""Package names that import their submodule on first use (PEP 562).

An area package re-exports its main functions (``from repro.coulomb import
reconfigure``). Imported eagerly, those re-exports made every module of the
area pull in the others' dependencies: a figure job imported numba, CasADi or
satkit before drawing a line. With :func:`lazy_exports` the package imports a
submodule only when one of its names is first asked for.
"""

from __future__ import annotations

import importlib


def lazy_exports(package: str, exports: dict[str, list[str]]):
    """Module-level ``__getattr__`` and ``__dir__`` for ``package``'s re-exported names.

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    exports : dict of str to list of str
        Submodule (relative name) -> the names it provides.

    Returns
    -------
    tuple of callable
        ``(__getattr__, __dir__)``, to assign at the package's top level.

    Raises
    ------
    ValueError
        If one name is exported by two submodules.
    """
    owner = {}
    for module, names in exports.items():
        for name in names:
            if name in owner:
                raise ValueError(f"{name!r} is exported by both {owner[name]!r} and {module!r}")
            owner[name] = module

    def __getattr__(name):
        if name not in owner:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(f"{package}.{owner[name]}"), name)
        globals_of_package = importlib.import_module(package).__dict__
        globals_of_package[name] = value  # later lookups skip __getattr__
        return value

    def __dir__():
        return sorted(set(importlib.import_module(package).__dict__) | set(owner))

    return __getattr__, __dir__
