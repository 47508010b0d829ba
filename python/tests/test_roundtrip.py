"""decode(encode(v, f)) gives back the mesh: faces as a multiset with their winding (the same
arrays with keep_order), positions within half a step (bit for bit when lossless)."""

import numpy as np
import pytest

import wfc
from meshes import ALL, assert_same_mesh

OPTIONS = [
    {},
    {"keep_order": True},
    {"lossless": True},
    {"lossless": True, "keep_order": True},
    {"quantization_bits": 10, "level": 0},
    {"quantization_bits": 20, "level": 10},
    {"reconstruction": "paper"},
    {"grid": (-4.0, -4.0, -4.0, 1.0 / 1024)},
]


@pytest.mark.parametrize("name", sorted(ALL))
@pytest.mark.parametrize("options", OPTIONS, ids=lambda o: ",".join(f"{k}={v}" for k, v in o.items()) or "default")
def test_roundtrip_gives_back_the_faces_with_their_winding(name, options):
    v, f = ALL[name]()
    data = wfc.encode(v, f, **options)
    assert isinstance(data, bytes)
    decoded = wfc.decode(data)
    info = wfc.info(data)
    assert info.vertex_count == len(v) and info.triangle_count == len(f)
    assert_same_mesh(v, f, decoded, info, keep_order=options.get("keep_order", False))
    # The library's own verifier agrees.
    max_error, step = wfc.verify(v, f, decoded, **{k: o for k, o in options.items()
                                                   if k in ("quantization_bits", "keep_order", "lossless", "grid")})
    assert max_error <= step / 2 * (1 + 1e-6) + 1e-7


def test_decode_returns_float32_and_uint32_arrays_it_owns():
    v, f = ALL["torus"]()
    m = wfc.decode(wfc.encode(v, f))
    assert m.vertices.dtype == np.float32 and m.vertices.shape == v.shape and m.vertices.flags.c_contiguous
    assert m.faces.dtype == np.uint32 and m.faces.shape == f.shape and m.faces.flags.c_contiguous
    m.vertices[0, 0] += 1.0  # writable, and outlives the call
    del m


def test_empty_mesh_roundtrips():
    m = wfc.decode(wfc.encode([], []))
    assert m.vertices.shape == (0, 3) and m.faces.shape == (0, 3)


@pytest.mark.parametrize("convert", [
    lambda v, f: (v.tolist(), f.tolist()),
    lambda v, f: (np.asfortranarray(v), np.asfortranarray(f)),
    lambda v, f: (v.astype(np.float64), f.astype(np.int64)),
    lambda v, f: (v.astype(np.float64, order="F"), f.astype(np.int32)),
    lambda v, f: (v.astype(">f4"), f.astype(np.int16)),
    lambda v, f: (v, f.astype(np.uint64)),
    lambda v, f: (np.repeat(v, 2, axis=0)[::2], np.repeat(f, 2, axis=0)[::2]),
    lambda v, f: (v[:, ::-1][:, ::-1], f[::1, ::-1][:, ::-1]),
], ids=["lists", "fortran", "float64-int64", "float64-fortran-int32", "bigendian-int16", "uint64",
        "strided-rows", "negative-strides"])
def test_any_array_like_gives_the_same_bytes(convert):
    v, f = ALL["grid_with_hole"]()
    reference = wfc.encode(v, f)
    cv, cf = convert(v, f)
    assert wfc.encode(cv, cf) == reference


def test_read_only_arrays_are_accepted():
    v, f = ALL["torus"]()
    reference = wfc.encode(v, f)
    v.flags.writeable = False
    f.flags.writeable = False
    assert wfc.encode(v, f) == reference


def test_decode_takes_any_bytes_like():
    v, f = ALL["icosphere"]()
    data = wfc.encode(v, f)
    expected = wfc.decode(data)
    for other in (bytearray(data), memoryview(data), np.frombuffer(data, dtype=np.uint8)):
        got = wfc.decode(other)
        assert np.array_equal(got.vertices, expected.vertices) and np.array_equal(got.faces, expected.faces)


def test_encode_is_deterministic():
    v, f = ALL["soup"]()
    assert wfc.encode(v, f, level=10) == wfc.encode(v.copy(), f.copy(), level=10)


def test_decode_limits_as_object_or_dict():
    v, f = ALL["torus"]()
    data = wfc.encode(v, f)
    assert wfc.decode(data, limits=wfc.DecodeLimits(max_vertices=len(v))).vertex_count == len(v)
    assert wfc.decode(data, limits={"max_triangles": len(f)}).face_count == len(f)
    with pytest.raises(wfc.LimitExceeded) as e:
        wfc.decode(data, limits=wfc.DecodeLimits(max_vertices=len(v) - 1))
    assert e.value.name == "limit_exceeded"
    with pytest.raises(wfc.LimitExceeded):
        wfc.decode(data, limits={"max_edges": 100})


def test_info_reports_the_header():
    v, f = ALL["torus"]()
    data = wfc.encode(v, f, quantization_bits=12, keep_order=True)
    i = wfc.info(data)
    assert (i.vertex_count, i.triangle_count, i.quantization_bits, i.keep_order, i.lossless) == (len(v), len(f), 12,
                                                                                                True, False)
    assert i.total_bytes == len(data)
    assert list(i.streams) == ["vertex", "edge", "correction", "winding", "order", "hint"]
    assert i.header_bytes + sum(s.stored_bytes for s in i.streams.values()) == i.total_bytes
    assert i.bits_per_vertex == pytest.approx(8 * len(data) / len(v))


def test_check_tells_a_determined_mesh_from_an_ambiguous_one():
    v, f = ALL["icosphere"]()
    assert wfc.check(v, f).determined
    v, f = ALL["soup"]()
    report = wfc.check(v, f)
    assert not report.determined and report.candidates > 0
    assert report.corrections == wfc.info(wfc.encode(v, f)).correction_count
