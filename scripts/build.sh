#!/usr/bin/env bash
# Configures and builds gyrobench.  BUILD_DIR (default build) and extra CMake arguments after
# the script name, e.g.  scripts/build.sh -DGYRO_SANITIZE=ON.  GYRO_WITH_CVODE=OFF builds without
# SUNDIALS (and install-deps.sh then does not install it); GYRO_WITH_MPI=OFF the same for Open MPI,
# GYRO_WITH_PYTHON=OFF for the Python module.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build_dir=${BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DGYRO_WITH_CVODE="${GYRO_WITH_CVODE:-AUTO}" \
  -DGYRO_WITH_MPI="${GYRO_WITH_MPI:-AUTO}" -DGYRO_WITH_PYTHON="${GYRO_WITH_PYTHON:-AUTO}" "$@" >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
