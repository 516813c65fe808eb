#!/usr/bin/env python3
"""Independent reader check of a VTK time series written by ped::scenarios::vtk::Series.

usage: check_vtk.py DIR [EXPECTED.json]      (default EXPECTED: DIR/expected.json)

EXPECTED.json (written by tests/scenarios/vtk_test.cpp):
  {"datasets": [{"file": "soft_000000.vtu", "timestep": 0.0, "part": 0, "points": 5,
                 "cells": {"tetra": 2},
                 "point": {"index": 4, "xyz": [x, y, z]},
                 "cell_data": {"name": "zone", "index": 1, "value": 2.0},
                 "point_data": {"name": "speed_mps", "index": 3, "value": 1.5},          (optional)
                 "point_vector": {"name": "v_mps", "index": 3, "value": [x, y, z]}},     (optional)
                ...]}

Checks: series.pvd parses (xml.etree) and lists exactly the expected DataSets in order (timestep, part, file);
every listed file exists; each .vtu's raw layout (VTKFile attributes, every DataArray format="binary" with a
UInt64 byte count that matches its payload and its element count); and, read back with meshio.read, the point
count, the cell count per type, one point coordinate, one cell-data value (and optionally one point-data value
and vector) and the FieldData TimeValue. Prints every check; exits 1 on any mismatch, 2 on bad usage or a
missing module.
"""
import base64
import json
import math
import os
import struct
import sys
import xml.etree.ElementTree as ET

try:
    import meshio
    import numpy as np
except ImportError as e:  # the C++ test probes for meshio first; this is for a manual run
    print(f"check_vtk.py: {e} (install the Debian package python3-meshio)", file=sys.stderr)
    sys.exit(2)

ITEMSIZE = {"Float64": 8, "Float32": 4, "Int64": 8, "Int32": 4, "UInt64": 8, "UInt32": 4, "UInt8": 1, "Int8": 1}
failures = []


def ok(cond, what):
    print(("ok    " if cond else "FAIL  ") + what)
    if not cond:
        failures.append(what)
    return cond


def close(a, b, tol=1e-12):
    return abs(a - b) <= tol * max(1.0, abs(a), abs(b))


def check_raw(path, timestep):
    """The file's layout, parsed without meshio: attributes and every binary DataArray's byte count."""
    root = ET.parse(path).getroot()
    name = os.path.basename(path)
    ok(root.tag == "VTKFile" and root.get("type") == "UnstructuredGrid", f"{name}: VTKFile type UnstructuredGrid")
    ok(root.get("version") == "1.0" and root.get("byte_order") == "LittleEndian"
       and root.get("header_type") == "UInt64", f"{name}: version 1.0, LittleEndian, header_type UInt64")
    piece = root.find("UnstructuredGrid/Piece")
    if not ok(piece is not None, f"{name}: has a Piece"):
        return
    n_points = int(piece.get("NumberOfPoints"))
    n_cells = int(piece.get("NumberOfCells"))
    last_offset = None
    arrays = []
    for parent_path, count in (("UnstructuredGrid/FieldData", None), ("UnstructuredGrid/Piece/PointData", n_points),
                               ("UnstructuredGrid/Piece/CellData", n_cells), ("UnstructuredGrid/Piece/Points", n_points),
                               ("UnstructuredGrid/Piece/Cells", n_cells)):
        parent = root.find(parent_path)
        if parent is None:
            continue
        for da in parent.findall("DataArray"):
            arrays.append((parent_path.rsplit("/", 1)[1], da, count))
    bad = []
    values = {}
    for where, da, count in arrays:
        aname = da.get("Name")
        if da.get("format") != "binary":
            bad.append(f"{where}/{aname}: format {da.get('format')!r}, expected 'binary'")
            continue
        raw = base64.b64decode("".join(da.text.split()), validate=True)
        nbytes = struct.unpack("<Q", raw[:8])[0]
        payload = raw[8:]
        if nbytes != len(payload):
            bad.append(f"{where}/{aname}: header says {nbytes} bytes, payload has {len(payload)}")
            continue
        size = ITEMSIZE[da.get("type")]
        n = len(payload) // size
        comps = int(da.get("NumberOfComponents", "1"))
        if where == "FieldData":
            expected = int(da.get("NumberOfTuples", "1")) * comps
        elif aname == "connectivity":
            expected = None  # checked against the last offset below
        else:
            expected = count * comps
        if expected is not None and n != expected:
            bad.append(f"{where}/{aname}: {n} values, expected {expected}")
        fmt = {"Float64": "d", "Int64": "q", "UInt8": "B"}.get(da.get("type"))
        if fmt is not None:
            values[(where, aname)] = struct.unpack(f"<{n}{fmt}", payload)
    conn = values.get(("Cells", "connectivity"))
    offs = values.get(("Cells", "offsets"))
    if conn is not None and offs is not None:
        last_offset = offs[-1] if offs else 0
        if last_offset != len(conn):
            bad.append(f"connectivity has {len(conn)} entries, last offset is {last_offset}")
    ok(not bad, f"{name}: {len(arrays)} binary DataArrays with consistent UInt64 byte counts"
       + ("" if not bad else ": " + "; ".join(bad)))
    tv = values.get(("FieldData", "TimeValue"))
    ok(tv is not None and len(tv) == 1 and close(tv[0], timestep),
       f"{name}: FieldData TimeValue = {tv[0] if tv else None} (timestep {timestep})")


def main():
    if len(sys.argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        return 2
    d = sys.argv[1]
    expected = json.load(open(sys.argv[2] if len(sys.argv) == 3 else os.path.join(d, "expected.json")))
    want = expected["datasets"]

    pvd = os.path.join(d, "series.pvd")
    root = ET.parse(pvd).getroot()
    ok(root.tag == "VTKFile" and root.get("type") == "Collection", "series.pvd: VTKFile type Collection")
    got = root.findall("Collection/DataSet")
    ok(len(got) == len(want), f"series.pvd: {len(got)} DataSets listed, expected {len(want)}")
    for g, w in zip(got, want):
        same = (g.get("file") == w["file"] and int(g.get("part")) == w["part"] and g.get("group") == ""
                and close(float(g.get("timestep")), w["timestep"]))
        ok(same, f"series.pvd: DataSet timestep={g.get('timestep')} part={g.get('part')} file={g.get('file')}"
                 f" (expected {w['timestep']}, {w['part']}, {w['file']})")

    for w in want:
        path = os.path.join(d, w["file"])
        if not ok(os.path.isfile(path), f"{w['file']}: exists"):
            continue
        check_raw(path, w["timestep"])
        m = meshio.read(path)
        name = w["file"]
        ok(m.points.shape == (w["points"], 3), f"{name}: meshio reads {m.points.shape[0]} points (expected {w['points']})")
        counts = {}
        for block in m.cells:
            counts[block.type] = counts.get(block.type, 0) + len(block.data)
        ok(counts == w["cells"], f"{name}: cells per type {counts} (expected {w['cells']})")
        p = w["point"]
        xyz = m.points[p["index"]]
        ok(all(close(a, b) for a, b in zip(xyz, p["xyz"])),
           f"{name}: point {p['index']} = {list(xyz)} (expected {p['xyz']})")
        c = w["cell_data"]
        if ok(c["name"] in m.cell_data, f"{name}: cell data '{c['name']}' present"):
            v = np.concatenate([np.ravel(b) for b in m.cell_data[c["name"]]])
            ok(close(float(v[c["index"]]), c["value"]),
               f"{name}: cell data {c['name']}[{c['index']}] = {v[c['index']]} (expected {c['value']})")
        if "point_data" in w:
            pd = w["point_data"]
            if ok(pd["name"] in m.point_data, f"{name}: point data '{pd['name']}' present"):
                val = float(m.point_data[pd["name"]][pd["index"]])
                ok(close(val, pd["value"]), f"{name}: point data {pd['name']}[{pd['index']}] = {val} (expected {pd['value']})")
        if "point_vector" in w:
            pv = w["point_vector"]
            if ok(pv["name"] in m.point_data, f"{name}: point vector '{pv['name']}' present"):
                arr = m.point_data[pv["name"]]
                val = list(arr[pv["index"]])
                ok(arr.shape == (w["points"], 3) and all(close(a, b) for a, b in zip(val, pv["value"])),
                   f"{name}: point vector {pv['name']}[{pv['index']}] = {val} (expected {pv['value']})")
        tv = m.field_data.get("TimeValue")
        ok(tv is not None and close(float(np.ravel(tv)[0]), w["timestep"]),
           f"{name}: meshio field data TimeValue = {None if tv is None else float(np.ravel(tv)[0])}")

    print(f"check_vtk.py: {len(want)} datasets, {len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
