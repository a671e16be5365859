"""Shared fixtures: the repository root and the `cauer` command, whose `--json` documents the
Python results must equal."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _binary():
    env = os.environ.get("CAUER_BIN")
    if env:
        return env
    for profile in ("release", "debug"):
        p = ROOT / "target" / profile / "cauer"
        if p.exists():
            return str(p)
    # Built once if missing (a no-op after `cargo test`, which builds it).
    subprocess.run(["cargo", "build", "--quiet", "--bin", "cauer"], cwd=ROOT, check=True)
    return str(ROOT / "target" / "debug" / "cauer")


@pytest.fixture(scope="session")
def cli():
    """Runs `cauer ARGS... --json` from the repository root and returns the parsed document
    (and the exit status)."""
    exe = _binary()

    def run(*args, status=False):
        r = subprocess.run([exe, *args, "--json"], cwd=ROOT, capture_output=True, text=True)
        if r.returncode not in (0, 1):
            raise AssertionError(f"cauer {' '.join(args)} failed ({r.returncode}): {r.stderr}")
        doc = json.loads(r.stdout)
        return (doc, r.returncode) if status else doc

    return run


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture
def in_root(monkeypatch):
    """Runs the test from the repository root (model paths as the CLI is given them)."""
    monkeypatch.chdir(ROOT)
    return ROOT
