#!/usr/bin/env bash
# Install what is needed, then run the demo: SC1 cascade coefficients against the inter-blade phase
# angle, printed and plotted to build-demo/sc1_coefficients.png.
# Usage: bash scripts/demo.sh            (build trees under build-demo/, or $TURBOFLUTTER_BUILD_DIR)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT="$(pwd)"
# shellcheck source=scripts/_setup.sh
source scripts/_setup.sh

BUILD="${TURBOFLUTTER_BUILD_DIR:-build-demo}"
case "${BUILD}" in /*) ;; *) BUILD="${ROOT}/${BUILD}" ;; esac

tf_system_deps
tf_python_env "${BUILD}/venv"
tf_pip_install "${BUILD}/pip"

tf_log "examples/python/01_sc1_coefficients.py"
MPLBACKEND=Agg "${PY}" examples/python/01_sc1_coefficients.py "${BUILD}"
