#!/usr/bin/python3
"""Horizontal cross-sections of the RIGHT leg's soft muscle volumes against AM50 anthropometry.

Usage:
    /usr/bin/python3 docs/tools/leg_sections.py VTK_DIR OUT_PREFIX

VTK_DIR holds the t = 0 files written by `pedimpact run ... --set output.vtk=true` for an upright ("standing")
pedestrian: muscles_000000.vtu (tetrahedra, cell data `muscle` = 0..19) and bones_000000.vtu (the rigid collision
triangles, cell data `segment`). Writes OUT_PREFIX_sections.png and OUT_PREFIX_leg.png and prints a markdown table.

Frame: x anterior, y left, z up; the right leg is y < 0. Muscle order per side (docs/soft-muscles.md, muscles.yaml):
semitendinosus, biceps_femoris_long_head, rectus_femoris, vastus_medialis, gastrocnemius_medialis,
gastrocnemius_lateralis, tibialis_anterior, soleus, vastus_lateralis, vastus_intermedius; indices 0..9 and 10..19,
the side of each block is taken from its node positions (and the anatomical placement of every muscle is checked
and printed: anterior/posterior, medial/lateral, thigh/shank).

Method
------
* Bone axes. The collision shapes of the femur and tibia pieces are capsules carrying the FLESH radius. For every
  segment of bones_000000.vtu: centroid c, principal axis a (SVD of its vertices), capsule radius r = largest vertex
  distance from the axis line, axis end points c +- (max |projection| - r) a. Right-leg long-bone pieces = capsules
  with y(c) in [-0.13, -0.02] m, |a_z| > 0.95, z(c) < 1.0 m and a non-zero axis length (this drops the pelvis /
  torso boxes, the arms, the spherical patella and the foot box); the large-radius group is the femur, the small
  one the tibia. Hip = top of the femur chain, knee = midpoint between femur bottom and tibia top, ankle = bottom
  of the tibia chain. The bone axis at height z is the piece axis containing z (linear interpolation across gaps).
  Bone radii: femur 14 mm, tibia 12 mm (data/injury/bone.yaml outer diameters 28 / 24 mm). The bone section is the
  (filled) disc of that radius around the axis' intersection with the plane; its area pi r^2 / |a_z| (the ellipse
  of a tilted cylinder; the axes are vertical here so it is pi r^2).
* Slices. A tetrahedron with nodes on both sides of the plane z = z0 is cut along its 3 or 4 edges that change
  sign; the cut points form a triangle or a convex quadrilateral (ordered by angle about their mean). Area =
  shoelace. (a) Sum of slice areas per muscle and in total (overlapping volumes of different muscles counted
  twice). (b) Union: the slice polygons (and separately the bone disc) rasterised on a 0.5 mm grid (cell centres
  inside a convex polygon); union area = covered cells x 0.25 mm^2.
* (d) Leg with a 5 mm subcutaneous layer: the union of muscles and bone dilated by 5 mm (all grid cells whose
  Euclidean distance to a covered cell is <= 5 mm), i.e. skin + fat wrapped around the outline, gaps narrower
  than 10 mm bridged.
* (e) Anthropometric section: a disc of area C^2 / (4 pi) (the circle of circumference C; real sections are not
  round, so this is an upper bound of the area for that girth); centred at the centroid of the muscle+bone union.
  Fill fraction = (union muscle + bone not covered by muscle) / anthropometric area (bone counted once).
* Largest gap: max over the points p of the anthropometric disc of dist(p, muscle or bone), i.e. the radius of the
  largest empty circle that has its centre inside the anthropometric disc. Bone exposure: for each of 360
  directions from the bone centre, the ray from the bone surface out to the anthropometric circle; the direction is
  "exposed" if that ray crosses less than 5 mm of muscle (a bumper arriving from that side meets at most 5 mm of
  muscle, plus the subcutaneous layer, before the bone). Reported as exposed degrees and as sectors
  (0 deg = anterior +x, 90 deg = left +y = medial for the right leg, 180 = posterior, 270 = lateral).

Circumferences (AM50, girths in cm) -- see CIRC below and its source strings.
"""
import os
import sys

import numpy as np
import meshio
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.patches import Circle, Patch
from matplotlib.lines import Line2D

NAMES = ["semitendinosus", "biceps_femoris_long_head", "rectus_femoris", "vastus_medialis",
         "gastrocnemius_medialis", "gastrocnemius_lateralis", "tibialis_anterior", "soleus",
         "vastus_lateralis", "vastus_intermedius"]
SHORT = ["ST", "BFlh", "RF", "VM", "GM", "GL", "TA", "SOL", "VL", "VI"]
COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#bcbd22", "#17becf",
          "#393b79"]
R_BONE = {"femur": 0.014, "tibia": 0.012}      # m, data/injury/bone.yaml outer diameters 28 / 24 mm
GRID = 0.5e-3                                   # m, raster cell
SKIN = 5e-3                                     # m, subcutaneous layer
EXPOSED_MUSCLE = 5e-3                           # m, ray through muscle below which a direction counts as exposed

# Section definitions: (name, height rule, circumference in m, source). Heights are set relative to the joint
# centres found in bones.vtu (see section_heights()).
THIGH_SRC = ("issue text: 'a real AM50 thigh is about 130-270 cm^2 in section from above the knee to the groin "
             "(circumferences of about 40-58 cm)'")
CIRC = {
    "upper thigh": (0.58, "58 cm = upper end of " + THIGH_SRC + " (groin); not a primary source"),
    "mid-thigh": (None, "linear in z between 40 cm (above knee) and 58 cm (groin) of the issue range; "
                        "INTERPOLATED, UNCONFIRMED"),
    "above knee": (0.40, "40 cm = lower end of the issue range (just above the knee); ANSUR II male knee "
                         "circumference ~39 cm agrees (UNCONFIRMED, no copy in shared/reference)"),
    "calf (max)": (0.385, "ANSUR II male mean calf circumference ~38.5 cm (UNCONFIRMED, no copy in "
                          "shared/reference)"),
    "lower calf": (None, "linear in z between calf 38.5 cm (calf max) and ankle 22.5 cm (ANSUR II male ankle "
                         "circumference ~22.5 cm, UNCONFIRMED) at 0.05 m above the ankle centre; "
                         "INTERPOLATED, UNCONFIRMED"),
}


# ---------------------------------------------------------------------------------------------------------------
# input
def read_cells(path, key):
    m = meshio.read(path)
    conn = np.concatenate([c.data for c in m.cells])
    tag = np.concatenate([np.asarray(a) for a in m.cell_data[key]]).astype(int)
    return m.points.astype(float), conn, tag


def capsules(bpts, btri, bseg):
    """Per segment: dict(seg, c, a, r, p0, p1) from its vertices (capsule fit, see module doc)."""
    out = []
    for s in np.unique(bseg):
        idx = np.unique(btri[bseg == s])
        p = bpts[idx]
        c = p.mean(0)
        _, _, vt = np.linalg.svd(p - c, full_matrices=False)
        a = vt[0] if vt[0][2] >= 0 else -vt[0]
        t = (p - c) @ a
        d = np.linalg.norm((p - c) - np.outer(t, a), axis=1)
        r = d.max()
        h = max(np.abs(t).max() - r, 0.0)
        out.append(dict(seg=int(s), n=len(idx), c=c, a=a, r=r, p0=c - h * a, p1=c + h * a, h=h))
    return out


def right_leg_bones(caps):
    cand = [k for k in caps if -0.13 <= k["c"][1] <= -0.02 and abs(k["a"][2]) > 0.95 and k["c"][2] < 1.0
            and k["h"] > 0.005 and k["n"] > 8]
    radii = np.array([k["r"] for k in cand])
    thr = 0.5 * (radii.min() + radii.max())
    femur = sorted([k for k in cand if k["r"] > thr], key=lambda k: -k["c"][2])
    tibia = sorted([k for k in cand if k["r"] <= thr], key=lambda k: -k["c"][2])
    return femur, tibia


def axis_point(pieces, z):
    """Point of the bone axis (piecewise line through the pieces, sorted top-down) at height z, its direction."""
    segs = []
    for k in pieces:
        segs.append((k["p1"], k["p0"]))                   # top, bottom
    for i, (top, bot) in enumerate(segs):
        if bot[2] <= z <= top[2]:
            d = top - bot
            return bot + (z - bot[2]) / d[2] * d, d / np.linalg.norm(d)
        if i + 1 < len(segs) and segs[i + 1][0][2] <= z < bot[2]:     # gap between pieces
            nt = segs[i + 1][0]
            d = bot - nt
            return nt + (z - nt[2]) / d[2] * d, d / np.linalg.norm(d)
    return None, None


# ---------------------------------------------------------------------------------------------------------------
# slicing and rasterising
EDGES = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]


def slice_tets(pts, tets, z0):
    """List of (tet index, polygon (k,2) in x,y) for every tetrahedron cut by z = z0."""
    zt = pts[tets][:, :, 2] - z0
    cut = np.where((zt.min(1) < 0) & (zt.max(1) > 0))[0]
    polys = []
    for t in cut:
        P = pts[tets[t]]
        dz = zt[t]
        q = []
        for i, j in EDGES:
            if (dz[i] < 0) != (dz[j] < 0):
                s = dz[i] / (dz[i] - dz[j])
                q.append(P[i, :2] + s * (P[j, :2] - P[i, :2]))
        q = np.array(q)
        m = q.mean(0)
        q = q[np.argsort(np.arctan2(q[:, 1] - m[1], q[:, 0] - m[0]))]
        polys.append((t, q))
    return polys


def poly_area(q):
    x, y = q[:, 0], q[:, 1]
    return 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


class Grid:
    def __init__(self, xmin, xmax, ymin, ymax):
        self.x = np.arange(xmin + GRID / 2, xmax, GRID)
        self.y = np.arange(ymin + GRID / 2, ymax, GRID)
        self.X, self.Y = np.meshgrid(self.x, self.y, indexing="ij")

    def fill_convex(self, mask, q):
        x0, y0 = q.min(0)
        x1, y1 = q.max(0)
        i0 = max(int(np.floor((x0 - self.x[0]) / GRID)), 0)
        i1 = min(int(np.ceil((x1 - self.x[0]) / GRID)) + 1, len(self.x))
        j0 = max(int(np.floor((y0 - self.y[0]) / GRID)), 0)
        j1 = min(int(np.ceil((y1 - self.y[0]) / GRID)) + 1, len(self.y))
        if i1 <= i0 or j1 <= j0:
            return
        X = self.X[i0:i1, j0:j1]
        Y = self.Y[i0:i1, j0:j1]
        inside = np.ones(X.shape, bool)
        n = len(q)
        sgn = np.sign(np.cross(q[1] - q[0], q[2] - q[1]))
        for k in range(n):
            a, b = q[k], q[(k + 1) % n]
            inside &= sgn * ((b[0] - a[0]) * (Y - a[1]) - (b[1] - a[1]) * (X - a[0])) >= 0
        mask[i0:i1, j0:j1] |= inside


def distance_to(mask):
    """Euclidean distance (m) of every cell centre to the nearest True cell."""
    try:
        from scipy.ndimage import distance_transform_edt
        return distance_transform_edt(~mask) * GRID
    except ImportError:                                         # brute force on the boundary cells, chunked
        er = mask.copy()
        er[1:-1, 1:-1] = mask[1:-1, 1:-1] & mask[:-2, 1:-1] & mask[2:, 1:-1] & mask[1:-1, :-2] & mask[1:-1, 2:]
        b = np.argwhere(mask & ~er).astype(float)
        q = np.argwhere(~mask).astype(float)
        d = np.zeros(mask.shape)
        for s in range(0, len(q), 4000):
            qq = q[s:s + 4000]
            dd = np.sqrt(((qq[:, None, :] - b[None, :, :]) ** 2).sum(-1)).min(1)
            d[qq[:, 0].astype(int), qq[:, 1].astype(int)] = dd
        return d * GRID


# ---------------------------------------------------------------------------------------------------------------
def section_heights(hip, knee, ankle):
    """Heights (name, z) placed relative to the joint centres; rounded to 5 mm."""
    thigh = hip - knee
    shank = knee - ankle
    r5 = lambda v: round(v * 200) / 200
    return [("upper thigh", r5(hip - 0.28 * thigh)),          # ~0.12 m below the hip centre, at the groin
            ("mid-thigh", r5(knee + 0.5 * thigh)),
            ("above knee", r5(knee + 0.12 * thigh)),          # ~5 cm above the knee centre, suprapatellar
            ("calf (max)", r5(knee - 0.28 * shank)),          # gastrocnemius bulge, ~12 cm below the knee
            ("lower calf", r5(knee - 0.58 * shank))]          # ~25 cm below the knee, above the Achilles tendon


def circumference(name, z, zs, ankle):
    c, src = CIRC[name]
    if c is not None:
        return c, src
    if name == "mid-thigh":
        za, zb = zs["above knee"], zs["upper thigh"]
        return 0.40 + (z - za) / (zb - za) * (0.58 - 0.40), src
    za, zb = ankle + 0.05, zs["calf (max)"]
    return 0.225 + (z - za) / (zb - za) * (0.385 - 0.225), src


def main(vtk_dir, prefix):
    pts, tets, mus = read_cells(os.path.join(vtk_dir, "muscles_000000.vtu"), "muscle")
    bpts, btri, bseg = read_cells(os.path.join(vtk_dir, "bones_000000.vtu"), "segment")

    # ---- side and order check
    cen = np.array([pts[np.unique(tets[mus == i])].mean(0) for i in range(20)])
    right0 = 0 if cen[:10, 1].mean() < 0 < cen[10:, 1].mean() else 10
    assert cen[right0:right0 + 10, 1].max() < 0, "right block not entirely at y < 0"
    R = np.arange(right0, right0 + 10)
    keep = np.isin(mus, R)
    rt, rm = tets[keep], mus[keep] - right0

    caps = capsules(bpts, btri, bseg)
    femur, tibia = right_leg_bones(caps)
    hip = femur[0]["p1"][2]
    knee = 0.5 * (femur[-1]["p0"][2] + tibia[0]["p1"][2])
    ankle = tibia[-1]["p0"][2]
    print(f"# Right leg sections ({vtk_dir})\n")
    print("Bone pieces (capsules of bones_000000.vtu; r = collision/flesh radius):")
    for nm, ch in (("femur", femur), ("tibia", tibia)):
        for k in ch:
            print(f"  {nm} segment {k['seg']:2d}: axis ({k['p1'][0]:+.3f},{k['p1'][1]:+.3f},{k['p1'][2]:.3f}) -> "
                  f"({k['p0'][0]:+.3f},{k['p0'][1]:+.3f},{k['p0'][2]:.3f}) m, capsule r = {k['r'] * 1e3:.0f} mm")
    print(f"Joint centres from the axes: hip z = {hip:.3f} m, knee z = {knee:.3f} m, ankle z = {ankle:.3f} m "
          f"(thigh {hip - knee:.3f} m, shank {knee - ankle:.3f} m)\n")

    # anatomical check relative to the bone axis at the muscle's mid-height
    print("Muscle placement check (right block = indices %d..%d; centroid relative to the bone axis, "
          "medial = +y for the right leg):" % (right0, right0 + 9))
    # absolute: anterior (+dx) / posterior (-dx) of the bone axis and thigh / shank; relative: the medial member of
    # each pair has the larger dy (medial = +y on the right leg)
    ap = {0: "post", 1: "post", 2: "ant", 3: "ant", 4: "post", 5: "post", 6: "ant", 7: "post", 8: "ant", 9: "ant"}
    seg_exp = {i: ("shank" if i in (4, 5, 6, 7) else "thigh") for i in range(10)}
    pairs = [(0, 1), (3, 8), (4, 5)]                 # (medial, lateral): ST/BFlh, VM/VL, GM/GL
    ok_all = True
    rel = {}
    for i in range(10):
        c = cen[right0 + i]
        ax, _ = axis_point(femur + tibia, c[2])
        if ax is None:
            ax = femur[0]["p1"] if c[2] > knee else tibia[-1]["p0"]
        dx, dy = c[0] - ax[0], c[1] - ax[1]
        rel[i] = dy
        seg = "thigh" if c[2] > knee else "shank"
        ok = (ap[i] == "ant") == (dx > 0) and seg_exp[i] == seg
        ok_all &= ok
        print(f"  {i:2d} {NAMES[i]:26s} dx = {dx * 1e3:+5.0f} mm, dy = {dy * 1e3:+5.0f} mm, z = {c[2]:.3f} "
              f"({seg}; expected {ap[i]}erior, {seg_exp[i]}) {'ok' if ok else 'UNEXPECTED'}")
    for m, l in pairs:
        ok = rel[m] > rel[l]
        ok_all &= ok
        print(f"  {NAMES[m]} medial of {NAMES[l]}: {'ok' if ok else 'UNEXPECTED'}")
    print("  order/side " + ("consistent with the expected anatomy" if ok_all else "NOT as expected") + "\n")

    # ---- sections
    hs = section_heights(hip, knee, ankle)
    zs = dict(hs)
    print("Section heights: " + ", ".join(f"{n} z = {z:.3f} m" for n, z in hs) + "\n")
    results = []
    for name, z in hs:
        pieces = femur if z > knee else tibia
        bone = "femur" if z > knee else "tibia"
        bc, bdir = axis_point(pieces, z)
        rb = R_BONE[bone]
        polys = slice_tets(pts, rt, z)
        per = np.zeros(10)
        for t, q in polys:
            per[rm[t]] += poly_area(q)
        C, src = circumference(name, z, zs, ankle)
        Ra = C / (2 * np.pi)
        A_anth = C * C / (4 * np.pi)
        # grid large enough for the muscles, the anthropometric disc around bone or centroid, and the skin
        allq = np.vstack([q for _, q in polys] + [bc[None, :2]])
        lo = allq.min(0) - Ra - 0.02
        hi = allq.max(0) + Ra + 0.02
        lo = np.minimum(lo, bc[:2] - Ra - 0.02)
        hi = np.maximum(hi, bc[:2] + Ra + 0.02)
        g = Grid(lo[0], hi[0], lo[1], hi[1])
        mmask = np.zeros(g.X.shape, bool)
        for _, q in polys:
            g.fill_convex(mmask, q)
        bmask = (g.X - bc[0]) ** 2 + (g.Y - bc[1]) ** 2 <= rb ** 2 / abs(bdir[2])   # tilted: ~ellipse, area exact
        cell = GRID * GRID
        A_union = mmask.sum() * cell
        A_bone = np.pi * rb * rb / abs(bdir[2])
        A_bone_free = (bmask & ~mmask).sum() * cell
        tissue = mmask | bmask
        A_tissue = tissue.sum() * cell
        ctr = np.array([g.X[tissue].mean(), g.Y[tissue].mean()])
        dist = distance_to(tissue)
        A_skin = (dist <= SKIN + 1e-12).sum() * cell
        disc = (g.X - ctr[0]) ** 2 + (g.Y - ctr[1]) ** 2 <= Ra * Ra
        gap = dist[disc].max()
        gi = np.argmax(np.where(disc, dist, -1))
        gap_pt = np.array([g.X.flat[gi], g.Y.flat[gi]])
        # bone exposure rays
        ang = np.radians(np.arange(360))
        exposed = np.zeros(360, bool)
        thick = np.zeros(360)
        for k, a in enumerate(ang):
            u = np.array([np.cos(a), np.sin(a)])
            # distance from bone centre to the anthropometric circle along u
            w = bc[:2] - ctr
            bq = w @ u
            cq = w @ w - Ra * Ra
            smax = -bq + np.sqrt(max(bq * bq - cq, 0.0))
            s = np.arange(rb, max(smax, rb), GRID / 2)
            if len(s) == 0:
                exposed[k] = True
                continue
            px = bc[0] + s * u[0]
            py = bc[1] + s * u[1]
            ii = np.clip(np.round((px - g.x[0]) / GRID).astype(int), 0, len(g.x) - 1)
            jj = np.clip(np.round((py - g.y[0]) / GRID).astype(int), 0, len(g.y) - 1)
            thick[k] = mmask[ii, jj].sum() * GRID / 2
            exposed[k] = thick[k] < EXPOSED_MUSCLE
        results.append(dict(name=name, z=z, bone=bone, bc=bc[:2], rb=rb, polys=polys, per=per, C=C, src=src,
                            Ra=Ra, A_anth=A_anth, A_union=A_union, A_bone=A_bone, A_bone_free=A_bone_free,
                            A_tissue=A_tissue, A_skin=A_skin, ctr=ctr, gap=gap, gap_pt=gap_pt, exposed=exposed,
                            thick=thick, fill=A_tissue / A_anth, fill_skin=A_skin / A_anth, rm=rm))

    # ---- table
    cm2 = 1e4
    print("| section | z [m] | C [cm] | anthrop. area [cm²] | union muscle [cm²] | bone [cm²] | sum of slices [cm²] "
          "| fill (union+bone)/anthrop. | +5 mm layer [cm²] (fill) | largest gap [mm] | bone exposed [deg] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in results:
        print(f"| {r['name']} | {r['z']:.3f} | {r['C'] * 100:.1f} | {r['A_anth'] * cm2:.0f} | "
              f"{r['A_union'] * cm2:.1f} | {r['A_bone'] * cm2:.1f} ({r['bone']}) | {r['per'].sum() * cm2:.1f} | "
              f"{r['fill']:.2f} | {r['A_skin'] * cm2:.0f} ({r['fill_skin']:.2f}) | {r['gap'] * 1e3:.0f} | "
              f"{r['exposed'].sum()} |")
    print("\nbone exposed = directions (of 360) from the bone centre whose ray to the anthropometric circle crosses "
          f"< {EXPOSED_MUSCLE * 1e3:.0f} mm of muscle; sectors (0 = anterior, 90 = medial, 180 = posterior, "
          "270 = lateral):")
    for r in results:
        print(f"  {r['name']:12s}: {sectors(r['exposed'])}; min/median muscle along rays "
              f"{r['thick'].min() * 1e3:.0f}/{np.median(r['thick']) * 1e3:.0f} mm; largest gap centre at "
              f"dx = {(r['gap_pt'][0] - r['ctr'][0]) * 1e3:+.0f}, dy = {(r['gap_pt'][1] - r['ctr'][1]) * 1e3:+.0f} mm "
              "from the centroid")
    print("\nSum of slice areas per muscle [cm²]:\n")
    print("| section | " + " | ".join(SHORT) + " |")
    print("|---|" + "---|" * 10)
    for r in results:
        print(f"| {r['name']} | " + " | ".join(f"{a * cm2:.1f}" if a > 0 else "-" for a in r["per"]) + " |")
    print("\n" + " ".join(f"{s} = {n};" for s, n in zip(SHORT, NAMES)))
    print("\nCircumference sources:")
    for r in results:
        print(f"  {r['name']:12s} C = {r['C'] * 100:.1f} cm: {r['src']}")

    plot_sections(results, prefix + "_sections.png")
    plot_leg(pts, rt, rm, femur, tibia, hs, [("hip", hip), ("knee", knee), ("ankle", ankle)],
             prefix + "_leg.png")
    print(f"\nwrote {prefix}_sections.png, {prefix}_leg.png")


def sectors(mask):
    if not mask.any():
        return "none"
    if mask.all():
        return "all around"
    d = np.where(mask)[0]
    # split runs, merge wrap-around
    runs = []
    start = d[0]
    prev = d[0]
    for v in d[1:]:
        if v != prev + 1:
            runs.append((start, prev))
            start = v
        prev = v
    runs.append((start, prev))
    if len(runs) > 1 and runs[0][0] == 0 and runs[-1][1] == 359:
        runs[0] = (runs[-1][0] - 360, runs[0][1])
        runs.pop()
    return ", ".join(f"{a}..{b} deg" for a, b in runs)


def plot_sections(results, path):
    n = len(results)
    fig, axs = plt.subplots(1, n, figsize=(4.0 * n, 5.6))
    half = max(r["Ra"] for r in results) * 1e3 + 8
    for ax, r in zip(axs, results):
        c = r["ctr"] * 1e3
        verts = [(q * 1e3 - c) for _, q in r["polys"]]
        cols = [COLORS[r["rm"][t]] for t, _ in r["polys"]]
        ax.add_collection(PolyCollection(verts, facecolors=cols, edgecolors=cols, linewidths=0.3, alpha=0.75))
        b = r["bc"] * 1e3 - c
        ax.add_patch(Circle(b, r["rb"] * 1e3, color="0.45", zorder=3))
        ax.add_patch(Circle((0, 0), r["Ra"] * 1e3, fill=False, ls="--", lw=1.3, color="k", zorder=4))
        gp = r["gap_pt"] * 1e3 - c
        ax.add_patch(Circle(gp, r["gap"] * 1e3, fill=False, ls=":", lw=1.0, color="r", zorder=4))
        ax.set_xlim(-half, half)
        ax.set_ylim(-half, half)
        ax.set_aspect("equal")
        ax.grid(alpha=0.3)
        ax.set_xlabel("x − x_c [mm] (anterior →)")
        ax.set_ylabel("y − y_c [mm] (medial ↑)")
        ax.set_title(f"{r['name']}, z = {r['z']:.3f} m\nfill {r['fill']:.2f} (with 5 mm layer {r['fill_skin']:.2f})"
                     f"\nC = {r['C'] * 100:.1f} cm, gap {r['gap'] * 1e3:.0f} mm", fontsize=10)
    present = sorted(set(int(r["rm"][t]) for r in results for t, _ in r["polys"]))
    handles = [Patch(color=COLORS[i], label=NAMES[i].replace("_", " ")) for i in present]
    handles += [Patch(color="0.45", label="bone (femur r 14 mm / tibia r 12 mm)"),
                Line2D([], [], ls="--", color="k", label="anthropometric circle C (centred at tissue centroid)"),
                Line2D([], [], ls=":", color="r", label="largest empty circle (gap)")]
    fig.legend(handles=handles, loc="lower center", ncol=5, fontsize=9, frameon=False)
    fig.suptitle("Right leg, horizontal sections of the soft muscle volumes (standing, t = 0), viewed from above",
                 fontsize=12)
    fig.tight_layout(rect=(0, 0.11, 1, 0.95))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_leg(pts, rt, rm, femur, tibia, hs, joints, path):
    fig, axs = plt.subplots(1, 2, figsize=(11, 10), sharey=True)
    views = [(0, "x [m] (anterior →)", "side view (sagittal, x–z), seen from the right"),
             (1, "y [m] (left →; right leg is y < 0)", "front view (y–z), seen from the front")]
    used = pts[np.unique(rt)]
    for ax, (k, xl, tl) in zip(axs, views):
        for ch, rb in ((femur, R_BONE["femur"]), (tibia, R_BONE["tibia"])):
            for p in ch:
                a, b = p["p1"][[k, 2]], p["p0"][[k, 2]]
                ax.fill_betweenx([b[1], a[1]], [b[0] - rb, a[0] - rb], [b[0] + rb, a[0] + rb], color="0.85",
                                 zorder=0)
        for i in range(10):
            T = rt[rm == i]
            segs = np.concatenate([pts[T[:, [a, b]]] for a, b in EDGES])[:, :, [k, 2]]
            ax.add_collection(LineCollection(segs, colors=COLORS[i], linewidths=0.25, alpha=0.55))
        for ch in (femur, tibia):
            for p in ch:
                ax.plot([p["p1"][k], p["p0"][k]], [p["p1"][2], p["p0"][2]], color="k", lw=2.0,
                        solid_capstyle="butt", zorder=3)
        x0, x1 = used[:, k].min(), used[:, k].max()
        for jn, jz in joints:
            xa, _ = axis_point(femur + tibia, jz)
            xa = (femur[0]["p1"] if xa is None else xa)[k]
            ax.plot([xa], [jz], "o", ms=7, mfc="w", mec="k", zorder=4)
            ax.text(x0 - 0.012, jz, f"{jn} {jz:.3f}", ha="right", va="center", fontsize=8)
        for nm, z in hs:
            ax.plot([x0 - 0.01, x1 + 0.01], [z, z], ls="--", lw=0.9, color="0.3")
            ax.text(x1 + 0.014, z, f"{nm}\nz = {z:.3f} m", ha="left", va="center", fontsize=8, color="0.2")
        ax.set_xlim(x0 - 0.10, x1 + 0.15)
        ax.set_ylim(0.0, 1.0)
        ax.set_aspect("equal")
        ax.set_xlabel(xl)
        ax.set_title(tl, fontsize=11)
        ax.grid(alpha=0.25)
    axs[0].set_ylabel("z [m]")
    handles = [Line2D([], [], color=COLORS[i], lw=2, label=NAMES[i].replace("_", " ")) for i in range(10)]
    handles += [Line2D([], [], color="k", lw=2, label="bone axes (femur / tibia pieces)"),
                Patch(color="0.85", label="bone radius 14 / 12 mm"),
                Line2D([], [], ls="", marker="o", mfc="w", mec="k", label="joint centres"),
                Line2D([], [], color="0.3", ls="--", label="section heights")]
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=9, frameon=False)
    fig.suptitle("Right leg soft muscle tetrahedra (edges), standing posture, t = 0", fontsize=12)
    fig.tight_layout(rect=(0, 0.08, 1, 0.96))
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__.split("\n\n")[1])
    main(sys.argv[1], sys.argv[2])
