#!/usr/bin/env bash
# Installs the Debian packages gyrobench builds with, if any is missing.  Nothing is
# downloaded at build time; everything comes from Debian's archive through apt-get.
set -euo pipefail
packages=(cmake make g++ git libeigen3-dev libboost-dev nlohmann-json3-dev libfmt-dev libcli11-dev libtomlplusplus-dev libgtest-dev libbenchmark-dev gnuplot-nox libgeographiclib-dev libpugixml-dev)
# SUNDIALS CVODE, the peer solver (cvode_adams, cvode_bdf).  Debian's libsundials-dev pulls in
# MPI, PETSc and hypre (~135 packages, 70 MB, ~320 MB on disk); GYRO_WITH_CVODE=OFF skips it and
# builds without those two solvers.
[ "${GYRO_WITH_CVODE:-AUTO}" = OFF ] || packages+=(libsundials-dev)
# Open MPI, for sweeps over ranks (mpirun -np N gyrobench sweep ...); GYRO_WITH_MPI=OFF skips it.
[ "${GYRO_WITH_MPI:-AUTO}" = OFF ] || packages+=(libopenmpi-dev openmpi-bin)
# The Python module and its tests (python/; GYRO_WITH_PYTHON=OFF skips them): pybind11 on Debian's
# Python 3, NumPy, pytest, and SciPy, whose solve_ivp methods the report scores beside gyrobench's;
# venv and build for the wheel (python.wheel: built, installed into a virtual environment, tested).
[ "${GYRO_WITH_PYTHON:-AUTO}" = OFF ] || packages+=(python3-dev pybind11-dev python3-numpy python3-pytest python3-scipy python3-venv python3-build)
# A clang build (CXX=clang++) needs clang; the fuzz targets also libFuzzer (libclang-rt-14-dev).
case "${CXX:-}" in clang++*) packages+=(clang) ;; esac
# Space-separated extra Debian packages a caller needs (scripts/run-fuzz.sh).
read -r -a extra <<<"${GYRO_EXTRA_PACKAGES:-}"
packages+=("${extra[@]}")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "gyrobench: installing missing Debian packages: ${missing[*]}" >&2
if [ "$(id -u)" != 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO=sudo; else
    echo "gyrobench: missing packages (${missing[*]}); run as root or: apt-get install ${missing[*]}" >&2
    exit 1
  fi
else
  SUDO=
fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
