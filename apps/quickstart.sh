#!/usr/bin/env bash
# pedimpact quick start: installs the Debian packages that are missing, builds (Release) and then
#   bash apps/quickstart.sh run    runs the main job on its default and prints where the results are
#   bash apps/quickstart.sh test   runs the whole test suite (ctest)
# Needs root or sudo for apt-get, and nothing else: every dependency is a Debian 12 package.
# Environment: PED_BUILD_DIR (default build/), PED_JOBS (default: all cores).
set -euo pipefail

mode=${1:-run}
case "$mode" in run|test|build) ;; *) echo "usage: bash apps/quickstart.sh run|test|build" >&2; exit 2 ;; esac

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PED_BUILD_DIR:-$root/build}
jobs=${PED_JOBS:-$(nproc)}

# ---- Debian packages (one list, the single source of truth for the set-up) ----
packages=(
  g++ make cmake pkg-config
  libbullet-dev libode-dev libeigen3-dev libsundials-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev libspdlog-dev libpugixml-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libjs-chart.js chromium python3-meshio
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  echo "quickstart: installing Debian packages: ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
fi

# ---- configure and build (Release) ----
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$jobs"

case "$mode" in
  run)
    # The default impact scenario: the paper's case, FCR at 20 km/h against the passive AM50 pedestrian with the
    # soft leg-muscle volumes (about 20 s).
    out="$root/results/paper-fcr-20kmh"
    "$build/apps/pedimpact" run "$root/scenarios/paper-fcr-20kmh.yaml" -o "$out"
    echo "quickstart: results are in $out (open $out/report.html)"
    ;;
  test)
    cd "$build"
    ctest --output-on-failure -j "$jobs"
    ;;
  build) ;;
esac
