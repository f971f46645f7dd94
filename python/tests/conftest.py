"""Shared fixtures: the workspace's root, the command line to compare with, and the library
problems. The tests run from any folder; paths are given relative to the workspace's root
(the working folder is changed to it) so that errors name files as the command line does."""

from __future__ import annotations

import functools
import json
import os
import pathlib
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
PROBLEMS = sorted((ROOT / "problems").glob("*.toml"))


def cli() -> str:
    """The `mdof` binary: $MDOF_BIN, or the workspace's target/release or target/debug."""
    named = os.environ.get("MDOF_BIN")
    candidates = [named] if named else [str(ROOT / "target" / p / "mdof") for p in ("release", "debug")]
    for c in candidates:
        if c and (os.access(c, os.X_OK) or shutil.which(c)):
            return c
    raise RuntimeError(
        f"no mdof binary to compare with (tried {candidates}): build it with `cargo build` "
        "or name it in MDOF_BIN"
    )


def run(*args: str) -> subprocess.CompletedProcess:
    """The command line run in the workspace's root."""
    return subprocess.run([cli(), *args], cwd=ROOT, capture_output=True, text=True)


@functools.lru_cache(maxsize=None)
def solved_by_cli(rel: str) -> str:
    """`mdof solve --format json` of a problem (its path relative to the root)."""
    out = run("solve", rel, "--format", "json")
    assert out.returncode == 0, out.stderr
    return out.stdout


@pytest.fixture(autouse=True)
def _at_root(monkeypatch):
    monkeypatch.chdir(ROOT)


def rel(path: pathlib.Path) -> str:
    return str(path.relative_to(ROOT))


def json_of(text: str):
    return json.loads(text)
