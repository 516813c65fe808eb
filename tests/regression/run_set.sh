#!/usr/bin/env bash
# The regression run set for byte-identity checks of a refactor: runs one pedimpact binary over a fixed set of
# scenarios, each into its own folder, so that two sets can be compared with compare_runs.py.
#
#   bash tests/regression/run_set.sh PEDIMPACT_BINARY OUTDIR [REPO_ROOT]
#   python3 tests/regression/compare_runs.py BEFORE_OUTDIR AFTER_OUTDIR
#
# REPO_ROOT (default: the repository this script lives in) is where the scenario files are read; the runs are
# started from it with relative scenario paths, so summary.json's scenario_file is the same whichever checkout
# the binary comes from. (The data files come from the PED_DATA_DIR compiled into the binary.)
# OUTDIR must be new or empty. Every run has --no-report. Folders (one scenario per invocation):
#   OUTDIR/tb024-bullet/NAME  scenarios/tb024/NAME.yaml --set body.soft_muscles=false                   (~1 s each)
#   OUTDIR/tb024-ode/NAME     the same with --set simulation.backend=ode                                 (~1 s each)
#   OUTDIR/paper-soft         scenarios/paper-fcr-20kmh.yaml, defaults (soft leg muscles on bullet, 8/2 mesh) (~20 s)
#   OUTDIR/standing           scenarios/standing.yaml, defaults (soft muscles, 12/3 mesh) but SHORTENED:
#                             --set simulation.duration_s=0.5 (the file has 1.0 s)                    (~30-40 s)
#   OUTDIR/gait-start         scenarios/gait-start.yaml, defaults (soft muscles, 12/3 mesh) but SHORTENED:
#                             --set simulation.duration_s=0.3 (the file has 0.5 s)                    (~25-35 s)
# Why shortened: with their full durations standing and gait-start took 54.5 s and 46.9 s on an idle core but
# 75.3 s and 60.9 s with the other core busy (94625e5); the shorter runs go through the same code paths.
# The whole set takes about 1.5-2 min.
#
# Prints one line per run. Exit code 1 of pedimpact (error termination) is a result like any other: it is
# recorded and the set carries on. The exit codes go to OUTDIR/exit_codes.tsv (compared by compare_runs.py),
# the wall times to OUTDIR/timings.tsv, each run's console output to OUTDIR/console/LABEL.txt.
# This script exits 1 at the end if any run exited with 2 (bad input) or anything other than 0 or 1 (a crash).
set -euo pipefail

if [ $# -lt 2 ] || [ $# -gt 3 ]; then
  echo "usage: $0 PEDIMPACT_BINARY OUTDIR [REPO_ROOT]" >&2
  exit 2
fi
bin=$1
outdir=$2
root=${3:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}

[ -x "$bin" ] || { echo "run_set.sh: $bin is not an executable" >&2; exit 2; }
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
[ -d "$root/scenarios/tb024" ] || { echo "run_set.sh: $root has no scenarios/tb024" >&2; exit 2; }
root=$(cd "$root" && pwd)
if [ -e "$outdir" ] && [ -n "$(ls -A "$outdir")" ]; then
  echo "run_set.sh: $outdir exists and is not empty (use a new folder)" >&2
  exit 2
fi
mkdir -p "$outdir/console"
outdir=$(cd "$outdir" && pwd)

cd "$root"
printf 'label\texit_code\n' > "$outdir/exit_codes.tsv"
printf 'label\twall_s\n' > "$outdir/timings.tsv"
bad=0
total0=$(date +%s.%N)

elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }

# run LABEL SCENARIO [pedimpact options...]: one scenario into OUTDIR/LABEL.
run() {
  local label=$1 scenario=$2
  shift 2
  local t0 t1 rc=0 what
  t0=$(date +%s.%N)
  "$bin" run "$scenario" -o "$outdir/$label" --no-report "$@" > "$outdir/console/${label//\//_}.txt" 2>&1 || rc=$?
  t1=$(date +%s.%N)
  case $rc in
    0) what="normal termination" ;;
    1) what="error termination" ;;
    2) what="BAD INPUT"; bad=1 ;;
    *) what="CRASH (exit $rc)"; bad=1 ;;
  esac
  printf '%s\t%s\n' "$label" "$rc" >> "$outdir/exit_codes.tsv"
  printf '%s\t%s\n' "$label" "$(elapsed "$t0" "$t1")" >> "$outdir/timings.tsv"
  printf '%-24s exit %d  %-20s %6s s\n' "$label" "$rc" "$what" "$(elapsed "$t0" "$t1")"
}

for f in scenarios/tb024/*.yaml; do
  run "tb024-bullet/$(basename "$f" .yaml)" "$f" --set body.soft_muscles=false
done
for f in scenarios/tb024/*.yaml; do
  run "tb024-ode/$(basename "$f" .yaml)" "$f" --set body.soft_muscles=false --set simulation.backend=ode
done
run paper-soft scenarios/paper-fcr-20kmh.yaml
run standing scenarios/standing.yaml --set simulation.duration_s=0.5
run gait-start scenarios/gait-start.yaml --set simulation.duration_s=0.3

total1=$(date +%s.%N)
printf 'run_set.sh: %d runs in %s s into %s%s\n' "$(($(wc -l < "$outdir/exit_codes.tsv") - 1))" \
  "$(elapsed "$total0" "$total1")" "$outdir" "$([ $bad -eq 0 ] || echo '; SOME RUNS FAILED (exit 2 or a crash)')"
exit $bad
