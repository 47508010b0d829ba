"""Vertex attributes (format-spec 16) through the Python API: each kind and type round trips
within its coding's error (16.6), integers and bits-0 values bit for bit, the values move with
their vertex, wrong input is refused with a message that names the attribute, and the golden
streams decode to their .attributes files."""

import math
from pathlib import Path

import numpy as np
import pytest

import wfc
from meshes import ALL

GOLDEN = Path(__file__).resolve().parents[2] / "tests" / "golden" / "must-decode"
TYPES = [np.float32, np.int8, np.uint8, np.int16, np.uint16, np.int32, np.uint32]


def unit(x):
    x = np.asarray(x, dtype=np.float64)
    return (x / np.linalg.norm(x, axis=1, keepdims=True)).astype(np.float32)


def labelled(v):
    """Each vertex's input index as an exact attribute: the decoded labels say which input
    vertex each decoded vertex is, whatever the canonical order."""
    return {"label": np.arange(len(v), dtype=np.uint32)}


def encode_decode(v, f, attributes, **options):
    attributes = {**labelled(v), **attributes}
    data = wfc.encode(v, f, attributes=attributes, **options)
    m = wfc.decode(data)
    order = m.attributes["label"].astype(np.int64)
    assert sorted(order.tolist()) == list(range(len(v)))
    return m, order, wfc.info(data)


def values_of(rng, dtype, shape):
    if np.dtype(dtype).kind == "f":
        return rng.uniform(-3, 5, size=shape).astype(dtype)
    info = np.iinfo(dtype)
    a = rng.integers(info.min, int(info.max) + 1, size=shape, dtype=np.int64).astype(dtype)
    a.reshape(-1)[:2] = (info.min, info.max)  # the type's extremes come back too
    return a


def grid_tolerance(x, bits):
    """16.6: half a step of the attribute's grid, plus half an ulp of the decoded float32."""
    x = x.reshape(len(x), -1).astype(np.float64)
    extent = float((x.max(axis=0) - x.min(axis=0)).max()) if len(x) else 0.0
    step = extent / (2 ** bits - 1) if extent > 0 else 1.0
    return step / 2 * (1 + 1e-9) + np.spacing(np.abs(x).astype(np.float32)).astype(np.float64) / 2


def angles(a, b):
    a, b = a.astype(np.float64), b.astype(np.float64)
    return np.arctan2(np.linalg.norm(np.cross(a, b), axis=1), np.einsum("ij,ij->i", a, b))


# ---------------------------------------------------------------- round trips


@pytest.mark.parametrize("dtype", TYPES, ids=lambda t: np.dtype(t).name)
@pytest.mark.parametrize("k", [1, 2, 3, 4])
def test_every_type_and_width_roundtrips(dtype, k):
    v, f = ALL["grid_with_hole"]()
    rng = np.random.default_rng(k)
    x = values_of(rng, dtype, (len(v),) if k == 1 else (len(v), k))
    m, order, info = encode_decode(v, f, {"value": x})
    got = m.attributes["value"]
    assert got.dtype == np.dtype(dtype) and got.shape == x.shape and got.flags.c_contiguous
    assert m.attribute_kinds == {"label": "generic", "value": "generic"}
    a = info.attributes[1]
    assert (a.name, a.kind, a.type, a.components) == ("value", "generic", np.dtype(dtype).name, k)
    if np.dtype(dtype).kind == "f":
        assert (a.coding, a.bits) == ("grid", 8)
        assert np.all(np.abs(got.astype(np.float64) - x[order]).reshape(len(v), -1)
                      <= grid_tolerance(x, 8)[order])
    else:  # integer coding for a range below 2^31 (16.2), else raw
        assert a.coding == ("integer" if int(x.max()) - int(x.min()) < 2 ** 31 else "raw")
        assert np.array_equal(got, x[order])


@pytest.mark.parametrize("name", ["torus", "icosphere", "nonmanifold", "soup"])
@pytest.mark.parametrize("bits", [2, 4, 8, 12, 16])
def test_normals_come_back_within_five_over_two_to_the_bits_radians(name, bits):
    v, f = ALL[name]()
    rng = np.random.default_rng(bits)
    n = unit(v - v.mean(axis=0)) if name in ("torus", "icosphere") else unit(rng.normal(size=(len(v), 3)))
    m, order, info = encode_decode(v, f, {"normal": n}, normal_bits=bits)
    assert (info.attributes[1].coding, info.attributes[1].bits) == ("octahedral", bits)
    got = m.attributes["normal"]
    assert got.dtype == np.float32 and got.shape == (len(v), 3)
    assert np.all(angles(got, n[order]) <= 5 / 2 ** bits)
    assert np.all(np.abs(np.linalg.norm(got.astype(np.float64), axis=1) - 1) <= 1e-6)


@pytest.mark.parametrize("kind_name, option", [("uv", "texcoord_bits"), ("color", "color_bits"),
                                               ("weight", "generic_bits")])
@pytest.mark.parametrize("bits", [1, 5, 10, 16])
def test_float_values_on_a_grid_come_back_within_half_a_step(kind_name, option, bits):
    v, f = ALL["torus"]()
    rng = np.random.default_rng(bits)
    x = rng.uniform(-2, 7, size=(len(v), 3)).astype(np.float32)
    m, order, info = encode_decode(v, f, {kind_name: x}, **{option: bits})
    assert (info.attributes[1].coding, info.attributes[1].bits) == ("grid", bits)
    assert np.all(np.abs(m.attributes[kind_name].astype(np.float64) - x[order]) <= grid_tolerance(x, bits)[order])


def test_default_bits_are_the_clis():
    v, f = ALL["icosphere"](2)
    rng = np.random.default_rng(0)
    attributes = {"normal": unit(v), "uv": rng.random((len(v), 2)), "color": rng.random((len(v), 3)),
                  "weight": rng.random(len(v))}
    bits = [(a.name, a.coding, a.bits) for a in wfc.info(wfc.encode(v, f, attributes=attributes)).attributes]
    assert bits == [("normal", "octahedral", 8), ("uv", "grid", 10), ("color", "grid", 8), ("weight", "grid", 8)]


@pytest.mark.parametrize("dtype", TYPES[1:], ids=lambda t: np.dtype(t).name)
def test_integers_are_exact_whatever_the_quantization(dtype):
    v, f = ALL["soup"]()
    x = values_of(np.random.default_rng(3), dtype, (len(v), 4))
    m, order, _ = encode_decode(v, f, {"color": x}, quantization_bits=4, color_bits=1)
    assert np.array_equal(m.attributes["color"], x[order])


def test_integers_wider_than_two_to_the_31_are_stored_raw_and_exact():
    v, f = ALL["one_triangle"]()
    x = np.array([0, 2 ** 32 - 1, 7], dtype=np.uint32)
    m, order, info = encode_decode(v, f, {"id": x})
    assert info.attributes[1].coding == "raw" and np.array_equal(m.attributes["id"], x[order])


def special_floats(n):
    """-0.0, subnormals, NaNs with payloads, infinities: what only bit-for-bit coding keeps."""
    bits = np.random.default_rng(5).integers(0, 2 ** 32, size=(n, 3), dtype=np.uint64).astype(np.uint32)
    bits.reshape(-1)[:6] = [0x80000000, 0x00000001, 0x7FC01234, 0xFF800000, 0x7F800000, 0x007FFFFF]
    return bits.view(np.float32)


@pytest.mark.parametrize("options", [{"lossless": True},
                                     {"normal_bits": 0, "texcoord_bits": 0, "color_bits": 0, "generic_bits": 0},
                                     {"lossless": True, "keep_order": True}],
                         ids=["lossless", "bits-0", "lossless-keep-order"])
def test_lossless_and_bits_0_keep_floats_bit_for_bit(options):
    v, f = ALL["nonmanifold"]()
    raw = special_floats(len(v))
    attributes = {"normal": unit(np.random.default_rng(1).normal(size=(len(v), 3))), "uv": raw[:, :2],
                  "color": raw, "weight": raw[:, 2].copy()}
    m, order, info = encode_decode(v, f, attributes, **options)
    assert all(a.coding in ("raw", "integer") for a in info.attributes)
    for name, x in attributes.items():
        assert m.attributes[name].tobytes() == np.ascontiguousarray(x[order]).tobytes(), name


def test_lossless_with_explicit_bits_still_quantizes_those_as_the_cli():
    v, f = ALL["icosphere"](2)
    info = wfc.info(wfc.encode(v, f, attributes={"normal": unit(v), "uv": v[:, :2]}, lossless=True, normal_bits=8))
    assert [(a.coding, a.bits) for a in info.attributes] == [("octahedral", 8), ("raw", 0)]


def test_keep_order_keeps_the_values_in_vertex_order():
    v, f = ALL["nonmanifold"]()
    rng = np.random.default_rng(2)
    x = rng.integers(-1000, 1000, size=(len(v), 2)).astype(np.int16)
    m = wfc.decode(wfc.encode(v, f, keep_order=True, attributes={"offset": x}))
    assert np.array_equal(m.faces, f) and np.array_equal(m.attributes["offset"], x)


def test_attributes_keep_their_order_and_kinds_from_names_or_the_wrapper():
    v, f = ALL["one_triangle"]()
    n = unit([[0, 0, 1]] * 3)
    attributes = {"Normals": n, "weight": [1, 2, 3], "uv1": np.zeros((3, 2)), "texcoord2": np.ones((3, 2)),
                  "colour": np.zeros((3, 3), np.uint8), "colors": np.zeros((3, 4), np.uint8),
                  "coloring": [4, 5, 6], "vertex_normal": wfc.Attribute(n, "normal"),
                  "normal": wfc.Attribute(np.ones((3, 2), np.float32), "generic")}
    m = wfc.decode(wfc.encode(v, f, attributes=attributes, keep_order=True))
    assert list(m.attributes) == list(attributes)
    assert m.attribute_kinds == {"Normals": "normal", "weight": "generic", "uv1": "texcoord",
                                 "texcoord2": "texcoord", "colour": "color", "colors": "color",
                                 "coloring": "generic", "vertex_normal": "normal", "normal": "generic"}
    # A decoded mesh's attributes, passed back with its kinds (as save does), give the same kinds.
    again = wfc.decode(wfc.encode(m.vertices, m.faces, keep_order=True, attributes=wfc._mesh_attributes(m)))
    assert again.attribute_kinds == m.attribute_kinds


@pytest.mark.parametrize("convert", [
    lambda x: x.astype(np.float64),
    lambda x: x.astype(">f4"),
    lambda x: np.asfortranarray(x),
    lambda x: np.repeat(x, 2, axis=0)[::2],
    lambda x: x[:, ::-1][:, ::-1],
    lambda x: x.tolist(),
], ids=["float64", "big-endian", "fortran", "strided-rows", "negative-strides", "lists"])
def test_any_float_array_like_gives_the_same_bytes(convert):
    v, f = ALL["grid_with_hole"]()
    x = np.random.default_rng(4).random((len(v), 2)).astype(np.float32)
    assert wfc.encode(v, f, attributes={"uv": convert(x)}) == wfc.encode(v, f, attributes={"uv": x})


@pytest.mark.parametrize("given, stored", [
    (np.array([-5, 0, 9], np.int64), np.int32),
    (np.array([0, 2 ** 31, 2 ** 32 - 1], np.int64), np.uint32),
    (np.array([1, 2, 3], np.uint64), np.uint32),
    (np.array([True, False, True]), np.uint8),
    (np.array([1, -2, 3], ">i2"), np.int16),
    (np.array([0.5, 1.5, -2.0], np.float16), np.float32),
    ([1, 2, 3], np.int32),  # numpy's default integer, int64
], ids=["int64", "int64-beyond-int32", "uint64", "bool", "big-endian-int16", "float16", "list"])
def test_types_the_format_lacks_are_converted_when_no_value_changes(given, stored):
    v, f = ALL["one_triangle"]()
    m = wfc.decode(wfc.encode(v, f, keep_order=True, lossless=True, attributes={"x": given}))
    got = m.attributes["x"]
    assert got.dtype == np.dtype(stored) and np.array_equal(got, np.asarray(given).astype(stored))


def test_one_component_comes_back_one_dimensional():
    v, f = ALL["one_triangle"]()
    x = np.array([1.0, 2.0, 3.0], np.float32)
    a = wfc.encode(v, f, attributes={"w": x}, keep_order=True)
    assert wfc.encode(v, f, attributes={"w": x.reshape(3, 1)}, keep_order=True) == a
    assert wfc.decode(a).attributes["w"].shape == (3,)


def test_decoded_attribute_arrays_are_writable_and_outlive_the_call():
    v, f = ALL["torus"]()
    x = np.arange(len(v) * 3, dtype=np.int32).reshape(-1, 3)
    m = wfc.decode(wfc.encode(v, f, keep_order=True, attributes={"x": x}))
    got = m.attributes.pop("x")
    del m
    got[0, 0] += 1  # writable, its memory still owned
    assert got.flags.writeable and got.flags.c_contiguous and got[0, 0] == 1 and np.array_equal(got[1:], x[1:])


def test_an_empty_mesh_carries_empty_attributes():
    m = wfc.decode(wfc.encode([], [], attributes={"normal": np.zeros((0, 3)), "id": np.zeros(0, np.uint16)}))
    assert m.attributes["normal"].shape == (0, 3) and m.attributes["id"].shape == (0,)
    assert m.attributes["id"].dtype == np.uint16


def test_names_that_are_not_utf8_come_back_as_they_were():
    v, f = ALL["one_triangle"]()
    name = b"caf\xe9 \xff".decode("utf-8", "surrogateescape")
    data = wfc.encode(v, f, attributes={name: [1, 2, 3], "é": [4, 5, 6]})
    assert list(wfc.decode(data).attributes) == [name, "é"]
    assert [a.name for a in wfc.info(data).attributes] == [name, "é"]


def test_repeated_names_in_a_stream_keep_every_attribute():
    one, two = np.zeros(3), np.ones(3)
    values, kinds = wfc._attributes_out([(b"w", "generic", one), (b"w", "color", two), (b"w.1", "generic", one)])
    assert list(values) == ["w", "w.1", "w.1.1"] and values["w.1"] is two and kinds["w.1"] == "color"


# ---------------------------------------------------------------- info, verify, files


def test_info_lists_the_attributes_and_their_bytes():
    v, f = ALL["icosphere"]()
    data = wfc.encode(v, f, attributes={"normal": unit(v), "color": np.full((len(v), 4), 200, np.uint8)})
    i = wfc.info(data)
    assert [(a.name, a.kind, a.type, a.components, a.coding) for a in i.attributes] == [
        ("normal", "normal", "float32", 3, "octahedral"), ("color", "color", "uint8", 4, "integer")]
    assert all(a.bytes > 0 for a in i.attributes)
    assert i.header_bytes + sum(s.stored_bytes for s in i.streams.values()) + sum(
        a.bytes for a in i.attributes) == i.total_bytes == len(data)
    assert wfc.info(wfc.encode(v, f)).attributes == ()


def test_verify_checks_the_attributes():
    v, f = ALL["torus"]()
    attributes = {"normal": unit(v), "w": np.arange(len(v), dtype=np.int32)}
    decoded = wfc.decode(wfc.encode(v, f, attributes=attributes, normal_bits=10))
    wfc.verify(v, f, decoded, attributes=attributes, normal_bits=10)
    with pytest.raises(wfc.InvalidMesh, match="attribute"):
        wfc.verify(v, f, decoded, attributes=attributes, normal_bits=16)  # a tighter bound than encoded
    decoded.attributes["w"][5] += 1
    with pytest.raises(wfc.InvalidMesh, match="'w'"):
        wfc.verify(v, f, decoded, attributes=attributes, normal_bits=10)
    with pytest.raises(wfc.InvalidMesh):
        wfc.verify(v, f, decoded)  # the decoded mesh has attributes the input has not


def test_wfc_files_carry_the_attributes_and_their_kinds(tmp_path):
    v, f = ALL["icosphere"](2)
    attributes = {"vertex_normal": wfc.Attribute(unit(v), "normal"), "id": np.arange(len(v), dtype=np.uint16)}
    wfc.save(tmp_path / "m.wfc", wfc.Mesh(v, f), keep_order=True, attributes=attributes)
    m = wfc.load(tmp_path / "m.wfc")
    assert m.attribute_kinds == {"vertex_normal": "normal", "id": "generic"}
    wfc.save(tmp_path / "again.wfc", m, keep_order=True, lossless=True)  # a Mesh's own attributes and kinds
    again = wfc.load(tmp_path / "again.wfc")
    assert again.attribute_kinds == m.attribute_kinds
    for name in m.attributes:
        assert np.array_equal(again.attributes[name], m.attributes[name])


# ---------------------------------------------------------------- wrong input


@pytest.mark.parametrize("attributes, error, message", [
    ({"w": np.zeros((3, 5))}, wfc.InvalidArgument, r"attributes\['w'\]: shape \(n,\) or \(n, k\) with k 1..4"),
    ({"w": np.zeros((3, 0))}, wfc.InvalidArgument, r"k 1..4 expected, got \(3, 0\)"),
    ({"w": np.zeros((3, 2, 1))}, wfc.InvalidArgument, r"got \(3, 2, 1\)"),
    ({"w": np.zeros(4)}, wfc.InvalidMesh, r"attributes\['w'\]: 4 values for 3 vertices"),
    ({"w": np.zeros((2, 3))}, wfc.InvalidMesh, "2 values for 3 vertices"),
    ({"w": np.zeros(3, np.complex64)}, wfc.InvalidArgument, "numbers expected, got dtype complex64"),
    ({"w": np.array(["a", "b", "c"])}, wfc.InvalidArgument, "numbers expected"),
    ({"w": np.array([None, 1, 2], dtype=object)}, wfc.InvalidArgument, "numbers expected"),
    ({"normal": np.zeros((3, 2), np.float32)}, wfc.InvalidArgument, r"a normal is 3 floats, got 2 of float32"),
    ({"normals": np.zeros((3, 3), np.int8)}, wfc.InvalidArgument, "a normal is 3 floats, got 3 of int8"),
    ({"w": np.array([0, 2 ** 40, 1])}, wfc.InvalidArgument, "fit neither int32 nor uint32"),
    ({"w": np.array([-1, 2 ** 32, 1])}, wfc.InvalidArgument, "from -1 to 4294967296"),
    ({"w": np.array([0.0, 1e39, 1.0])}, wfc.InvalidMesh, r"attributes\['w'\]\[1, 0\] = 1e\+39 does not fit a float32"),
    ({"w": wfc.Attribute([1, 2, 3], "colour")}, wfc.InvalidArgument, "kind must be one of normal, texcoord"),
    ({3: [1, 2, 3]}, wfc.InvalidArgument, "names are str"),
    ({"x" * 256: [1, 2, 3]}, wfc.InvalidArgument, "at most 255 bytes"),
    ([("w", [1, 2, 3])], wfc.InvalidArgument, "a mapping of name to values expected, got list"),
], ids=["5-components", "0-components", "3-dimensional", "too-many", "too-few", "complex", "strings", "objects",
        "normal-2d", "normal-int", "int64-too-wide", "int64-both-ways", "float64-overflow", "unknown-kind",
        "name-not-str", "name-too-long", "not-a-mapping"])
def test_wrong_attributes_are_refused_with_a_message_naming_them(attributes, error, message):
    v, f = ALL["one_triangle"]()
    with pytest.raises(error, match=message) as e:
        wfc.encode(v, f, attributes=attributes)
    assert isinstance(e.value, ValueError)


@pytest.mark.parametrize("kwargs", [{"normal_bits": 1}, {"normal_bits": 17}, {"normal_bits": -1},
                                    {"texcoord_bits": 31}, {"color_bits": -2}, {"generic_bits": 2.5},
                                    {"generic_bits": 40}])
def test_bad_attribute_bits_are_refused_even_without_attributes(kwargs):
    v, f = ALL["one_triangle"]()
    name = next(iter(kwargs))
    with pytest.raises(wfc.InvalidArgument, match=name):
        wfc.encode(v, f, **kwargs)
    with pytest.raises(wfc.InvalidArgument, match=name):
        wfc.verify(v, f, wfc.decode(wfc.encode(v, f)), **kwargs)


# ---------------------------------------------------------------- golden streams


def read_attributes_text(path):
    """tests/golden/README.md: per attribute "attribute NAME KIND TYPE COMPONENTS", then a line
    per vertex of each component's bytes in hex, little-endian."""
    out, current = [], None
    for line in path.read_text().splitlines():
        if line.startswith("attribute "):
            _, name, kind, type_name, k = line.split(" ")
            current = (name, kind, type_name, int(k), [])
            out.append(current)
        else:
            current[4].append(bytes.fromhex(line.replace(" ", "")))
    return out


def read_off(path):
    lines = path.read_text().split("\n")
    nv, nf, _ = map(int, lines[1].split())
    v = np.array([[np.float32(float(x)) for x in line.split()] for line in lines[2:2 + nv]], np.float32)
    f = np.array([line.split()[1:] for line in lines[2 + nv:2 + nv + nf]], np.uint32).reshape(-1, 3)
    return v, f


@pytest.mark.parametrize("name", sorted(p.stem for p in GOLDEN.glob("attributes-*.wfc")))
def test_golden_attribute_streams_decode_to_their_attributes_files(name):
    m = wfc.decode((GOLDEN / f"{name}.wfc").read_bytes())
    v, f = read_off(GOLDEN / f"{name}.off")
    assert m.vertices.tobytes() == v.tobytes() and np.array_equal(m.faces, f)
    expected = read_attributes_text(GOLDEN / f"{name}.attributes")
    assert len(expected) == len(m.attributes) >= 4
    for (ename, kind, type_name, k, rows), (gname, values) in zip(expected, m.attributes.items()):
        assert (gname, m.attribute_kinds[gname], values.dtype.name) == (ename, kind, type_name)
        assert values.shape == ((len(v),) if k == 1 else (len(v), k))
        assert values.astype(values.dtype.newbyteorder("<")).tobytes() == b"".join(rows)


def test_the_golden_test_files_are_there():
    assert len(list(GOLDEN.glob("attributes-*.wfc"))) >= 3


# ---------------------------------------------------------------- trimesh

def test_from_trimesh_takes_normals_colours_and_uv_that_trimesh_holds():
    trimesh = pytest.importorskip("trimesh")
    v, f = ALL["icosphere"](2)
    rng = np.random.default_rng(0)
    colors = rng.integers(0, 256, (len(v), 4), dtype=np.uint8)
    tm = trimesh.Trimesh(vertices=v, faces=f, vertex_normals=unit(v), vertex_colors=colors, process=False,
                         vertex_attributes={"quality": rng.random(len(v))})
    m = wfc.from_trimesh(tm)
    assert list(m.attributes) == ["normal", "color", "quality"]
    assert m.attribute_kinds == {"normal": "normal", "color": "color", "quality": "generic"}
    assert m.attributes["normal"].dtype == np.float32 and np.allclose(m.attributes["normal"], unit(v))
    assert np.array_equal(m.attributes["color"], colors) and m.attributes["quality"].shape == (len(v),)

    uv = rng.random((len(v), 2))
    textured = trimesh.Trimesh(vertices=v, faces=f, visual=trimesh.visual.TextureVisuals(uv=uv), process=False)
    m = wfc.from_trimesh(textured)
    assert list(m.attributes) == ["texcoord"] and np.array_equal(m.attributes["texcoord"], uv.astype(np.float32))


def test_from_trimesh_does_not_compute_normals_or_take_default_colours():
    trimesh = pytest.importorskip("trimesh")
    v, f = ALL["torus"]()
    tm = trimesh.Trimesh(vertices=v, faces=f, process=False)
    assert wfc.from_trimesh(tm).attributes == {}
    assert "vertex_normals" not in tm._cache  # nothing computed lazily on the way


def test_from_trimesh_leaves_out_what_the_format_cannot_carry_with_a_warning():
    trimesh = pytest.importorskip("trimesh")
    v, f = ALL["one_triangle"]()
    tm = trimesh.Trimesh(vertices=v, faces=f, process=False,
                         vertex_attributes={"big": np.zeros((3, 6)), "ok": np.array([1, 2, 3])})
    with pytest.warns(RuntimeWarning, match="'big'"):
        m = wfc.from_trimesh(tm)
    assert list(m.attributes) == ["ok"] and m.attributes["ok"].dtype == np.int32


def test_to_trimesh_sets_them_back_and_the_round_trip_closes():
    trimesh = pytest.importorskip("trimesh")
    v, f = ALL["icosphere"](2)
    rng = np.random.default_rng(1)
    colors = rng.integers(0, 256, (len(v), 4), dtype=np.uint8)
    attributes = {"normal": unit(v), "color": colors, "w": rng.random(len(v)).astype(np.float32)}
    m = wfc.decode(wfc.encode(v, f, keep_order=True, lossless=True, attributes=attributes))
    tm = wfc.to_trimesh(m)
    assert "vertex_normals" in tm._cache and np.array_equal(tm.vertex_normals, attributes["normal"])
    assert tm.visual.kind == "vertex" and np.array_equal(tm.visual.vertex_colors, colors)
    assert np.array_equal(tm.vertex_attributes["w"], attributes["w"])
    back = wfc.from_trimesh(tm)
    assert back.attribute_kinds == m.attribute_kinds
    for name, x in m.attributes.items():
        assert np.array_equal(back.attributes[name], x), name


def test_to_trimesh_with_uv_and_colours_keeps_the_colours_as_a_vertex_attribute():
    trimesh = pytest.importorskip("trimesh")
    v, f = ALL["grid_with_hole"]()
    uv = v[:, :2].copy()
    colors = np.full((len(v), 3), 7, np.uint8)
    m = wfc.decode(wfc.encode(v, f, keep_order=True, lossless=True, attributes={"texcoord": uv, "color": colors}))
    tm = wfc.to_trimesh(m)
    assert tm.visual.kind == "texture" and np.array_equal(tm.visual.uv, uv)
    assert np.array_equal(tm.vertex_attributes["color"], colors)
    back = wfc.from_trimesh(tm)
    assert back.attribute_kinds == {"texcoord": "texcoord", "color": "color"}
    assert np.array_equal(back.attributes["color"], colors)


def test_save_of_a_trimesh_carries_its_attributes(tmp_path):
    trimesh = pytest.importorskip("trimesh")
    v, f = ALL["icosphere"](1)
    tm = trimesh.Trimesh(vertices=v, faces=f, vertex_normals=unit(v), process=False)
    wfc.save(tmp_path / "m.wfc", tm, keep_order=True)
    m = wfc.load(tmp_path / "m.wfc")
    assert m.attribute_kinds == {"normal": "normal"}
    assert np.all(angles(m.attributes["normal"], unit(v)) <= 5 / 2 ** 8)
