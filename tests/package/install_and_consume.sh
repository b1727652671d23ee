#!/usr/bin/env bash
# install_and_consume.sh CMAKE BUILD_DIR CONSUMER_DIR WORK_DIR CXX [PYTHON PYTHON_INSTALL_DIR]
# Installs the build into WORK_DIR/prefix, builds CONSUMER_DIR against it and runs the program;
# with PYTHON, also imports the installed Python module from PREFIX/PYTHON_INSTALL_DIR.
set -euo pipefail
cmake=$1 build=$2 consumer=$3 work=$4 cxx=$5 python=${6:-} python_dir=${7:-}
rm -rf "$work"
mkdir -p "$work"
"$cmake" --install "$build" --prefix "$work/prefix" >"$work/install.log"
test -f "$work/prefix/lib/cmake/ssmc/ssmcConfig.cmake"
test -f "$work/prefix/lib/cmake/ssmc/ssmcConfigVersion.cmake"
test -x "$work/prefix/bin/ssmc"
test -f "$work/prefix/include/ssmc/env/ssmc_env.hpp"
"$cmake" -S "$consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Release >"$work/configure.log"
"$cmake" --build "$work/build" -j1 >"$work/build.log"
"$work/build/consumer"
# The installed program runs on its own.
"$work/prefix/bin/ssmc" scenario defaults >/dev/null
if [ -n "$python" ]; then
  PYTHONPATH="$work/prefix/$python_dir" "$python" -c \
    'import ssmc; obs, _ = ssmc.Env().reset(seed=7); assert obs.shape == (34,), obs.shape' \
    </dev/null
fi
echo "package: installed, consumer built and ran${python:+, installed module imported}"
