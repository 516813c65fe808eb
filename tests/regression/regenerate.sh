#!/usr/bin/env bash
# Regenerates the regression tier's references (tests/regression/references/*.json) on purpose: builds and runs
# scenarios_regression_test of BUILD_DIR with PED_REGENERATE_REFERENCES=1, which writes every reference file,
# prints each quantity that changed beyond its tolerance (tolerances.yaml) and marks each case skipped
# ("references regenerated: review the diff before committing"). Then shows what changed in git.
#
#   bash tests/regression/regenerate.sh BUILD_DIR [GTEST_FILTER]
#
# GTEST_FILTER (optional) regenerates only some cases, e.g. 'Scenarios/*paper*' or 'Rigs/*'. PED_JOBS sets the
# build's parallelism (default 1). The references are written into the source tree BUILD_DIR was configured from
# (PED_SOURCE_DIR compiled into the test); this script refuses a build of another checkout. Run it after a
# deliberate model change, review `git diff tests/regression/references`, and commit the references with the
# change that moved them. The plain test (ctest -L regression) never writes them.
set -euo pipefail

if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: $0 BUILD_DIR [GTEST_FILTER]" >&2
  exit 2
fi
build=$1
filter=${2:-*}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

[ -f "$build/CMakeCache.txt" ] || { echo "regenerate.sh: $build is not a configured build folder" >&2; exit 2; }
src=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build/CMakeCache.txt")
if [ "$(cd "$src" && pwd -P)" != "$(cd "$root" && pwd -P)" ]; then
  echo "regenerate.sh: $build was configured from $src, not from $root (the references go to the build's source tree)" >&2
  exit 2
fi

cmake --build "$build" --target scenarios_regression_test -j "${PED_JOBS:-1}"
bin=$build/tests/regression/scenarios_regression_test
[ -x "$bin" ] || { echo "regenerate.sh: $bin was not built" >&2; exit 2; }

log=$(mktemp)
trap 'rm -f "$log"' EXIT
set +e
PED_REGENERATE_REFERENCES=1 "$bin" --gtest_filter="$filter" 2>&1 | tee "$log" |
  grep --line-buffered -E '^\[regenerate\]|^\[ +(SKIPPED|FAILED) +\] .*\([0-9]+ ms\)|Failure|error termination'
rc=${PIPESTATUS[0]}
set -e

echo
changed=$(grep -c '^\[regenerate\] changed beyond its tolerance' "$log" || true)
new=$(grep -c '^\[regenerate\] .*: new reference file' "$log" || true)
echo "regenerate.sh: $changed quantit$([ "$changed" = 1 ] && echo y || echo ies) changed beyond tolerance, $new new reference file(s)"
if command -v git > /dev/null && git -C "$root" rev-parse > /dev/null 2>&1; then
  git -C "$root" status --short -- tests/regression/references
  git -C "$root" diff --stat -- tests/regression/references | tail -1
fi
echo "references regenerated: review the diff (git diff tests/regression/references) before committing"
exit "$rc"
