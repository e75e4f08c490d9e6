"""Workflow configuration: loading, schema validation and the active profile.

``config/config.yaml`` holds the physical and numerical parameters (SI) and a
``profile`` switch; ``config/schema.yaml`` is its JSON schema, whose
descriptions give the units. The Snakefile validates with
``snakemake.utils.validate`` against the same schema; :func:`validate_config`
does it without Snakemake (tests, notebooks) and adds the checks a schema
cannot express (ordered ranges), so a bad value fails before any rule runs.
"""

from __future__ import annotations

import copy
from importlib import resources
from pathlib import Path

import jsonschema
import yaml


def _config_dir() -> Path:
    """The checkout's ``config/``, else the copy an installed wheel carries."""
    checkout = Path(__file__).resolve().parents[2] / "config"
    if (checkout / "config.yaml").is_file():
        return checkout
    return Path(str(resources.files("repro") / "_config"))


CONFIG_PATH = _config_dir() / "config.yaml"
SCHEMA_PATH = _config_dir() / "schema.yaml"

# libyaml's safe loader where PyYAML was built with it: the same documents, read ten times faster
# than the pure-Python parser (the schema and the config are read by every test that loads them)
_SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load_schema(path: str | Path = SCHEMA_PATH) -> dict:
    """Read the configuration JSON schema (YAML).

    Parameters
    ----------
    path : str or Path, optional
        Schema file; defaults to ``config/schema.yaml``.

    Returns
    -------
    dict
        The parsed JSON schema.
    """
    with open(path, encoding="utf-8") as handle:
        return yaml.load(handle, Loader=_SAFE_LOADER)


def _check_ranges(node, where: str) -> None:
    """Every ``*_range`` pair must be increasing."""
    if isinstance(node, dict):
        for key, value in node.items():
            path = f"{where}.{key}" if where else key
            if key.endswith("_range") and isinstance(value, list) and len(value) == 2:
                low, high = value
                if not low < high:
                    raise ValueError(f"config key {path}: range must be [low, high] with low < high, got {value}")
            _check_ranges(value, path)


def validate_config(config: dict, schema_path: str | Path = SCHEMA_PATH) -> dict:
    """Validate a configuration against the schema and the range rule.

    Parameters
    ----------
    config : dict
        The parsed configuration.
    schema_path : str or Path, optional
        JSON schema (YAML); default ``config/schema.yaml``.

    Returns
    -------
    dict
        ``config`` itself, for chaining.

    Raises
    ------
    ValueError
        Naming the offending key (dotted path) and what the schema expects.
    """
    validator = jsonschema.Draft202012Validator(load_schema(schema_path))
    errors = sorted(validator.iter_errors(config), key=lambda e: list(e.absolute_path))
    if errors:
        lines = []
        for error in errors:
            key = ".".join(str(p) for p in error.absolute_path) or "(top level)"
            lines.append(f"config key {key}: {error.message}")
        raise ValueError("invalid configuration:\n  " + "\n  ".join(lines))
    _check_ranges(config, "")
    return config


def load_config(path: str | Path = CONFIG_PATH, overrides: dict | None = None) -> dict:
    """Read, override and validate a configuration file.

    Parameters
    ----------
    path : str or Path, optional
        YAML configuration; default ``config/config.yaml``.
    overrides : dict, optional
        Top-level keys replacing the file's (as ``snakemake --config``).

    Returns
    -------
    dict
        The validated configuration.
    """
    with open(path, encoding="utf-8") as handle:
        config = yaml.load(handle, Loader=_SAFE_LOADER)
    if overrides:
        config = copy.deepcopy(config)
        config.update(overrides)
    return validate_config(config)


def run_sizes(config: dict, area: str) -> dict:
    """The sizes (grid points, ensemble members, nodes) of ``area`` in the active profile.

    Parameters
    ----------
    config : dict
        A validated configuration.
    area : str
        Subpackage name, e.g. ``"ch4_levitation"``.

    Returns
    -------
    dict
        The profile's size entries for ``area``, keyed as in
        ``config/schema.yaml``: counts, and for some areas a duration (s) or
        lists of swept values (SI).

    Raises
    ------
    ValueError
        If ``area`` has no entry in the active profile.
    """
    sizes = config["profiles"][config["profile"]]
    if area not in sizes:
        raise ValueError(f"area must be one of {sorted(sizes)}, got {area!r}")
    return sizes[area]
