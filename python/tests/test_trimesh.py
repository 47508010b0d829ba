"""trimesh interoperability: process=False semantics, no merging, no reordering."""

import numpy as np
import pytest

import wfc
from meshes import ALL, assert_same_mesh

trimesh = pytest.importorskip("trimesh")


@pytest.mark.parametrize("name", ["torus", "grid_with_hole", "nonmanifold", "soup"])
@pytest.mark.parametrize("keep_order", [False, True])
def test_roundtrip_through_trimesh(name, keep_order):
    v, f = ALL[name]()
    tm = trimesh.Trimesh(vertices=v, faces=f, process=False)
    m = wfc.from_trimesh(tm)
    assert m.vertices.dtype == np.float32 and m.faces.dtype == np.uint32
    data = wfc.encode(m.vertices, m.faces, keep_order=keep_order)
    back = wfc.to_trimesh(wfc.decode(data))
    assert isinstance(back, trimesh.Trimesh)
    assert len(back.vertices) == len(v) and len(back.faces) == len(f)  # nothing merged or dropped
    assert_same_mesh(v, f, wfc.Mesh(np.asarray(back.vertices, np.float32), np.asarray(back.faces, np.uint32)),
                     wfc.info(data), keep_order=keep_order)


def test_to_trimesh_keeps_duplicate_vertices_and_faces():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 0]], dtype=np.float32)  # vertex 3 repeats vertex 0
    f = np.array([[0, 1, 2], [3, 1, 2], [0, 1, 2]], dtype=np.uint32)
    tm = wfc.to_trimesh(wfc.decode(wfc.encode(v, f, keep_order=True, lossless=True)))
    assert np.array_equal(np.asarray(tm.vertices, np.float32), v) and np.array_equal(tm.faces, f)


def test_save_takes_a_trimesh(tmp_path):
    v, f = ALL["icosphere"](2)
    tm = trimesh.Trimesh(vertices=v, faces=f, process=False)
    wfc.save(tmp_path / "m.wfc", tm, keep_order=True, lossless=True)
    back = wfc.load(tmp_path / "m.wfc")
    assert np.array_equal(back.vertices, v) and np.array_equal(back.faces, f)
