#!/usr/bin/env bash
# Builds the Python package in a fresh virtual environment and runs its tests (python/tests):
#   bash python/ci.sh
# It makes `$CAUER_VENV` (default: python/.venv-ci), installs `./python` (maturin builds the
# extension in release mode) with pytest and hypothesis, and runs pytest. The tests compare with
# the `cauer` command's JSON: they use `$CAUER_BIN`, else target/release or target/debug (built
# by `cargo test`), else build it.
set -euo pipefail
cd "$(dirname "$0")/.."

PYTHON="${PYTHON:-python3}"
VENV="${CAUER_VENV:-python/.venv-ci}"
if [ ! -x "$VENV/bin/python" ]; then
  "$PYTHON" -m venv "$VENV"
fi
VENV="$(cd "$VENV" && pwd)"
"$VENV/bin/python" -m pip install --quiet --upgrade pip
# `CAUER_PY_PROFILE=dev` builds the extension with the dev profile (`.ci/run` does: it reuses the
# dependencies `cargo test` compiled instead of building them again in release mode).
if [ -n "${CAUER_PY_PROFILE:-}" ]; then
  export MATURIN_PEP517_ARGS="--profile ${CAUER_PY_PROFILE}"
fi
# python-control (which brings scipy) so that the `to_control()` and scipy sparse tests and the
# python-control lines of docs/python.md run rather than skip; it is never a dependency of cauer.
"$VENV/bin/python" -m pip install --quiet ./python pytest hypothesis "dask[distributed]" \
  nbclient nbformat ipykernel sympy control
# Run from outside the source tree so that `import cauer` is the installed package.
cd python/tests
"$VENV/bin/python" -m pytest -q -p no:cacheprovider .
