#!/usr/bin/env bash
# The project's test command (README): `bash scripts/test.sh [extra cargo test arguments]`.
#
# Makes sure Mitsuba 3 is available for the agreement tests (tests/mitsuba.rs) in a virtual
# environment `.venv` at the repository root, and Blender 5 as a Python module for the add-on's
# tests in `.venv-bpy`, then runs the whole test suite. The first run
# installs the pinned Mitsuba from PyPI; later runs only check the installed version.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

# ensure_venv VENV CHECK WHAT PACKAGE...: makes sure `VENV/bin/python` passes the check function
# CHECK, else creates VENV if needed and pip-installs the packages into it. WHAT names them in
# messages.
ensure_venv() {
    local venv=$1 check=$2 what=$3
    shift 3
    "$check" && return 0
    echo "test.sh: installing $what into $venv" >&2
    if [ ! -x "$venv/bin/python" ]; then
        python3 -m venv "$venv" || {
            echo "test.sh: 'python3 -m venv' failed (Debian: apt-get install python3-venv)" >&2
            exit 1
        }
    fi
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check "$@" || {
        echo "test.sh: pip install $* failed ($("$venv/bin/python" --version 2>&1)); if $venv is stale, remove it and run again" >&2
        exit 1
    }
    "$check" || { echo "test.sh: $what still not importable from $venv" >&2; exit 1; }
}

MITSUBA_VERSION=3.9.1
VENV=.venv
PY="$VENV/bin/python"

have_mitsuba() {
    "$PY" - "$MITSUBA_VERSION" <<'PYEOF' 2>/dev/null
import sys
import mitsuba, numpy
sys.exit(0 if mitsuba.__version__ == sys.argv[1] else 1)
PYEOF
}

# The two venvs install in the background while cargo builds the tests (below): on a fresh
# machine the downloads and the build then overlap instead of adding up.
ensure_venv "$VENV" have_mitsuba "mitsuba==$MITSUBA_VERSION and numpy" "mitsuba==$MITSUBA_VERSION" numpy &
MITSUBA_JOB=$!

# Blender 5 as a Python module runs the add-on's headless tests (tests/blender_addon.rs) in a
# virtual environment of its own, `.venv-bpy`: bpy pins numpy below 2, which Mitsuba's venv has.
# About 1 GB on disk, installed once; bpy 5.0 wheels exist for CPython 3.11 only.
BPY_VERSION=5.0.1
BPY_VENV=.venv-bpy
BPY="$BPY_VENV/bin/python"

have_bpy() {
    "$BPY" - "$BPY_VERSION" <<'PYEOF' >/dev/null 2>&1
import sys
import bpy, numpy, OpenEXR
sys.exit(0 if bpy.app.version_string == sys.argv[1] else 1)
PYEOF
}

ensure_venv "$BPY_VENV" have_bpy "bpy==$BPY_VERSION (Blender as a Python module, ~820 MB; CPython 3.11) and OpenEXR" \
    "bpy==$BPY_VERSION" OpenEXR &
BPY_JOB=$!
SNELL_BPY_PYTHON="$PWD/$BPY"
export SNELL_BPY_PYTHON

# GNU parallel runs the farm recipe (scripts/farm-parallel.sh) in tests/farm.rs, which fails
# without it. Installed from the Debian archive when missing and we may (root or sudo).
if ! parallel --version 2>/dev/null | grep -q "GNU parallel"; then
    echo "test.sh: installing GNU parallel (apt-get install parallel)" >&2
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo -n"
    { $SUDO apt-get install -y -q parallel >/dev/null 2>&1 ||
        { $SUDO apt-get update -q >/dev/null 2>&1 && $SUDO apt-get install -y -q parallel >/dev/null 2>&1; }; } || {
        echo "test.sh: cannot install GNU parallel; install it (Debian: apt-get install parallel) and run again" >&2
        exit 1
    }
fi

# Slurm (slurmctld, slurmd, the clients) and munge run the Slurm recipe (scripts/farm-slurm.sh)
# on a local cluster (scripts/slurm-local.sh) in tests/slurm.rs, which fails without them.
if ! { command -v slurmctld && command -v slurmd && command -v sbatch && command -v munged; } >/dev/null 2>&1; then
    echo "test.sh: installing Slurm and munge (apt-get install slurmctld slurmd slurm-client munge)" >&2
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo -n"
    SLURM_PKGS="slurmctld slurmd slurm-client munge"
    { $SUDO apt-get install -y -q --no-install-recommends $SLURM_PKGS >/dev/null 2>&1 ||
        { $SUDO apt-get update -q >/dev/null 2>&1 && $SUDO apt-get install -y -q --no-install-recommends $SLURM_PKGS >/dev/null 2>&1; }; } || {
        echo "test.sh: cannot install Slurm; install it (Debian: apt-get install $SLURM_PKGS) and run again" >&2
        exit 1
    }
fi

# The Mitsuba tests find the interpreter here and fail (never skip) without it.
SNELL_MITSUBA_PYTHON="$PWD/$PY"
export SNELL_MITSUBA_PYTHON

# fast-test (Cargo.toml): optimised like release but without fat LTO. The agreement tests render
# real images with snell and compare them against
# Mitsuba at a few hundred samples per pixel; an optimised build keeps that to seconds.
cargo test --profile fast-test --no-run "$@"
# ensure_venv exits its background shell with 1 after saying what failed.
wait "$MITSUBA_JOB" || exit 1
wait "$BPY_JOB" || exit 1
cargo test --profile fast-test "$@"
