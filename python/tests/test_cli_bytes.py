"""wfc.encode gives the same bytes as `wfc encode` of the CLI built from the same tree, for the
same mesh and options; wfc.info and wfc.check give what `wfc info --json` and `wfc check --json`
print."""

import json
import subprocess

import numpy as np
import pytest

import wfc
from meshes import ALL, attributed_ply

# (keyword arguments of wfc.encode, the CLI's flags)
OPTIONS = [
    ({}, []),
    ({"quantization_bits": 11}, ["-q", "11"]),
    ({"quantization_bits": 8, "level": 3, "keep_order": True}, ["-q", "8", "--level", "3", "--keep-order"]),
    ({"level": 0}, ["--level", "0"]),
    ({"level": 10}, ["--level", "10"]),
    ({"lossless": True}, ["--lossless"]),
    ({"lossless": True, "keep_order": True, "level": 9}, ["--lossless", "--keep-order", "--level", "9"]),
    ({"reconstruction": "paper"}, ["--reconstruct=paper"]),
    ({"grid": (-4.25, -3.5, -9.125, 0.0007)}, ["--grid", "-4.25,-3.5,-9.125,0.0007"]),
    ({"grid": (0.1, 0.2, 0.3, 1 / 3)}, ["--grid", f"{0.1!r},{0.2!r},{0.3!r},{1 / 3!r}"]),
]


@pytest.fixture(scope="module")
def mesh_files(tmp_path_factory):
    d = tmp_path_factory.mktemp("cli-meshes")
    files = {}
    for name, make in ALL.items():
        v, f = make()
        path = d / f"{name}.ply"
        wfc.save(path, wfc.Mesh(v, f))
        back = wfc.load(path)  # the CLI reads exactly these arrays
        assert np.array_equal(back.vertices, v) and np.array_equal(back.faces, f)
        files[name] = (path, v, f)
    return files


@pytest.mark.parametrize("name", sorted(ALL))
@pytest.mark.parametrize("options, flags", OPTIONS, ids=lambda x: " ".join(x) if isinstance(x, list) else None)
def test_encode_gives_the_cli_bytes(wfc_cli, mesh_files, tmp_path, name, options, flags):
    path, v, f = mesh_files[name]
    out = tmp_path / "cli.wfc"
    subprocess.run([wfc_cli, "encode", "-i", str(path), "-o", str(out), "--quiet", *flags], check=True)
    assert wfc.encode(v, f, **options) == out.read_bytes()


def test_encode_of_the_largest_mesh_gives_the_cli_bytes(wfc_cli, tmp_path):
    v, f = ALL["torus"](256, 128)  # 65536 faces
    path, out = tmp_path / "big.obj", tmp_path / "big.wfc"
    wfc.save(path, wfc.Mesh(v, f))
    subprocess.run([wfc_cli, "encode", "-i", str(path), "-o", str(out), "--quiet"], check=True)
    assert wfc.encode(v.astype(np.float64), f.astype(np.int64)) == out.read_bytes()


def test_cli_decodes_what_python_encodes(wfc_cli, tmp_path):
    v, f = ALL["nonmanifold"]()
    wfc.save(tmp_path / "m.wfc", wfc.Mesh(v, f), keep_order=True, lossless=True)
    subprocess.run([wfc_cli, "decode", "-i", str(tmp_path / "m.wfc"), "-o", str(tmp_path / "m.ply")], check=True)
    back = wfc.load(tmp_path / "m.ply")
    assert np.array_equal(back.vertices, v) and np.array_equal(back.faces, f)


def test_info_matches_the_cli_json(wfc_cli, mesh_files, tmp_path):
    path, v, f = mesh_files["nonmanifold"]
    wfc.save(tmp_path / "m.wfc", wfc.Mesh(v, f), quantization_bits=12)
    cli = json.loads(subprocess.run([wfc_cli, "info", "-i", str(tmp_path / "m.wfc"), "--json"], check=True,
                                    capture_output=True, text=True).stdout)
    i = wfc.info(tmp_path / "m.wfc")
    assert (i.format_version, i.keep_order, i.lossless, i.quantization_bits, i.reconstruction) == (
        cli["format_version"], cli["keep_order"], cli["lossless_positions"], cli["quantization_bits"],
        cli["reconstruction"])
    assert (i.vertex_count, i.triangle_count, i.edge_count, i.correction_count) == (
        cli["vertices"], cli["triangles"], cli["edges"], cli["corrections"])
    assert (i.header_bytes, i.total_bytes) == (cli["header_bytes"], cli["total_bytes"])
    assert i.grid_step == cli["grid_step"] and i.grid_origin == pytest.approx(cli["grid_origin"], rel=1e-8)
    assert {k: (s.stored_bytes, s.raw_bytes) for k, s in i.streams.items()} == {
        k: (s["bytes"], s["raw_bytes"]) for k, s in cli["streams"].items()}


@pytest.mark.parametrize("name", ["soup", "nonmanifold", "icosphere"])
@pytest.mark.parametrize("options, flags", [({}, []), ({"reconstruction": "paper"}, ["--reconstruct=paper"]),
                                            ({"lossless": True}, ["--lossless"])])
def test_check_matches_the_cli_json(wfc_cli, mesh_files, name, options, flags):
    path, v, f = mesh_files[name]
    cli = json.loads(subprocess.run([wfc_cli, "check", "-i", str(path), "--json", *flags], check=True,
                                    capture_output=True, text=True).stdout)
    report = wfc.check(v, f, **options).__dict__
    for key in ("file", "seconds"):
        cli.pop(key)
    report.pop("seconds")
    assert report == cli


# ---------------------------------------------------------------- attributes


ATTRIBUTE_OPTIONS = [
    ({}, []),
    ({"lossless": True}, ["--lossless"]),
    ({"lossless": True, "normal_bits": 10}, ["--lossless", "-qn", "10"]),
    ({"normal_bits": 12, "texcoord_bits": 8, "color_bits": 5, "generic_bits": 0, "keep_order": True},
     ["-qn", "12", "-qt", "8", "-qc", "5", "-qg", "0", "--keep-order"]),
]


@pytest.mark.parametrize("options, flags", ATTRIBUTE_OPTIONS, ids=lambda x: " ".join(x) if isinstance(x, list) else None)
def test_encode_of_a_ply_with_attributes_gives_the_cli_bytes(wfc_cli, tmp_path, options, flags):
    v, f = ALL["icosphere"](2)
    attributed_ply(tmp_path / "m.ply", v, f)
    m = wfc.load(tmp_path / "m.ply")
    if not m.attributes:
        pytest.skip("the mesh-file library (wfc::io) reads no vertex attributes yet: nothing to compare")
    subprocess.run([wfc_cli, "encode", "-i", str(tmp_path / "m.ply"), "-o", str(tmp_path / "cli.wfc"), "--quiet",
                    *flags], check=True, stderr=subprocess.DEVNULL)
    wfc.save(tmp_path / "py.wfc", m, **options)  # the attributes with the kinds the loader gave
    assert (tmp_path / "py.wfc").read_bytes() == (tmp_path / "cli.wfc").read_bytes()
    assert len(wfc.info(tmp_path / "py.wfc").attributes) == len(m.attributes)


def test_info_attributes_match_the_cli_json(wfc_cli, tmp_path):
    v, f = ALL["torus"]()
    rng = np.random.default_rng(0)
    attributes = {"normal": v / np.linalg.norm(v, axis=1, keepdims=True), "uv": rng.random((len(v), 2)),
                  "color": rng.integers(0, 256, (len(v), 4), dtype=np.uint8), "w": rng.random(len(v)),
                  "id": np.arange(len(v), dtype=np.uint32),
                  "vertex_normal": wfc.Attribute(-v / np.linalg.norm(v, axis=1, keepdims=True), "normal")}
    wfc.save(tmp_path / "m.wfc", wfc.Mesh(v, f), attributes=attributes, texcoord_bits=12, generic_bits=0)
    cli = json.loads(subprocess.run([wfc_cli, "info", "-i", str(tmp_path / "m.wfc"), "--json"], check=True,
                                    capture_output=True, text=True).stdout)
    got = [a._asdict() for a in wfc.info(tmp_path / "m.wfc").attributes]
    for a in cli["attributes"]:
        a.pop("bits_per_vertex")
    assert got == cli["attributes"]
    assert [a["coding"] for a in got] == ["octahedral", "grid", "integer", "raw", "integer", "octahedral"]


def test_cli_decodes_the_attributes_python_encodes(wfc_cli, tmp_path):
    v, f = ALL["icosphere"](2)
    attributes = {"normal": v / np.linalg.norm(v, axis=1, keepdims=True),
                  "color": np.full((len(v), 4), 9, np.uint8)}
    wfc.save(tmp_path / "m.wfc", wfc.Mesh(v, f), attributes=attributes, keep_order=True, lossless=True)
    subprocess.run([wfc_cli, "decode", "-i", str(tmp_path / "m.wfc"), "-o", str(tmp_path / "m.ply")], check=True)
    back = wfc.load(tmp_path / "m.ply")
    assert np.array_equal(back.vertices, v) and np.array_equal(back.faces, f)
    if not back.attributes:
        pytest.skip("the mesh-file library (wfc::io) writes or reads no vertex attributes yet")
    assert back.attribute_kinds == {"normal": "normal", "color": "color"}
    for name, x in attributes.items():
        assert np.array_equal(back.attributes[name], x), name


def test_weld_gives_the_cli_bytes_and_merges_a_soup(wfc_cli, tmp_path):
    v, f = ALL["torus"]()
    soup_v, soup_f = v[f.reshape(-1)], np.arange(f.size, dtype=np.uint32).reshape(-1, 3)  # 3 copies a face
    path, out = tmp_path / "soup.ply", tmp_path / "cli.wfc"
    wfc.save(path, wfc.Mesh(soup_v, soup_f))
    subprocess.run([wfc_cli, "encode", "-i", str(path), "-o", str(out), "--quiet", "--weld"], check=True)
    welded = wfc.encode(soup_v, soup_f, weld=True)
    assert welded == out.read_bytes()
    assert len(welded) < len(wfc.encode(soup_v, soup_f)) / 2
    back = wfc.decode(welded)
    assert back.vertex_count == len(v) and back.face_count == len(f)
    # Without weld every copy is kept; save passes the option on.
    assert wfc.decode(wfc.encode(soup_v, soup_f)).vertex_count == len(soup_v)
    wfc.save(tmp_path / "w.wfc", wfc.Mesh(soup_v, soup_f), weld=True)
    assert (tmp_path / "w.wfc").read_bytes() == welded
