# Sourced by scripts/demo.sh and scripts/test.sh: install what turboflutter needs on a Debian machine.
#   tf_system_deps   Debian packages (apt-get, only when some are missing)
#   tf_python_env D  a virtual environment in D (with access to the system site-packages) holding the
#                    build and run dependencies from PyPI; puts D/bin first on PATH
# Environment: PYTHON (interpreter to use, default python3), JOBS (parallel build jobs, default 2).

TF_APT_PACKAGES="g++ make libeigen3-dev libsuitesparse-dev liblapack-dev catch2 pybind11-dev"
TF_PIP_PACKAGES="scikit-build-core>=0.10 pybind11>=2.12 numpy>=1.22 matplotlib>=3.5 pytest>=7 cmake>=3.18 ninja
    xarray>=2023.1 h5netcdf>=1.1 h5py>=3 tqdm>=4.60 jsonschema>=4.17 tomli>=1.1;python_version<'3.11'
    dask[distributed]>=2023.1 sphinx>=7 numpydoc>=1.6 myst-parser>=2"
JOBS="${JOBS:-2}"

tf_log() { printf '\n==> %s\n' "$*"; }

tf_system_deps() {
    local missing=() p
    for p in ${TF_APT_PACKAGES}; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    if ! command -v python3 >/dev/null 2>&1 && [ -z "${PYTHON:-}" ]; then
        missing+=(python3 python3-dev python3-venv)
    fi
    if [ ${#missing[@]} -eq 0 ]; then
        tf_log "Debian packages present: ${TF_APT_PACKAGES}"
        return 0
    fi
    tf_log "installing Debian packages: ${missing[*]}"
    if [ "$(id -u)" -ne 0 ]; then
        echo "error: not root; install them first: apt-get install -y ${missing[*]}" >&2
        return 1
    fi
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q
    apt-get install -y -q --no-install-recommends "${missing[@]}"
}

tf_python_env() {
    local venv="$1" py="${PYTHON:-python3}"
    if [ ! -x "${venv}/bin/python" ]; then
        tf_log "creating virtual environment ${venv} (from $(command -v "${py}"))"
        if ! "${py}" -m venv --system-site-packages "${venv}"; then
            rm -rf "${venv}"
            if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null 2>&1; then
                DEBIAN_FRONTEND=noninteractive apt-get install -y -q python3-venv python3-dev
            fi
            "${py}" -m venv --system-site-packages "${venv}"
        fi
    fi
    export PATH="${venv}/bin:${PATH}"
    export VIRTUAL_ENV="${venv}"
    PY="${venv}/bin/python"
    tf_log "Python packages (PyPI): ${TF_PIP_PACKAGES}"
    # shellcheck disable=SC2086
    "${PY}" -m pip install -q --disable-pip-version-check ${TF_PIP_PACKAGES}
}

# pip install the package from the source tree into the active environment (no build isolation:
# the build dependencies come from tf_python_env; build tree kept in $1 for fast re-runs).
tf_pip_install() {
    local build_dir="$1"
    tf_log "pip install . (scikit-build-core; build tree ${build_dir})"
    CMAKE_BUILD_PARALLEL_LEVEL="${JOBS}" "${PY}" -m pip install --disable-pip-version-check \
        --no-build-isolation --no-deps -C "build-dir=${build_dir}" .
}
