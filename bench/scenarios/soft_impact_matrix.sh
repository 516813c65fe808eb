#!/usr/bin/env bash
# The soft-muscle impact matrix (issue 13): the 12 Euro NCAP TB024 cases (FCR, MPV, RDS, SUV at 30, 40 and
# 50 km/h) and the family car at 60 km/h, each with the soft leg-muscle volumes on bullet. Prints, per case, the
# termination, the smallest volume ratio J (when and where), the energy balance error, the deepest node-bone
# penetration, the nodes that passed a bone and the wall time, and checks the issue's targets: normal termination,
# J_min > 0.1, energy error <= 5 %, no node through a bone.
#
#   bash bench/scenarios/soft_impact_matrix.sh [BUILD_DIR] [-m EPL/CELLS] [-j JOBS] [-o OUT_DIR] [-- extra pedimpact args]
#   e.g. bash bench/scenarios/soft_impact_matrix.sh /work/build -m 12/3 -j 2  (default -m 8/2: the impact mesh of
#   the TB024 scenario files)
#
# Exit code 0 when every case meets the targets, 1 otherwise. A benchmark, not a test: the matrix takes about 1.5 min
# at 8/2 and 4 min at the library's 12/3 mesh with -j 2 on this 2-core machine; CI runs the 8/2 matrix as a test
# (tests/scenarios/soft_impact_matrix_test.cpp).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
[[ $# -gt 0 && $1 != -* ]] && shift
mesh=8/2
jobs=2
out=$(mktemp -d /tmp/soft-matrix.XXXXXX)
extra=()
while [[ $# -gt 0 ]]; do
  case $1 in
    -m) mesh=$2; shift 2 ;;
    -j) jobs=$2; shift 2 ;;
    -o) out=$2; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "unknown argument: $1" >&2; exit 2 ;;
  esac
done
exe=$build/apps/pedimpact
[[ -x $exe ]] || { echo "no pedimpact at $exe (build first)" >&2; exit 2; }
epl=${mesh%/*}
cells=${mesh#*/}
mkdir -p "$out"

cases=()
for v in fcr mpv rds suv; do for s in 30 40 50; do cases+=("$v-${s}kmh:$v-${s}kmh.yaml:"); done; done
cases+=("fcr-60kmh:fcr-50kmh.yaml:vehicle.speed_kmh=60")

run_case() {
  local name=${1%%:*} rest=${1#*:}
  local file=${rest%%:*} set=${rest#*:}
  local args=(run "$root/scenarios/tb024/$file" --no-report -o "$out/$name"
              --set body.soft_muscles=true --set body.muscle_mesh.elements_per_length="$epl"
              --set body.muscle_mesh.cross_section_cells="$cells" --set output.sample_rate_hz=1000)
  [[ -n $set ]] && args+=(--set "$set")
  "$exe" "${args[@]}" "${extra[@]}" > "$out/$name.log" 2>&1 || true
}
export -f run_case
export root out epl cells exe
export extra_joined="${extra[*]:-}"

start=$(date +%s)
printf '%s\n' "${cases[@]}" | xargs -P "$jobs" -I{} bash -c 'extra=($extra_joined); run_case "$@"' _ {}
wall=$(( $(date +%s) - start ))

python3 - "$out" "$mesh" "$wall" "${cases[@]}" <<'EOF'
import json, sys
out, mesh, wall = sys.argv[1], sys.argv[2], sys.argv[3]
names = [c.split(':')[0] for c in sys.argv[4:]]
print(f"soft-muscle impact matrix, mesh {mesh} (elements per length / cross-section cells), results in {out}")
print(f"{'case':<11} {'termination':<18} {'J_min':>7} {'at [ms]':>8} {'muscle':<26} {'energy':>7} {'pen [mm]':>8} "
      f"{'passed':>6} {'wall [s]':>8}  target")
bad = 0
for n in names:
    try:
        s = json.load(open(f"{out}/{n}/summary.json"))
    except (OSError, ValueError):
        print(f"{n:<11} no summary.json (see {out}/{n}.log)"); bad += 1; continue
    j = s.get('soft_min_volume_ratio')
    jt = s.get('soft_min_volume_ratio_t_s')
    e = s.get('energy_error_max')
    pen = s.get('soft_bone_penetration_max_m')
    passed = s.get('soft_nodes_passed_bone', 0)
    ok = (s['status'] == 'normal termination' and j is not None and j > 0.1 and e is not None and e <= 0.05
          and passed == 0)
    bad += 0 if ok else 1
    print(f"{n:<11} {s['status']:<18} {j if j is not None else float('nan'):7.3f} "
          f"{1e3 * jt if jt is not None else float('nan'):8.1f} {s.get('soft_min_volume_ratio_muscle', ''):<26} "
          f"{100 * e if e is not None else float('nan'):6.2f}% {1e3 * pen if pen is not None else float('nan'):8.1f} "
          f"{passed:6d} {s.get('wall_time_s', float('nan')):8.1f}  "
          f"{'ok' if ok else 'MISSED'}")
print(f"target: normal termination, J_min > 0.1, energy error <= 5 %, no node through a bone: {len(names) - bad} of "
      f"{len(names)} cases meet it; "
      f"matrix wall time {wall} s")
sys.exit(1 if bad else 0)
EOF
