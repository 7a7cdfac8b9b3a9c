"""Shared fixtures of the Python tests: the mog CLI beside the module, and comparisons of
results with the CLI's JSON."""

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import mog

SOURCE_DIR = Path(os.environ.get("MOG_SOURCE_DIR", Path(__file__).resolve().parents[2]))
SCENES = SOURCE_DIR / "data" / "scenes"

# fields that measure time, or are computed from a measured time: they differ between any
# two runs (the library's list, io/timing_json.hpp).
TIMING_FIELDS = frozenset(mog.timing_keys())


@pytest.fixture(scope="session")
def cli():
    """Runs the mog CLI of the same build: cli(*args) -> (exit code, stdout, stderr)."""
    path = os.environ.get("MOG_CLI")
    if not path or not Path(path).is_file():
        pytest.fail("MOG_CLI must name the mog executable of the build (ctest sets it)")

    def run(*args):
        r = subprocess.run([path, *map(str, args)], capture_output=True, text=True, timeout=300)
        return r.returncode, r.stdout, r.stderr

    return run


@pytest.fixture(scope="session")
def cli_json(cli):
    """The JSON a successful CLI call prints."""

    def run(*args):
        code, out, err = cli(*args)
        assert code == 0, err
        return json.loads(out)

    return run


@pytest.fixture(scope="session")
def scene():
    return mog.Scene.default()


def plain(value):
    """A result attribute as the JSON value it stands for: tuples as lists, results as
    their to_dict(), numpy arrays as lists."""
    if hasattr(value, "to_dict"):
        return value.to_dict()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items()}
    return value


def assert_fields_match(result, d):
    """Every field of the dict `d` (the CLI's JSON) is an attribute of `result` with that
    value; nested results are checked the same way."""
    for key, expected in d.items():
        assert hasattr(result, key), f"{type(result).__name__} lacks the field {key!r}"
        value = getattr(result, key)
        assert plain(value) == expected, f"{type(result).__name__}.{key}"
        if hasattr(value, "to_dict"):
            assert_fields_match(value, expected)
        elif isinstance(value, list) and value and hasattr(value[0], "to_dict"):
            for v, e in zip(value, expected):
                assert_fields_match(v, e)


def without_timing(value, fields=TIMING_FIELDS):
    """A JSON value with the timing fields dropped, at any depth."""
    if isinstance(value, dict):
        return {k: without_timing(v, fields) for k, v in value.items() if k not in fields}
    if isinstance(value, list):
        return [without_timing(v, fields) for v in value]
    return value
