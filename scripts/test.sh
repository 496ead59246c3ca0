#!/usr/bin/env bash
# Install what is needed, then run every test:
#   1. C++: configure + build (tests, examples, benchmarks), ctest (Catch2 tests, examples, the
#      install/find_package consumer test);
#   2. Python: pip install . into a virtual environment, pytest tests/python (with the docstring
#      examples as doctests);
#   3. the documentation site (scripts/docs.sh: Sphinx with warnings as errors).
# Usage: bash scripts/test.sh            (build trees under build-test/, or $TURBOFLUTTER_BUILD_DIR)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT="$(pwd)"
# shellcheck source=scripts/_setup.sh
source scripts/_setup.sh

BUILD="${TURBOFLUTTER_BUILD_DIR:-build-test}"
case "${BUILD}" in /*) ;; *) BUILD="${ROOT}/${BUILD}" ;; esac

tf_system_deps
tf_python_env "${BUILD}/venv"

status=0
tf_log "C++ build (${BUILD}/cmake)"
cmake -S . -B "${BUILD}/cmake" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DTURBOFLUTTER_BUILD_TESTS=ON -DTURBOFLUTTER_BUILD_EXAMPLES=ON -DTURBOFLUTTER_BUILD_BENCHMARKS=ON \
    -DTURBOFLUTTER_BUILD_PYTHON=OFF
# A build failure fails the run, but whatever did build is still tested below.
cmake --build "${BUILD}/cmake" -j "${JOBS}" -- -k 0 || { status=1; tf_log "C++ BUILD FAILED"; }

tf_log "ctest (Catch2 tests, C++ examples, cmake consumer)"
ctest --test-dir "${BUILD}/cmake" --output-on-failure || status=1

if tf_pip_install "${BUILD}/pip"; then
    tf_log "pytest tests/python (installed package)"
    rc=0
    MPLBACKEND=Agg "${PY}" -m pytest tests/python -p no:cacheprovider || rc=$?
    if [ "${rc}" -eq 5 ]; then
        echo "error: pytest collected no tests" >&2
    fi
    [ "${rc}" -eq 0 ] || status=1
    tf_log "documentation (Sphinx, warnings as errors)"
    SKIP_INSTALL=1 PY="${PY}" TURBOFLUTTER_BUILD_DIR="${BUILD}/docs" bash scripts/docs.sh || {
        status=1; tf_log "DOCUMENTATION BUILD FAILED"; }
else
    status=1
    tf_log "pip install FAILED: Python tests not run"
fi

if [ "${status}" -eq 0 ]; then tf_log "all tests passed"; else tf_log "FAILED (see above)"; fi
exit "${status}"
