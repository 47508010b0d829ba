"""wfc.compress_gltf: a glTF with its triangle primitives as wfc streams, the same bytes as the
CLI's `wfc gltf` for the same file and options, and streams that decode to the primitive."""

import json
import struct
import subprocess

import numpy as np
import pytest

import wfc
from meshes import ALL


def _glb_json(data: bytes) -> dict:
    assert data[:4] == b"glTF"
    (length,) = struct.unpack_from("<I", data, 12)
    return json.loads(data[20:20 + length])


@pytest.fixture(scope="module")
def glb_file(tmp_path_factory):
    v, f = next(iter(ALL.values()))()
    path = tmp_path_factory.mktemp("gltf") / "mesh.glb"
    wfc.save(path, wfc.Mesh(v, f))  # wfc's GLB writer: one TRIANGLES primitive
    return path, v, f


def test_compress_gltf_makes_a_wfc_primitive_that_decodes_to_the_mesh(glb_file):
    path, v, f = glb_file
    out, report = wfc.compress_gltf(path, lossless=True, verify=True)
    assert [r.compressed for r in report] == [True]
    assert report[0].vertices == len(v) and report[0].triangles == len(f)
    doc = _glb_json(out)
    assert doc["extensionsRequired"] == ["WFC_mesh_compression"]
    ext = doc["meshes"][0]["primitives"][0]["extensions"]["WFC_mesh_compression"]
    view = doc["bufferViews"][ext["bufferView"]]
    (json_length,) = struct.unpack_from("<I", out, 12)
    bin_start = 20 + json_length + 8
    stream = out[bin_start + view.get("byteOffset", 0):bin_start + view.get("byteOffset", 0) + view["byteLength"]]
    m = wfc.decode(stream)
    # Lossless: the same triangles (rotated to their smallest corner), positions bit for bit.
    def triangles(vertices, faces):
        rows = [tuple(map(tuple, vertices[t])) for t in faces]
        return sorted(min(r[k:] + r[:k] for k in range(3)) for r in rows)
    assert triangles(m.vertices, m.faces) == triangles(v, f)


def test_compress_gltf_gives_the_cli_bytes(glb_file, tmp_path, wfc_cli):
    path, _, _ = glb_file
    for kwargs, flags in [({}, []), ({"quantization_bits": 11, "level": 3}, ["-q", "11", "--level", "3"]),
                          ({"lossless": True, "fallback": True}, ["--lossless", "--fallback"])]:
        out, _ = wfc.compress_gltf(path, **kwargs)
        cli_out = tmp_path / "cli.glb"
        subprocess.run([wfc_cli, "gltf", "-i", str(path), "-o", str(cli_out), "--quiet", *flags], check=True)
        assert out == cli_out.read_bytes(), kwargs


def test_compress_gltf_from_bytes_and_to_gltf_json(glb_file):
    path, _, _ = glb_file
    out, _ = wfc.compress_gltf(path.read_bytes(), output="gltf")
    doc = json.loads(out)
    assert doc["buffers"][0]["uri"].startswith("data:application/octet-stream;base64,")


def test_compress_gltf_errors_are_wfc_errors(tmp_path):
    with pytest.raises(wfc.MalformedFile):
        wfc.compress_gltf(b"glTF not really")
    with pytest.raises(wfc.InvalidArgument):
        wfc.compress_gltf(b"{}", output="obj")

