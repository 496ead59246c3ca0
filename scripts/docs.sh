#!/usr/bin/env bash
# Install what is needed, then build the documentation site (Sphinx, warnings are errors) into
# build-docs/html (or $TURBOFLUTTER_BUILD_DIR/html). The API reference is read from the installed
# package. Usage: bash scripts/docs.sh   (SKIP_INSTALL=1: use the turboflutter already importable)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT="$(pwd)"
# shellcheck source=scripts/_setup.sh
source scripts/_setup.sh

BUILD="${TURBOFLUTTER_BUILD_DIR:-build-docs}"
case "${BUILD}" in /*) ;; *) BUILD="${ROOT}/${BUILD}" ;; esac

if [ -z "${SKIP_INSTALL:-}" ]; then
    tf_system_deps
    tf_python_env "${BUILD}/venv"
    tf_pip_install "${BUILD}/pip"
fi
PY="${PY:-python3}"
tf_log "sphinx-build -W docs ${BUILD}/html"
# Run outside the source tree so that the installed package is documented, not python/.
mkdir -p "${BUILD}"
(cd "${BUILD}" && "${PY}" -m sphinx -W --keep-going -q -b html "${ROOT}/docs" "${BUILD}/html")
tf_log "documentation written to ${BUILD}/html/index.html"
