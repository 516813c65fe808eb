#!/usr/bin/env python3
"""Compare two sets of pedimpact run folders (from tests/regression/run_set.sh) for byte identity.

    python3 tests/regression/compare_runs.py BEFORE_DIR AFTER_DIR [--all-columns]

Every folder under BEFORE_DIR holding a summary.json is a run; the same relative folder must exist in AFTER_DIR
(and AFTER_DIR must have no run that BEFORE_DIR lacks). Per run:
  - the set of files (recursively) must be the same;
  - trajectories.csv, joints.csv, timeseries.csv must be byte-identical; if not, the first differing line and
    column, and per column the largest absolute and relative difference (|a-b| / max(|a|,|b|)) over the file;
  - every other file (report.html without --no-report, vtk/ with output.vtk) must be byte-identical, except
    run.log;
  - summary.json must be equal as JSON, without the keys below (at any depth);
  - run.log: lines are compared without their timestamp, with paths to the run folder replaced by <RUNDIR> and the
    wall time of the last line masked; a difference there is only a warning.
If both top folders have run_set.sh's exit_codes.tsv, each run's pedimpact exit code must be the same.
Prints one line per run ("same" or the differences, indented below it) and "N same, M differ"; exits 1 if
anything differs or is missing, 2 on bad usage.
"""
import argparse
import json
import math
import os
import re
import sys

CSV_FILES = ("trajectories.csv", "joints.csv", "timeseries.csv")
NOT_COMPARED = ("run.log",)  # run.log: warnings only (below)

# summary.json keys left out of the comparison (matched by key name at any depth).
# Timing: wall-clock durations and the time of day, which differ on every run.
TIMING_KEYS = {
    "wall_time_s",         # RunDirectory: wall time of the whole run
    "engine_step_wall_s",  # run loop: wall time spent inside the engine's step()
    "started_utc",         # RunDirectory: time of day the run started
}
# Any other key whose name says wall time, time of day, start/finish stamps, elapsed time or host.
TIMING_KEY_PATTERN = re.compile(r"(^|_)(wall|utc|clock|date|datetime|timestamp|started|finished|elapsed|host|hostname)(_|$)")
# Paths into the output folder. 94625e5 writes one, and only with output.vtk: true ("vtk": {"pvd": "vtk/series.pvd"},
# relative). Besides, in any string value a path to the run folder (any path ending in the run's relative folder,
# e.g. /tmp/ref/before/tb024-ode/fcr-30kmh, so also after the sets were moved) is replaced by <RUNDIR> before
# comparing, so a key such as output_dir added by a refactor compares equal.
PATH_KEYS = {"vtk.pvd"}  # dotted key paths
# Not excluded, on purpose: scenario_file (run_set.sh passes relative paths, so it is the same from any
# checkout), pedimpact_version, engine (the engine's description), scenario (the resolved YAML).

LOG_TIMESTAMP = re.compile(r"^\[\d{4}-\d{2}-\d{2} \d{2}:\d{2}:\d{2}(\.\d+)?\] ")
LOG_WALL = re.compile(r"after [0-9.eE+-]+ s wall time")


def is_excluded(dotted, key):
    return key in TIMING_KEYS or TIMING_KEY_PATTERN.search(key) is not None or dotted in PATH_KEYS


def rundir_pattern(rel):
    """Matches a path to the run folder: a path (with at least one '/' before it) ending in /REL, followed by '/',
    a blank, a quote, ',', ')' or the end. A bare REL (e.g. "standing", also a posture name) is left alone."""
    return re.compile(r"(?<![^\s\"'=(])[^\s\"'=(]*/" + re.escape(rel) + r"(?=[/\s\"',)]|$)")


def normalise(value, rundir, dotted=""):
    """The summary without the excluded keys, with the run folder's path replaced by <RUNDIR>."""
    if isinstance(value, dict):
        out = {}
        for k, v in value.items():
            d = f"{dotted}.{k}" if dotted else k
            if not is_excluded(d, k):
                out[k] = normalise(v, rundir, d)
        return out
    if isinstance(value, list):
        return [normalise(v, rundir, f"{dotted}[{i}]") for i, v in enumerate(value)]
    if isinstance(value, str):
        return rundir.sub("<RUNDIR>", value)
    return value


def fmt_value(v):
    s = json.dumps(v)
    return s if len(s) <= 60 else s[:57] + "..."


def diff_json(a, b, path, out):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in a:
            p = f"{path}.{k}" if path else k
            if k not in b:
                out.append(f"{p}: only before ({fmt_value(a[k])})")
            else:
                diff_json(a[k], b[k], p, out)
        for k in b:
            if k not in a:
                p = f"{path}.{k}" if path else k
                out.append(f"{p}: only after ({fmt_value(b[k])})")
        return
    if isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        for i, (x, y) in enumerate(zip(a, b)):
            diff_json(x, y, f"{path}[{i}]", out)
        return
    # Equal as JSON: same type (1 and 1.0 are written differently; True is not 1) and same value.
    if type(a) is type(b) and a == b:
        return
    numeric = (int, float)
    if type(a) in numeric and type(b) in numeric:
        ad, rd = num_diff(float(a), float(b))
        out.append(f"{path}: {a!r} -> {b!r} (abs {ad:.3g}, rel {rd:.3g})")
    else:
        out.append(f"{path}: {fmt_value(a)} -> {fmt_value(b)}")


def num_diff(a, b):
    if a == b or (math.isnan(a) and math.isnan(b)):
        return 0.0, 0.0
    if not (math.isfinite(a) and math.isfinite(b)):
        return math.inf, math.inf
    ad = abs(a - b)
    return ad, ad / max(abs(a), abs(b))


def to_float(cell):
    try:
        return float(cell)
    except ValueError:
        return math.nan


def compare_csv(name, pa, pb, all_columns):
    """None when byte-identical, else the lines describing the difference."""
    with open(pa, "rb") as f:
        ba = f.read()
    with open(pb, "rb") as f:
        bb = f.read()
    if ba == bb:
        return None
    la = ba.decode("utf-8", "replace").splitlines()
    lb = bb.decode("utf-8", "replace").splitlines()
    out = []
    ha = la[0].split(",") if la else []
    hb = lb[0].split(",") if lb else []
    # The first differing line and, in it, the first differing column.
    first = next((i for i in range(min(len(la), len(lb))) if la[i] != lb[i]), None)
    if first is None:
        out.append(f"{name}: identical lines, but {len(la)} lines before and {len(lb)} after (or line endings differ)")
    elif first == 0:
        out.append(f"{name}: the header differs")
    else:
        ca, cb = la[first].split(","), lb[first].split(",")
        j = next((j for j in range(min(len(ca), len(cb))) if ca[j] != cb[j]), min(len(ca), len(cb)))
        col = ha[j] if j < len(ha) else f"column {j + 1}"
        va = ca[j] if j < len(ca) else "(none)"
        vb = cb[j] if j < len(cb) else "(none)"
        out.append(f"{name}: first difference at line {first + 1}, column {col} ({va} -> {vb})")
    if ha != hb:
        only_a = [c for c in ha if c not in hb]
        only_b = [c for c in hb if c not in ha]
        out.append(f"{name}: columns only before: {only_a or '-'}; only after: {only_b or '-'}"
                   + ("; same names in another order" if not only_a and not only_b else ""))
    if len(la) != len(lb):
        out.append(f"{name}: {len(la) - 1} data rows before, {len(lb) - 1} after (compared over the common rows)")
    # Per column, over the common rows and the columns present in both: largest abs and rel difference.
    common = [c for c in ha if c in hb]
    ia = {c: k for k, c in enumerate(ha)}
    ib = {c: k for k, c in enumerate(hb)}
    stats = {c: [0.0, 0.0, 0] for c in common}  # abs, rel, line of the largest abs
    for i in range(1, min(len(la), len(lb))):
        if la[i] == lb[i]:
            continue
        ra, rb = la[i].split(","), lb[i].split(",")
        for c in common:
            xa = ra[ia[c]] if ia[c] < len(ra) else ""
            xb = rb[ib[c]] if ib[c] < len(rb) else ""
            if xa == xb:
                continue
            ad, rd = num_diff(to_float(xa), to_float(xb))
            if math.isnan(ad):  # a non-numeric cell that differs
                ad = rd = math.inf
            s = stats[c]
            if ad > s[0] or (ad == s[0] and s[2] == 0):
                s[0], s[2] = ad, i + 1
            s[1] = max(s[1], rd)
    differing = [(c, *stats[c]) for c in common if stats[c][2] != 0]
    if differing:
        differing.sort(key=lambda r: (-r[2], -r[1]))
        shown = differing if all_columns else differing[:15]
        out.append(f"{name}: {len(differing)} of {len(common)} columns differ (largest relative first):")
        for c, ad, rd, line in shown:
            out.append(f"    {c}: max abs {ad:.3g} (line {line}), max rel {rd:.3g}")
        if len(shown) < len(differing):
            out.append(f"    ... and {len(differing) - len(shown)} more columns (--all-columns lists them)")
    return out


def files_of(run):
    out = set()
    for d, dirs, files in os.walk(run):
        for f in files:
            out.add(os.path.relpath(os.path.join(d, f), run))
    return out


def log_lines(path, rundir):
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = f.read().splitlines()
    out = []
    for line in lines:
        line = rundir.sub("<RUNDIR>", LOG_TIMESTAMP.sub("", line))
        out.append(LOG_WALL.sub("after <WALL> s wall time", line))
    return out


def compare_run(rel, ra, rb, all_columns):
    """(differences, warnings) for one run folder."""
    diffs, warns = [], []
    fa, fb = files_of(ra), files_of(rb)
    if fa != fb:
        if fa - fb:
            diffs.append(f"files only before: {' '.join(sorted(fa - fb))}")
        if fb - fa:
            diffs.append(f"files only after: {' '.join(sorted(fb - fa))}")
    da = db = rundir_pattern(rel)
    for f in sorted(fa & fb):
        pa, pb = os.path.join(ra, f), os.path.join(rb, f)
        if f in CSV_FILES:
            d = compare_csv(f, pa, pb, all_columns)
            if d:
                diffs.extend(d)
        elif f == "summary.json":
            try:
                with open(pa) as h:
                    ja = normalise(json.load(h), da)
                with open(pb) as h:
                    jb = normalise(json.load(h), db)
            except ValueError as e:
                diffs.append(f"summary.json: cannot parse: {e}")
                continue
            d = []
            diff_json(ja, jb, "", d)
            diffs.extend(f"summary.json: {x}" for x in d)
        elif f == "run.log":
            a, b = log_lines(pa, da), log_lines(pb, db)
            if a != b:
                k = next((i for i in range(min(len(a), len(b))) if a[i] != b[i]), min(len(a), len(b)))
                la = a[k] if k < len(a) else "(end of file)"
                lb = b[k] if k < len(b) else "(end of file)"
                warns.append(f"run.log (warning only): {len(a)} vs {len(b)} lines; first difference at line {k + 1}:")
                warns.append(f"    before: {la[:200]}")
                warns.append(f"    after:  {lb[:200]}")
        elif os.path.basename(f) in NOT_COMPARED:
            continue
        else:
            with open(pa, "rb") as h1, open(pb, "rb") as h2:
                if h1.read() != h2.read():
                    diffs.append(f"{f}: not byte-identical")
    return diffs, warns


def runs_under(top):
    out = []
    for d, dirs, files in os.walk(top):
        dirs.sort()
        if "summary.json" in files:
            out.append(os.path.relpath(d, top))
    return sorted(out)


def exit_codes(top):
    p = os.path.join(top, "exit_codes.tsv")
    if not os.path.isfile(p):
        return None
    out = {}
    with open(p) as f:
        for line in f.read().splitlines()[1:]:
            if "\t" in line:
                label, rc = line.split("\t", 1)
                out[label] = rc
    return out


def main():
    ap = argparse.ArgumentParser(description="Compare two sets of pedimpact run folders (byte identity).")
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("--all-columns", action="store_true", help="list every differing CSV column, not the first 15")
    args = ap.parse_args()
    for d in (args.before, args.after):
        if not os.path.isdir(d):
            print(f"compare_runs.py: {d} is not a folder", file=sys.stderr)
            return 2
    before = runs_under(args.before)
    if not before:
        print(f"compare_runs.py: no run folder (with summary.json) under {args.before}", file=sys.stderr)
        return 2
    after = set(runs_under(args.after))
    ea, eb = exit_codes(args.before), exit_codes(args.after)
    if (ea is None) != (eb is None):
        print(f"warning: exit_codes.tsv only in {args.before if eb is None else args.after}; exit codes not compared")
    same = differ = 0
    for rel in before:
        rb = os.path.join(args.after, rel)
        if rel not in after:
            print(f"{rel}: MISSING in {args.after}")
            differ += 1
            continue
        diffs, warns = compare_run(rel, os.path.join(args.before, rel), rb, args.all_columns)
        if ea is not None and eb is not None and ea.get(rel) != eb.get(rel):
            diffs.insert(0, f"pedimpact exit code {ea.get(rel)} -> {eb.get(rel)}")
        if diffs:
            differ += 1
            print(f"{rel}: DIFFER")
            for x in diffs:
                print(f"  {x}")
        else:
            same += 1
            print(f"{rel}: same" + (" (run.log differs: warning below)" if warns else ""))
        for x in warns:
            print(f"  {x}")
    for rel in sorted(after - set(before)):
        print(f"{rel}: only in {args.after} (not in {args.before})")
        differ += 1
    print(f"{same} same, {differ} differ")
    return 0 if differ == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
