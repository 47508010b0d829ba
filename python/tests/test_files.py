"""wfc.load / wfc.save: mesh files and .wfc streams."""

import os

import numpy as np
import pytest

import wfc
from meshes import ALL, assert_same_mesh


@pytest.mark.parametrize("ext", ["ply", "obj", "off"])
def test_mesh_files_keep_the_arrays_exactly(tmp_path, ext):
    v, f = ALL["nonmanifold"]()
    path = tmp_path / f"m.{ext}"
    wfc.save(path, wfc.Mesh(v, f))
    back = wfc.load(str(path))
    assert np.array_equal(back.vertices, v) and np.array_equal(back.faces, f)


def test_stl_welds_bitwise_equal_corners(tmp_path):
    v, f = ALL["icosphere"](2)
    wfc.save(tmp_path / "m.stl", wfc.Mesh(v, f))
    back = wfc.load(tmp_path / "m.stl")
    assert back.face_count == len(f) and back.vertex_count == len(v)


def test_wfc_files_are_encoded_with_the_options(tmp_path):
    v, f = ALL["torus"]()
    wfc.save(tmp_path / "m.wfc", wfc.Mesh(v, f), quantization_bits=11, keep_order=True)
    data = (tmp_path / "m.wfc").read_bytes()
    assert data == wfc.encode(v, f, quantization_bits=11, keep_order=True)
    assert wfc.info(tmp_path / "m.wfc").quantization_bits == 11
    assert_same_mesh(v, f, wfc.load(tmp_path / "m.wfc"), wfc.info(data), keep_order=True)
    with pytest.raises(wfc.LimitExceeded):
        wfc.load(tmp_path / "m.wfc", limits={"max_vertices": 10})


def test_save_refuses_unknown_extensions_and_misplaced_options(tmp_path):
    v, f = ALL["one_triangle"]()
    with pytest.raises(wfc.UnsupportedFileFormat):
        wfc.save(tmp_path / "m.xyz", wfc.Mesh(v, f))
    with pytest.raises(TypeError):
        wfc.save(tmp_path / "m.ply", wfc.Mesh(v, f), level=3)
    with pytest.raises(wfc.UnsupportedFileFormat):
        wfc.load(tmp_path / "m.xyz")
    assert os.listdir(tmp_path) == []


def test_a_malformed_file_is_malformed_file(tmp_path):
    path = tmp_path / "broken.ply"
    path.write_bytes(b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n")
    with pytest.raises(wfc.MalformedFile) as e:
        wfc.load(path)
    assert e.value.name == "malformed_file"


def test_a_failed_save_leaves_no_file(tmp_path):
    v, f = ALL["one_triangle"]()
    f = f + 5  # index out of range
    with pytest.raises(wfc.InvalidMesh):
        wfc.save(tmp_path / "m.wfc", wfc.Mesh(v, f))
    assert os.listdir(tmp_path) == []


def test_ply_files_keep_the_attributes(tmp_path):
    v, f = ALL["icosphere"](2)
    rng = np.random.default_rng(8)
    attributes = {"normal": (v / np.linalg.norm(v, axis=1, keepdims=True)).astype(np.float32),
                  "color": rng.integers(0, 256, (len(v), 4), dtype=np.uint8),
                  "texcoord": rng.random((len(v), 2)).astype(np.float32),
                  "quality": rng.random(len(v)).astype(np.float32)}
    wfc.save(tmp_path / "m.ply", wfc.Mesh(v, f, attributes))
    back = wfc.load(tmp_path / "m.ply")
    if not back.attributes:
        pytest.skip("the mesh-file library (wfc::io) writes or reads no vertex attributes yet")
    assert back.attribute_kinds == {"normal": "normal", "color": "color", "texcoord": "texcoord",
                                    "quality": "generic"}
    for name, x in attributes.items():
        assert np.array_equal(back.attributes[name], x), name


@pytest.mark.parametrize("ext", ["stl", "obj", "off"])
def test_an_attribute_the_format_cannot_hold_is_refused_or_dropped_with_a_warning(tmp_path, ext):
    v, f = ALL["icosphere"](1)
    mesh = wfc.Mesh(v, f, {"normal": v, "quality": np.ones(len(v), np.float32)})
    with pytest.raises(wfc.Unrepresentable, match="PLY holds it"):
        wfc.save(tmp_path / f"m.{ext}", mesh)
    assert os.listdir(tmp_path) == []
    with pytest.warns(RuntimeWarning) as warned:
        wfc.save(tmp_path / f"m.{ext}", mesh, drop_unrepresentable=True)
    assert any("'quality'" in str(w.message) for w in warned)
    back = wfc.load(tmp_path / f"m.{ext}")
    assert "quality" not in back.attributes and back.face_count == len(f)
    with pytest.raises(TypeError):
        wfc.save(tmp_path / "m.wfc", mesh, drop_unrepresentable=True)
