# Tests of the Python module `meccano` (run by ctest with PYTHONPATH at build/python and
# MECCANO_DATA_DIR at CGAL's meshes).
import os
import threading
import time

import meshio
import numpy as np
import pytest

import meccano

DATA = os.environ["MECCANO_DATA_DIR"]


def volumes(points, tetrahedra):
    a, b, c, d = (points[tetrahedra[:, k]] for k in range(4))
    return np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a)


@pytest.fixture(scope="module")
def bear():
    return meccano.mesh_file(os.path.join(DATA, "bear_bis.off"), relative_tolerance=0.003, threads=2)


def test_mesh_file_gives_a_valid_mesh_and_every_array(bear):
    m, stats = bear, bear["stats"]
    n, t, k = stats["vertices"], stats["tetrahedra"], stats["boundary_triangles"]
    assert stats["status"] == "success" and t > 1000
    assert m["points"].shape == (n, 3) and m["points"].dtype == np.float64
    assert m["tetrahedra"].shape == (t, 4) and m["tetrahedra"].dtype == np.int64
    assert m["cube_points"].shape == (n, 3)
    assert m["boundary_faces"].shape == (k, 3) and m["boundary_patches"].shape == (k,)
    assert m["quality"].shape == (t,)
    assert m["surface_triangle"].shape == (n,) and m["barycentric"].shape == (n, 3)
    assert m["tetrahedra"].min() == 0 and m["tetrahedra"].max() == n - 1
    # Zero inverted tetrahedra, by the volumes and by the quality.
    assert np.all(volumes(m["points"], m["tetrahedra"]) > 0)
    assert m["quality"].min() > 0 and m["quality"].max() <= 1 + 1e-12
    assert abs(m["quality"].min() - stats["quality"]["min_mean_ratio"]) < 1e-12
    assert np.all(m["cube_points"] >= -1e-12) and np.all(m["cube_points"] <= 1 + 1e-12)
    assert sorted(set(m["boundary_patches"].tolist())) == [1, 2, 3, 4, 5, 6]


def test_boundary_correspondence_puts_each_boundary_vertex_on_its_triangle(bear):
    m = bear
    boundary = np.unique(m["boundary_faces"])
    located = np.flatnonzero(m["surface_triangle"] >= 0)
    assert np.array_equal(located, boundary)
    corners = m["surface_triangles"][m["surface_triangle"][boundary]]
    w = m["barycentric"][boundary]
    assert np.all(w >= -1e-12) and np.allclose(w.sum(axis=1), 1, atol=1e-12)
    p = np.einsum("ij,ijk->ik", w, m["surface_points"][corners])
    diagonal = np.linalg.norm(np.ptp(m["surface_points"], axis=0))
    assert np.abs(p - m["points"][boundary]).max() <= 1e-9 * diagonal


def test_round_trip_through_meshio(bear, tmp_path):
    mesh = meshio.Mesh(bear["points"], [("tetra", bear["tetrahedra"]), ("triangle", bear["boundary_faces"])])
    for extension in ["vtu", "msh", "mesh"]:
        path = str(tmp_path / ("bear." + extension))
        meshio.write(path, mesh, **({"file_format": "gmsh22"} if extension == "msh" else {}))
        back = meshio.read(path)
        assert np.array_equal(back.points, bear["points"]), extension
        assert np.array_equal(back.cells_dict["tetra"], bear["tetrahedra"]), extension


def test_mesh_from_arrays_matches_the_file():
    surface = meshio.read(os.path.join(DATA, "sphere.off"))
    from_arrays = meccano.mesh(surface.points, surface.cells_dict["triangle"], relative_tolerance=0.003)
    from_file = meccano.mesh_file(os.path.join(DATA, "sphere.off"), relative_tolerance=0.003)
    assert np.array_equal(from_arrays["points"], from_file["points"])
    assert np.array_equal(from_arrays["tetrahedra"], from_file["tetrahedra"])


def longest_edges(points, tetrahedra):
    pairs = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]
    return np.max([np.linalg.norm(points[tetrahedra[:, i]] - points[tetrahedra[:, j]], axis=1) for i, j in pairs], axis=0)


def test_size_bounds_every_edge_and_keeps_the_tolerance(bear):
    # Half the longest edge of the mesh without a size: every edge within it, and more tetrahedra.
    h = 0.5 * longest_edges(bear["points"], bear["tetrahedra"]).max()
    sized = meccano.mesh_file(os.path.join(DATA, "bear_bis.off"), relative_tolerance=0.003, threads=2, size=h)
    assert longest_edges(sized["points"], sized["tetrahedra"]).max() <= h * (1 + 1e-12)
    assert sized["stats"]["tetrahedra"] > bear["stats"]["tetrahedra"]
    assert np.all(volumes(sized["points"], sized["tetrahedra"]) > 0)
    refinement = sized["stats"]["refinement"]
    assert refinement["max_error"] <= refinement["tolerance"]
    for size in (0.0, -1.0, float("inf"), float("nan")):
        with pytest.raises(ValueError):
            meccano.mesh_file(os.path.join(DATA, "bear_bis.off"), size=size)


def test_bad_inputs_raise_the_documented_error():
    # A tetrahedron's surface with a face missing: not closed.
    vertices = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
    with pytest.raises(meccano.MeccanoError) as error:
        meccano.mesh(vertices, np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2]]))
    assert error.value.code == "not_closed" and "border edges" in str(error.value)
    with pytest.raises(meccano.MeccanoError) as error:
        meccano.mesh_file(os.path.join(DATA, "knot1.off"))
    assert error.value.code == "nonzero_genus" and "genus 1" in str(error.value)
    with pytest.raises(meccano.MeccanoError) as error:
        meccano.mesh_file("/nonexistent/surface.off")
    assert error.value.code == "unreadable_input"
    with pytest.raises(IndexError):
        meccano.mesh(vertices, np.array([[0, 1, 7]]))
    with pytest.raises(ValueError):
        meccano.mesh(vertices[:, :2], np.array([[0, 1, 2]]))


def test_a_tangled_run_is_retried_at_a_tighter_tolerance():
    # With no optimizer work the relocation's tangles stay: tried at the tolerance, then at 0.8 of it (or
    # at the factor asked); a factor of 1 is refused.
    for retries in (0, 1):
        with pytest.raises(meccano.MeccanoError) as error:
            meccano.mesh_file(os.path.join(DATA, "sphere.off"), max_work=0, tolerance_retries=retries)
        assert error.value.code == "inverted_tetrahedra"
        assert ("at 0.8 of the tolerance: inverted_tetrahedra" in str(error.value)) == (retries == 1), str(error.value)
    with pytest.raises(meccano.MeccanoError) as error:
        meccano.mesh_file(os.path.join(DATA, "sphere.off"), max_work=0, tolerance_retries=1, retry_tolerance_factor=0.5)
    assert "at 0.5 of the tolerance: inverted_tetrahedra" in str(error.value), str(error.value)
    with pytest.raises(meccano.MeccanoError) as error:
        meccano.mesh_file(os.path.join(DATA, "sphere.off"), retry_tolerance_factor=1.0)
    assert error.value.code == "invalid_parameter", str(error.value)


def test_the_quality_refinement_rounds_are_an_option():
    # sphere.off's mesh is above retry_quality: no round, its minimum in the report; a negative number
    # of rounds is refused.
    surface = os.path.join(DATA, "sphere.off")
    stats = meccano.mesh_file(surface, quality_refinement_rounds=3)["stats"]
    report, minimum = stats["quality_refinement"], stats["quality"]["min_mean_ratio"]
    assert minimum >= 0.15 and report["rounds"] == 0 and report["refined_tetrahedra"] == 0
    assert abs(report["min_quality_before"] - minimum) < 1e-9 and report["min_quality_after"] == report["min_quality_before"]
    with pytest.raises(meccano.MeccanoError) as error:
        meccano.mesh_file(surface, quality_refinement_rounds=-1)
    assert error.value.code == "invalid_parameter" and "quality_refinement_rounds" in str(error.value)


def test_the_interpreter_runs_while_meshing():
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(1)
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    start = len(ticks)
    meccano.mesh_file(os.path.join(DATA, "bear_bis.off"), relative_tolerance=0.002)
    during = len(ticks) - start
    done.set()
    counter.join()
    assert during > 50, "the GIL was held while meshing"


def test_untangle_repairs_a_tangled_mesh(bear):
    points, tetrahedra = bear["points"].copy(), bear["tetrahedra"]
    fixed = np.zeros(len(points), dtype=bool)
    fixed[np.unique(bear["boundary_faces"])] = True
    inner = np.flatnonzero(~fixed)
    rng = np.random.default_rng(3)
    edge = np.cbrt(np.abs(volumes(points, tetrahedra)).mean())
    points[inner] += rng.uniform(-0.3 * edge, 0.3 * edge, size=(len(inner), 3))
    assert np.sum(volumes(points, tetrahedra) <= 0) > 0
    moved, report = meccano.untangle(points, tetrahedra, fixed)
    assert report["inverted_before"] > 0 and report["inverted_after"] == 0
    assert np.all(volumes(moved, tetrahedra) > 0)
    assert np.array_equal(moved[fixed], points[fixed])
