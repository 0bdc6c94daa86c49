#!/usr/bin/python3
# read_back_outputs.py DIR NAME INPUT
# Reads the mesh files meccano_mesh_3 wrote in DIR (NAME.mesh, .vtu, .msh, .node/.ele/.face, and its
# report NAME.json) back with the programs finite element users have: Gmsh's own reader (python3-gmsh)
# and meshio. Every reader must find the report's counts, the same points and the same tetrahedra;
# Gmsh six boundary physical groups, one per cube face, and the solid. The boundary correspondence
# NAME.csv must put every boundary vertex within 1e-9 of the diagonal of its point on the INPUT
# file's triangle. Exits 1 on a difference.
import json
import os
import sys

import gmsh
import meshio
import numpy as np

directory, name, input_file = sys.argv[1], sys.argv[2], sys.argv[3]
path = lambda extension: os.path.join(directory, name + extension)
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


report = json.load(open(path(".json")))["result"]
vertices, tetrahedra, triangles = report["vertices"], report["tetrahedra"], report["boundary_triangles"]

# Gmsh: nodes, elements by type, and the physical groups with their names.
gmsh.initialize(["-nopopup"])
gmsh.option.setNumber("General.Terminal", 0)
gmsh.open(path(".msh"))
node_tags, _, _ = gmsh.model.mesh.getNodes()
check(len(node_tags) == vertices, f"gmsh: {len(node_tags)} nodes, the report {vertices}")
check(len(gmsh.model.mesh.getElementsByType(4)[0]) == tetrahedra, "gmsh: tetrahedra count")
check(len(gmsh.model.mesh.getElementsByType(2)[0]) == triangles, "gmsh: boundary triangle count")
surfaces = gmsh.model.getPhysicalGroups(2)
names = sorted(gmsh.model.getPhysicalName(2, tag) for _, tag in surfaces)
check(len(surfaces) == 6, f"gmsh: {len(surfaces)} boundary physical groups, not 6")
check(names == sorted("cube face " + f for f in ["+X", "-X", "+Y", "-Y", "+Z", "-Z"]), f"gmsh: names {names}")
per_face = [len(gmsh.model.mesh.getElements(2, tag)[1][0]) for _, tag in surfaces]
check(sum(per_face) == triangles and min(per_face) > 0, f"gmsh: triangles per cube face {per_face}")
check([gmsh.model.getPhysicalName(3, tag) for _, tag in gmsh.model.getPhysicalGroups(3)] == ["solid"], "gmsh: the solid")
gmsh.finalize()

# meshio on every format: the same points and tetrahedra (the same order: one soup written four ways).
reference = None
for extension in [".mesh", ".vtu", ".msh", ".node"]:
    mesh = meshio.read(path(extension))
    tetra = np.concatenate([c.data for c in mesh.cells if c.type == "tetra"])
    triangle_blocks = [c.data for c in mesh.cells if c.type == "triangle"]
    check(len(mesh.points) == vertices, f"meshio {extension}: {len(mesh.points)} points")
    check(len(tetra) == tetrahedra, f"meshio {extension}: {len(tetra)} tetrahedra")
    if extension in (".mesh", ".msh"):
        check(sum(len(b) for b in triangle_blocks) == triangles, f"meshio {extension}: boundary triangles")
    if reference is None:
        reference = (mesh.points, tetra)
    else:
        check(np.array_equal(mesh.points, reference[0]), f"meshio {extension}: other points than the .mesh")
        check(np.array_equal(tetra, reference[1]), f"meshio {extension}: other tetrahedra than the .mesh")

# Positive volumes, as every one of these formats expects.
p, t = reference
volumes = np.einsum("ij,ij->i", np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]]), p[t[:, 3]] - p[t[:, 0]])
check(bool(np.all(volumes > 0)), f"{int(np.sum(volumes <= 0))} tetrahedra of non-positive volume")

# TetGen's .face: one line per boundary triangle, the markers the cube faces 1..6.
with open(path(".face")) as f:
    count, markers = (int(x) for x in f.readline().split())
    faces = np.loadtxt(f, dtype=np.int64, ndmin=2)
check(count == triangles and markers == 1 and faces.shape == (triangles, 5), ".face: header or shape")
check(sorted(set(faces[:, 4].tolist())) == [1, 2, 3, 4, 5, 6], ".face: the markers are not the cube faces 1..6")
check(int(faces[:, 1:4].min()) >= 1 and int(faces[:, 1:4].max()) <= vertices, ".face: node numbers")

# The correspondence: every boundary vertex once, on its input triangle (the file's own numbering).
surface = meshio.read(input_file)
input_points, input_triangles = surface.points, surface.cells_dict["triangle"]
rows = np.loadtxt(path(".csv"), delimiter=",", skiprows=1, ndmin=2)
vertex, triangle, corners, weights = rows[:, 0].astype(np.int64), rows[:, 1].astype(np.int64), rows[:, 2:5].astype(np.int64), rows[:, 5:8]
boundary = np.unique(np.concatenate([c.data for c in meshio.read(path(".mesh")).cells if c.type == "triangle"]))
check(np.array_equal(np.sort(vertex), boundary), f"csv: {len(vertex)} rows, {len(boundary)} boundary vertices")
check(bool(np.all(np.sort(corners, axis=1) == np.sort(input_triangles[triangle], axis=1))), "csv: other vertices than the triangle's")
check(bool(np.all(weights >= -1e-12)) and bool(np.allclose(weights.sum(axis=1), 1., atol=1e-12)), "csv: not barycentric")
diagonal = np.linalg.norm(input_points.max(axis=0) - input_points.min(axis=0))
located = np.einsum("ij,ijk->ik", weights, input_points[corners])
gap = float(np.abs(located - p[vertex]).max()) / diagonal
check(gap <= 1e-9, f"csv: a boundary vertex {gap:.3g} of the diagonal from its located point")

for f in failures:
    print("FAILED:", f)
print(f"{name}: {vertices} vertices, {tetrahedra} tetrahedra, {triangles} boundary triangles; "
      f"correspondence within {gap:.3g} of the diagonal; {len(failures)} failures")
sys.exit(1 if failures else 0)
