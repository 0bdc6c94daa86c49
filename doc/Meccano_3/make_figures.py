#!/usr/bin/python3
# Copyright (c) 2026 The Meccano_3 authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Makes the user manual's figures (doc/Meccano_3/fig/*.png) from a real run of meccano_mesh_3.

usage (from the repository root, after the build):
    /usr/bin/python3 doc/Meccano_3/make_figures.py [build/data/meshes/armadillo.off [build/data/meshes/beam.off]]

It runs build/examples/Meccano_3/meccano_mesh_3 on the input with every output, then draws with
matplotlib (Debian's python3-matplotlib): the surface partition coloured by patch, the face maps on
the cube, the cube mesh after refinement, a cross-section of the mesh coloured by mean ratio and the
quality histogram. On the second input, an elongated solid, it draws the box meccano: the partition,
the box's mesh and the solid's mesh. On the first input again, it runs the example
adaptive_refinement and draws cross-sections of the mesh before and after its five local
refinements, coloured by bisection level (read back from its VTU files with meshio).
"""
import json
import os
import subprocess
import sys
import tempfile

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import PolyCollection
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FIG = os.path.join(ROOT, "doc", "Meccano_3", "fig")
PATCH_COLOURS = np.array([[0.89, 0.29, 0.20], [0.98, 0.68, 0.25], [0.30, 0.69, 0.29],
                          [0.22, 0.49, 0.72], [0.60, 0.31, 0.64], [0.55, 0.80, 0.85]])


def read_ply_patches(path):
    """Vertices, triangles and the `patch` face property of the partition file."""
    with open(path) as f:
        nv = nf = 0
        while True:
            words = f.readline().split()
            if words[:2] == ["element", "vertex"]:
                nv = int(words[2])
            if words[:2] == ["element", "face"]:
                nf = int(words[2])
            if words and words[0] == "end_header":
                break
        vertices = np.array([[float(x) for x in f.readline().split()[:3]] for _ in range(nv)])
        faces = [f.readline().split() for _ in range(nf)]
    triangles = np.array([[int(x) for x in w[1:4]] for w in faces])
    patches = np.array([int(w[-1]) for w in faces])
    return vertices, triangles, patches


def read_off(path):
    with open(path) as f:
        words = f.read().split()
    assert words[0] == "OFF"
    nv, nf = int(words[1]), int(words[2])
    values = words[4:]
    vertices = np.array(values[:3 * nv], dtype=float).reshape(nv, 3)
    rest = np.array(values[3 * nv:3 * nv + 4 * nf], dtype=int).reshape(nf, 4)
    return vertices, rest[:, 1:4]


def read_medit(path):
    """Vertices, boundary triangles with their references, tetrahedra of a Medit .mesh file."""
    with open(path) as f:
        words = f.read().split()
    i, out = 0, {}
    while i < len(words):
        key = words[i]
        if key in ("Vertices", "Triangles", "Tetrahedra"):
            n = int(words[i + 1])
            width = {"Vertices": 4, "Triangles": 4, "Tetrahedra": 5}[key]
            block = np.array(words[i + 2:i + 2 + n * width], dtype=float).reshape(n, width)
            out[key] = block
            i += 2 + n * width
        else:
            i += 1
    vertices = out["Vertices"][:, :3]
    triangles = out["Triangles"][:, :3].astype(int) - 1
    references = out["Triangles"][:, 3].astype(int)
    tetrahedra = out["Tetrahedra"][:, :4].astype(int) - 1
    return vertices, triangles, references, tetrahedra


def draw_surface(ax, vertices, triangles, colours, elevation, azimuth, edges=False):
    tri = vertices[triangles]
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normals /= np.linalg.norm(normals, axis=1)[:, None] + 1e-300
    el, az = np.radians(elevation), np.radians(azimuth)
    view = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
    facing = normals @ view > 0  # back faces hidden: matplotlib does not sort depth per triangle
    shade = 0.35 + 0.65 * np.clip(normals @ view, 0, 1)
    face_colours = colours[facing] * shade[facing, None]
    collection = Poly3DCollection(tri[facing], facecolors=face_colours,
                                  edgecolors=(0, 0, 0, 0.25) if edges else face_colours,
                                  linewidths=0.08 if edges else 0.3)
    ax.add_collection3d(collection)
    lo, hi = vertices.min(0), vertices.max(0)
    centre, radius = (lo + hi) / 2, (hi - lo).max() / 2
    ax.set_xlim(centre[0] - radius, centre[0] + radius)
    ax.set_ylim(centre[1] - radius, centre[1] + radius)
    ax.set_zlim(centre[2] - radius, centre[2] + radius)
    ax.view_init(elevation, azimuth)
    ax.axis("off")


def figure_of_views(path, vertices, triangles, colours, views, edges=False, title=None):
    fig = plt.figure(figsize=(4 * len(views), 4))
    for k, (elevation, azimuth) in enumerate(views):
        ax = fig.add_subplot(1, len(views), k + 1, projection="3d")
        draw_surface(ax, vertices, triangles, colours, elevation, azimuth, edges)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=60)
    plt.close(fig)


def mean_ratio(p):
    """DESIGN.md section 2: q = 12 (3|V|)^(2/3) / sum of the squared edge lengths, signed."""
    a, b, c, d = p[:, 0], p[:, 1], p[:, 2], p[:, 3]
    volume = np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) / 6
    edges = sum(np.sum((p[:, i] - p[:, j]) ** 2, axis=1) for i in range(4) for j in range(i + 1, 4))
    return np.sign(volume) * 12 * np.cbrt(3 * np.abs(volume)) ** 2 / edges


def cross_section(vertices, tetrahedra, axis, level):
    """The polygons where the plane x[axis] = level cuts the tetrahedra, and the tetrahedra cut."""
    p = vertices[tetrahedra]
    s = p[:, :, axis] - level
    cut = np.where((s.min(1) < 0) & (s.max(1) > 0))[0]
    polygons = []
    keep = [k for k in range(3) if k != axis]
    for t in cut:
        points = []
        for i in range(4):
            for j in range(i + 1, 4):
                if (s[t, i] < 0) != (s[t, j] < 0):
                    w = s[t, i] / (s[t, i] - s[t, j])
                    points.append((p[t, i] + w * (p[t, j] - p[t, i]))[keep])
        points = np.array(points)
        centre = points.mean(0)
        order = np.argsort(np.arctan2(points[:, 1] - centre[1], points[:, 0] - centre[0]))
        polygons.append(points[order])
    return polygons, cut


PROGRAM = os.path.join(ROOT, "build", "examples", "Meccano_3", "meccano_mesh_3")
ADAPTIVE = os.path.join(ROOT, "build", "examples", "Meccano_3", "adaptive_refinement")


def run(surface):
    """Every output of a run of meccano_mesh_3 on `surface`, read back."""
    with tempfile.TemporaryDirectory() as work:
        out = lambda name: os.path.join(work, name)
        subprocess.run([PROGRAM, surface, "-o", out("mesh.mesh"), "--parameterization", out("cube.mesh"),
                        "--stats", out("stats.json"), "--patches", out("patches.ply"),
                        "--flattened", out("flat.off"), "--quiet"], check=True)
        return (read_ply_patches(out("patches.ply")), read_off(out("flat.off")), read_medit(out("mesh.mesh")),
                read_medit(out("cube.mesh")), json.load(open(out("stats.json"))))


def box_figure(surface):
    """The box meccano of an elongated solid: its partition, the box's mesh, the solid's mesh."""
    (vertices, triangles, patches), _, (mesh_vertices, boundary, references, _), (cube_vertices, _, _, _), stats = run(surface)
    cubes = np.array(stats["result"]["meccano"]["cubes"])
    box_vertices = cube_vertices * cubes  # the parameterization is the box scaled to [0,1]^3
    fig = plt.figure(figsize=(12, 4))
    panels = [(vertices, triangles, PATCH_COLOURS[patches - 1], False, "the partition"),
              (box_vertices, boundary, PATCH_COLOURS[references - 1], True,
               "the box of %d x %d x %d cubes, refined" % tuple(cubes)),
              (mesh_vertices, boundary, PATCH_COLOURS[references - 1], True, "the mesh of the solid")]
    for k, (v, t, colours, edges, title) in enumerate(panels):
        ax = fig.add_subplot(1, 3, k + 1, projection="3d")
        draw_surface(ax, v, t, colours, 25, -60, edges)
        ax.set_title(title)
    q = stats["result"]["quality"]
    fig.suptitle("%s: %d tetrahedra, min mean ratio %.3f, mean %.3f" %
                 (os.path.basename(surface), q["tetrahedra"], q["min_mean_ratio"], q["mean_mean_ratio"]))
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, "box_meccano.png"), dpi=60)
    plt.close(fig)


def adaptive_figure(surface):
    """Cross-sections through the refined region, before and after five refinements, by level."""
    import meshio
    with tempfile.TemporaryDirectory() as work:
        subprocess.run([ADAPTIVE, surface, work], check=True, stdout=subprocess.DEVNULL)
        steps = [meshio.read(os.path.join(work, "step_%d.vtu" % k)) for k in (0, 5)]
    levels = [np.ravel(m.cell_data["level"][0]) for m in steps]
    # The refinement is around the input's vertex nearest to the centre of its bounding box, as the
    # example picks it: the plane through it across the first axis, seen within a sixth of the diagonal.
    surface_vertices = read_off(surface)[0]
    centre = (surface_vertices.min(0) + surface_vertices.max(0)) / 2
    top = surface_vertices[np.argmin(np.linalg.norm(surface_vertices - centre, axis=1))]
    window = np.linalg.norm(np.ptp(surface_vertices, axis=0)) / 6
    sections = []
    for m, level in zip(steps, levels):
        polygons, cut = cross_section(m.points, m.cells_dict["tetra"], 0, top[0] + 1e-4 * np.ptp(m.points[:, 0]))
        near = [k for k, polygon in enumerate(polygons) if np.abs(polygon - top[1:]).min(0).max() < window]
        sections.append(([polygons[k] for k in near], level[cut[near]]))
    low, high = min(l.min() for _, l in sections), max(l.max() for _, l in sections)
    fig, axes = plt.subplots(1, 2, figsize=(10, 5))
    for ax, m, (polygons, level), title in zip(axes, steps, sections, ["as built", "refined five times"]):
        collection = PolyCollection(polygons, array=level, cmap="viridis", edgecolors=(0, 0, 0, 0.4), linewidths=0.1)
        collection.set_clim(low, high)
        ax.add_collection(collection)
        ax.set_xlim(top[1] - window, top[1] + window)
        ax.set_ylim(top[2] - window, top[2] + window)
        ax.set_aspect("equal")
        ax.axis("off")
        ax.set_title("%s: %d tetrahedra" % (title, len(m.cells_dict["tetra"])))
    fig.colorbar(collection, ax=axes, shrink=0.7, label="bisection level")
    fig.savefig(os.path.join(FIG, "adaptive_refinement.png"), dpi=70)
    plt.close(fig)


def main():
    meshes = os.path.join(ROOT, "build", "data", "meshes")
    surface = sys.argv[1] if len(sys.argv) > 1 else os.path.join(meshes, "armadillo.off")
    elongated = sys.argv[2] if len(sys.argv) > 2 else os.path.join(meshes, "beam.off")
    os.makedirs(FIG, exist_ok=True)
    box_figure(elongated)
    adaptive_figure(surface)
    ((vertices, triangles, patches), (flat, flat_triangles), (mesh_vertices, boundary, references, tetrahedra),
     (cube_vertices, _, _, _), stats) = run(surface)

    # The solid seen with its second coordinate up (the armadillo stands on its feet along y).
    upright = lambda v: v[:, [0, 2, 1]] * np.array([1, -1, 1])
    vertices, mesh_vertices = upright(vertices), upright(mesh_vertices)
    colours = PATCH_COLOURS[patches - 1]
    views = [(10, 100), (10, -80)]
    figure_of_views(os.path.join(FIG, "partition.png"), vertices, triangles, colours, views)
    figure_of_views(os.path.join(FIG, "face_maps.png"), flat, flat_triangles, colours, [(25, -60), (-25, 120)], edges=True)
    figure_of_views(os.path.join(FIG, "cube_mesh.png"), cube_vertices, boundary, PATCH_COLOURS[references - 1],
                    [(25, -60), (-25, 120)], edges=True)
    figure_of_views(os.path.join(FIG, "mesh_boundary.png"), mesh_vertices, boundary, PATCH_COLOURS[references - 1],
                    views, edges=True)

    # Cross-sections through the middle of the solid and of the cube, coloured by mean ratio.
    quality = mean_ratio(mesh_vertices[tetrahedra])
    fig, axes = plt.subplots(1, 2, figsize=(10, 5))
    for ax, (points, title) in zip(axes, [(mesh_vertices, "the mesh of the solid"), (cube_vertices, "its parameterization in the cube")]):
        axis = 1
        # Just off the middle: the cube mesh has whole faces in the middle plane.
        level = points[:, axis].min() + 0.5003 * (points[:, axis].max() - points[:, axis].min())
        polygons, cut = cross_section(points, tetrahedra, axis, level)
        collection = PolyCollection(polygons, array=quality[cut], cmap="viridis", edgecolors=(0, 0, 0, 0.3),
                                    linewidths=0.1)
        collection.set_clim(0, 1)
        ax.add_collection(collection)
        ax.autoscale()
        ax.set_aspect("equal")
        ax.axis("off")
        ax.set_title("cross-section of " + title)
    fig.colorbar(collection, ax=axes, shrink=0.7, label="mean ratio")
    fig.savefig(os.path.join(FIG, "cross_section.png"), dpi=70)
    plt.close(fig)

    # The quality histogram of the final mesh.
    histogram = stats["result"]["quality"]["histogram_0_05"]
    fig, ax = plt.subplots(figsize=(6, 3))
    ax.bar(np.arange(20) * 0.05 + 0.025, histogram, width=0.045, color="#3b75af")
    q = stats["result"]["quality"]
    ax.set_xlabel("mean ratio")
    ax.set_ylabel("tetrahedra")
    ax.set_title("%d tetrahedra: min %.3f, mean %.3f" % (q["tetrahedra"], q["min_mean_ratio"], q["mean_mean_ratio"]))
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, "quality_histogram.png"), dpi=70)
    plt.close(fig)


if __name__ == "__main__":
    main()
