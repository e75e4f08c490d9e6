"""The registry of published numbers (``data/published.csv``).

Every number of the three works that the package reproduces is one row of the
registry, with its source (``thesis``, ``airbearing`` or ``coulomb``: :data:`PAPERS`), its
location (``Table 4.2``, ``Eq. 4.15``, ``§4.7``), the value and unit *as
printed*, a tolerance, the expected verdict (``expected``, one of
:data:`CATEGORIES`), a pointer into ``docs/`` (``see``: the section that
explains the reading behind the row) and a short note. Tests and the
scorecard read it through :func:`load_registry`; no other file types a
published number.

Computed values are SI throughout the package; :func:`to_registry_unit`
converts one to the unit the registry row prints, which is the only place a
kV, mN or µs appears.
"""

from __future__ import annotations

import math
import re
from importlib import resources
from pathlib import Path

import numpy as np
import pandas as pd

REGISTRY_COLUMNS = [
    "id",
    "source",
    "location",
    "quantity",
    "value",
    "unit",
    "rel_tol",
    "abs_tol",
    "bound",
    "expected",
    "see",
    "note",
]

#: A ``see`` pointer: a Markdown file under docs/ and an anchor in it.
SEE_PATTERN = r"docs/[a-z0-9_/-]+\.md#[a-z0-9-]+"

#: ``expected`` values, the verdict category of a row. ``reproduced``: the row passes. The others
#: are expected misses (strict xfails in the tests): ``errata``, the printed number is a slip in the
#: source (docs/errata.md gives the corrected form); ``missing-input``, the source omits a number the
#: computation needs; ``inconsistent``, the source contradicts itself and ours agrees with another
#: printed number; ``hardware``, measured data that a simulation cannot rerun; ``unreproduced``, it
#: should follow from the text and does not.
CATEGORIES = ("reproduced", "errata", "missing-input", "inconsistent", "hardware", "unreproduced")

#: Longest registry note (characters): the note says which reading produced the number and why the
#: tolerance is what it is; a longer explanation belongs in the ``see`` section of docs/.
NOTE_MAX_CHARS = 300

#: ``bound`` values: "" = the value is a number to match (two-sided band); "upper" / "lower" =
#: the text states a limit ("never exceeded 0.2 N", "over an order of magnitude"); "decade" = an
#: order-of-magnitude claim ("a few kV", "10s of kV"): ``value`` is the decade's lower edge, a power
#: of ten, and the computed value must lie in ``[value, 10 value)`` (docs/README.md#decade-rows).
BOUNDS = ("", "upper", "lower", "decade")

#: The three source documents by their registry key, as the scorecard titles them.
PAPERS = {
    "thesis": "Jia-Richards (2022), Exploration of Planetary Bodies with "
    "Electrospray Thrusters, Sc.D. thesis, MIT",
    "airbearing": "Moncton, Jia-Richards, Sternberg, Lo, Mohan, HiSPEED "
    "trajectory guidance and control air-bearing demonstration (AIAA)",
    "coulomb": "Inampudi & Schaub (2010), Optimal reconfigurations of "
    "two-craft Coulomb formation in circular orbits, AIAA 10-7953",
}

#: SI value of one printed unit. "1" is a pure number.
UNIT_SCALE = {
    "1": 1.0,
    "%": 1e-2,
    # potential
    "V": 1.0,
    "kV": 1e3,
    "MV": 1e6,
    "GV": 1e9,
    "V/m": 1.0,
    "kV/m": 1e3,
    "MV/s": 1e6,
    # force
    "N": 1.0,
    "mN": 1e-3,
    "µN": 1e-6,
    "uN": 1e-6,
    "N/m": 1.0,
    # charge, capacitance, current, power
    "C": 1.0,
    "µC": 1e-6,
    "uC": 1e-6,
    "nC": 1e-9,
    "F": 1.0,
    "pF": 1e-12,
    "A": 1.0,
    "µA": 1e-6,
    "uA": 1e-6,
    "nA": 1e-9,
    "pA": 1e-12,
    "W": 1.0,
    "mW": 1e-3,
    "MW": 1e6,
    # length, time, speed, acceleration
    "m": 1.0,
    "km": 1e3,
    "cm": 1e-2,
    "mm": 1e-3,
    "µm": 1e-6,
    "um": 1e-6,
    "s": 1.0,
    "ms": 1e-3,
    "µs": 1e-6,
    "us": 1e-6,
    "min": 60.0,
    "h": 3600.0,
    "day": 86400.0,  # the Coulomb paper's "days" (§V)
    "m/s": 1.0,
    "mm/s": 1e-3,
    "m/s^2": 1.0,
    "mm/s^2": 1e-3,
    "µm/s^2": 1e-6,
    "um/s^2": 1e-6,
    "ng0": 9.80665e-9,  # nano standard gravity: the thesis's "ng" (Ch. 2, 100 ng prior, 1.63 ng)
    "µg0": 9.80665e-6,  # micro standard gravity: the thesis's "µg" (Ch. 2, 2.55 µg)
    "g/km^3": 1e-12,  # kg/m^3, the thesis's unit of the mean atmospheric density (Fig. 2-7)
    "µg/km": 1e-12,  # kg/m, the thesis's unit of the combined drag coefficient kappa (Fig. 2-7)
    # mass and mass flow
    "kg": 1.0,
    "g": 1e-3,
    "mg": 1e-6,
    "kg/s": 1.0,
    "g/s": 1e-3,
    "N s": 1.0,  # impulse (air-bearing minimum impulse bit)
    "cm/s": 1e-2,
    "1/g": 1e3,  # count per gram (e.g. orbits per gram of propellant)
    # angle and rate
    "rad": 1.0,
    "deg": math.pi / 180.0,  # a heading or phase printed in degrees (Ch. 3 §3.6)
    "mrad/s": 1e-3,
    "rad/s": 1.0,
}


def data_dir() -> Path:
    """Folder holding the registry and the shipped data files.

    Inside a checkout this is the repository's ``data/`` (so an edit is seen
    at once); an installed wheel falls back to the copy it carries.

    Returns
    -------
    pathlib.Path
        The data folder.
    """
    checkout = Path(__file__).resolve().parents[2] / "data"
    if (checkout / "published.csv").is_file():
        return checkout
    return Path(str(resources.files("repro") / "_data"))


def registry_path() -> Path:
    """Path of ``published.csv``.

    Returns
    -------
    pathlib.Path
        ``data_dir() / "published.csv"``.
    """
    return data_dir() / "published.csv"


def load_registry(path: str | Path | None = None) -> pd.DataFrame:
    """Read and check the registry of published numbers.

    Parameters
    ----------
    path : str or Path, optional
        A registry file; default :func:`registry_path`.

    Returns
    -------
    pandas.DataFrame
        Columns :data:`REGISTRY_COLUMNS` in that order; ``value``,
        ``rel_tol`` and ``abs_tol`` are floats (a blank tolerance reads as
        0), the rest strings; ``source`` is a key of :data:`PAPERS`,
        ``bound`` one of :data:`BOUNDS`,
        ``expected`` one of :data:`CATEGORIES`, ``see`` a ``docs/<file>.md#<anchor>``
        pointer.

    Raises
    ------
    ValueError
        If the columns differ from :data:`REGISTRY_COLUMNS`, an id repeats, a
        value or tolerance is not a number, a tolerance is negative, both
        tolerances are zero on a two-sided row, ``bound`` is not in
        :data:`BOUNDS`, a decade row's value is not a power of ten or it has
        a tolerance, a unit is not in :data:`UNIT_SCALE`, ``source`` is not a
        key of :data:`PAPERS`, an id or location is empty, ``expected`` is
        not in :data:`CATEGORIES`, ``see`` is not a ``docs/…md#anchor``
        pointer, or a note is empty or longer than :data:`NOTE_MAX_CHARS`.
    """
    path = Path(path) if path is not None else registry_path()
    table = pd.read_csv(path, dtype=str, keep_default_na=False, encoding="utf-8")
    if list(table.columns) != REGISTRY_COLUMNS:
        raise ValueError(
            f"{path}: columns must be exactly {REGISTRY_COLUMNS}, got {list(table.columns)}"
        )
    duplicated = table["id"][table["id"].duplicated()].tolist()
    if duplicated:
        raise ValueError(f"{path}: repeated id(s) {duplicated}")
    for column in ("value", "rel_tol", "abs_tol"):
        text = table[column].str.strip()
        if column != "value":
            text = text.replace("", "0")
        numbers = pd.to_numeric(text, errors="coerce")
        bad = table["id"][numbers.isna()].tolist()
        if bad:
            raise ValueError(f"{path}: column {column!r} is not a number for id(s) {bad}")
        table[column] = numbers.astype(float)
    negative = table["id"][(table["rel_tol"] < 0) | (table["abs_tol"] < 0)].tolist()
    if negative:
        raise ValueError(f"{path}: negative tolerance for id(s) {negative}")
    table["bound"] = table["bound"].str.strip()
    bad_bound = table["id"][~table["bound"].isin(BOUNDS)].tolist()
    if bad_bound:
        raise ValueError(f"{path}: bound must be one of {BOUNDS} (blank = two-sided), bad for id(s) {bad_bound}")
    decade = table["bound"] == "decade"
    exponent = np.log10(table["value"].where(table["value"] > 0, np.nan))
    off_decade = table["id"][decade & ~(np.abs(exponent - exponent.round()) < 1e-9)].tolist()
    if off_decade:
        raise ValueError(f"{path}: a decade row's value must be a positive power of ten, bad for id(s) {off_decade}")
    tolerated_decade = table["id"][decade & ((table["rel_tol"] != 0) | (table["abs_tol"] != 0))].tolist()
    if tolerated_decade:
        raise ValueError(f"{path}: a decade row takes no tolerance (rel_tol = abs_tol = 0), bad for id(s) {tolerated_decade}")
    # a stated limit may be exact ("<= 0.2 N"); a number to match needs a band
    untolerated = table["id"][(table["rel_tol"] == 0) & (table["abs_tol"] == 0) & (table["bound"] == "")].tolist()
    if untolerated:
        raise ValueError(f"{path}: rel_tol and abs_tol both zero for id(s) {untolerated}")
    unknown = sorted(set(table["unit"]) - set(UNIT_SCALE))
    if unknown:
        raise ValueError(f"{path}: unknown unit(s) {unknown}; add them to UNIT_SCALE")
    empty = table["id"][(table["id"] == "") | (table["location"] == "")]
    if len(empty):
        raise ValueError(f"{path}: rows with an empty id or location: {empty.tolist()}")
    bad_source = table["id"][~table["source"].isin(list(PAPERS))].tolist()
    if bad_source:
        raise ValueError(f"{path}: source must be one of {tuple(PAPERS)}, bad for id(s) {bad_source}")
    bad_category = table["id"][~table["expected"].isin(CATEGORIES)].tolist()
    if bad_category:
        raise ValueError(f"{path}: expected must be one of {CATEGORIES}, bad for id(s) {bad_category}")
    bad_see = table["id"][~table["see"].str.fullmatch(SEE_PATTERN)].tolist()
    if bad_see:
        raise ValueError(f"{path}: see must be a docs/<file>.md#<anchor> pointer, bad for id(s) {bad_see}")
    lengths = table["note"].str.len()
    bad_note = table["id"][(lengths == 0) | (lengths > NOTE_MAX_CHARS)].tolist()
    if bad_note:
        raise ValueError(f"{path}: notes must be 1-{NOTE_MAX_CHARS} characters, bad for id(s) {bad_note}")
    return table


def see_target(see: str) -> tuple[str, str]:
    """Split a ``see`` pointer into the docs file and the anchor.

    Parameters
    ----------
    see : str
        A ``docs/<file>.md#<anchor>`` pointer (the registry's ``see`` column).

    Returns
    -------
    tuple of str
        The file, relative to the repository root, and the anchor.

    Raises
    ------
    ValueError
        If ``see`` is not such a pointer.
    """
    if not re.fullmatch(SEE_PATTERN, see):
        raise ValueError(f"see must be a docs/<file>.md#<anchor> pointer, got {see!r}")
    file, anchor = see.split("#")
    return file, anchor


def to_registry_unit(value_si: float, unit: str) -> float:
    """Convert an SI value to the printed ``unit`` of a registry row.

    Parameters
    ----------
    value_si : float
        Value in SI units.
    unit : str
        A key of ``UNIT_SCALE`` (the printed unit).

    Returns
    -------
    float
        ``value_si`` expressed in ``unit``.

    Raises
    ------
    ValueError
        If ``unit`` is not a key of ``UNIT_SCALE``.
    """
    try:
        scale = UNIT_SCALE[unit]
    except KeyError:
        raise ValueError(f"unit must be one of {sorted(UNIT_SCALE)}, got {unit!r}") from None
    return value_si / scale


def published_si(registry: pd.DataFrame, row_id: str) -> float:
    """The published value of row ``row_id`` converted to SI.

    Parameters
    ----------
    registry : pandas.DataFrame
        The registry (``id``, ``value``, ``unit`` columns).
    row_id : str
        Registry id.

    Returns
    -------
    float
        The row's value times ``UNIT_SCALE[unit]`` (SI).

    Raises
    ------
    KeyError
        If no row has id ``row_id``.
    """
    rows = registry.loc[registry["id"] == row_id]
    if rows.empty:
        raise KeyError(f"no registry row with id {row_id!r}")
    row = rows.iloc[0]
    return float(row["value"]) * UNIT_SCALE[row["unit"]]


def within_tolerance(computed: float, published: float, rel_tol: float, abs_tol: float, bound: str = "") -> bool:
    """Whether a computed value reproduces a registry row (registry units).

    Two-sided (``bound=""``): ``|computed - published| <= tol``; ``"upper"``:
    ``computed <= published + tol``; ``"lower"``: ``computed >= published -
    tol``; with ``tol = abs_tol + rel_tol |published|``. ``"decade"``:
    ``floor(log10 computed) == log10 published``, i.e. ``published <= computed
    < 10 published`` (the tolerances are zero on such a row).

    Parameters
    ----------
    computed, published : float
        Computed and published values (the row's printed unit).
    rel_tol : float
        Relative tolerance (dimensionless).
    abs_tol : float
        Absolute tolerance (the row's printed unit).
    bound : {"", "upper", "lower", "decade"}, optional
        Kind of comparison.

    Returns
    -------
    bool
        True when the comparison holds; False for a non-finite ``computed``.

    Raises
    ------
    ValueError
        If ``bound`` is not one of ``BOUNDS``.
    """
    if bound not in BOUNDS:
        raise ValueError(f"bound must be one of {BOUNDS}, got {bound!r}")
    if not math.isfinite(computed):
        return False
    if bound == "decade":
        # Compared in log10 so that the decade's edges are exact powers of ten on any path.
        return computed > 0 and math.floor(math.log10(computed) + 1e-12) == round(math.log10(published))
    tol = abs_tol + rel_tol * abs(published)
    if bound == "upper":
        return computed <= published + tol
    if bound == "lower":
        return computed >= published - tol
    return abs(computed - published) <= tol
