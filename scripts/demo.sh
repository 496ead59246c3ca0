#!/usr/bin/env bash
# Install what is needed, then run the demo: p-k flutter analysis of the 24-blade compressor rotor of
# Table 6.1 from its case file through the turboflutter command (results.nc, summary.csv,
# flutter_summary.txt, damping_vs_ibpa.png and root_locus.png in build-demo/compressor_rotor/), then
# the Python example with Table 6.2 overlaid (build-demo/rotor_damping_vs_ibpa.png,
# build-demo/rotor_root_locus.png).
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

tf_log "turboflutter run examples/cases/compressor_rotor.toml"
MPLBACKEND=Agg "${PY}" -m turboflutter run examples/cases/compressor_rotor.toml -o "${BUILD}/compressor_rotor" --threads 2

tf_log "examples/python/06_compressor_rotor_flutter.py"
MPLBACKEND=Agg "${PY}" examples/python/06_compressor_rotor_flutter.py "${BUILD}"
