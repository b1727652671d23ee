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
# Each library's detail/ headers are its own, and the test problems are the tests': neither is
# installed, and no installed header includes a header that is not.
fail() { echo "package: $*" >&2; exit 1; }
detail="$(find "$work/prefix/include" -path '*/detail/*')"
[ -z "$detail" ] || fail "detail headers installed: $detail"
[ ! -e "$work/prefix/include/ssmc/problem/test_problems.hpp" ] || fail "the test problems are installed"
includes_detail="$(grep -rl '#include "ssmc/.*detail/' "$work/prefix/include" || true)"
[ -z "$includes_detail" ] || fail "installed headers include detail headers: $includes_detail"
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
