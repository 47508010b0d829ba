"""Errors: every codec error is a WfcError subclass with the stable name and code; wrong
arguments raise InvalidArgument (a ValueError) or TypeError."""

import pickle

import numpy as np
import pytest

import wfc
from wfc import _wfc
from meshes import ALL


def stream():
    v, f = ALL["torus"](12, 8)
    return wfc.encode(v, f)


def test_every_library_error_has_its_class():
    names = _wfc.error_names()
    assert len(names) >= 15
    for code, name in names:
        cls = wfc.ERROR_CLASSES[name]
        assert issubclass(cls, wfc.WfcError) and cls.code == code and cls.name == name
        assert hasattr(wfc, cls.__name__)


def test_every_prefix_of_a_stream_is_refused():
    data = stream()
    for n in range(len(data)):
        with pytest.raises(wfc.WfcError) as e:
            wfc.decode(data[:n])
        assert e.value.name in ("truncated", "bad_magic")
    with pytest.raises(wfc.Truncated):
        wfc.decode(data[:-1])


@pytest.mark.parametrize("mutate, error", [
    (lambda b: b.__setitem__(0, b[0] ^ 0xFF), wfc.BadMagic),
    (lambda b: b.__setitem__(len(b) - 1, b[-1] ^ 0x40), wfc.ChecksumMismatch),
    (lambda b: b.extend(b"\0"), wfc.TrailingBytes),
], ids=["bad_magic", "checksum_mismatch", "trailing_bytes"])
def test_broken_streams_raise_their_error(mutate, error):
    b = bytearray(stream())
    mutate(b)
    with pytest.raises(error) as e:
        wfc.decode(bytes(b))
    assert e.value.name == error.name and e.value.code == error.code
    assert f"({error.name})" in str(e.value) and e.value.message


def test_nan_position_is_an_invalid_mesh_with_a_clear_message():
    v, f = ALL["torus"](12, 8)
    v[5, 2] = np.nan
    with pytest.raises(wfc.InvalidMesh, match=r"vertices\[5, 2\] is NaN"):
        wfc.encode(v, f)
    v[5, 2] = np.inf
    with pytest.raises(wfc.InvalidMesh, match="infinite"):
        wfc.encode(v, f)
    with pytest.raises(wfc.InvalidMesh, match="float32"):
        wfc.encode(np.where(np.arange(v.size).reshape(v.shape) == 7, 1e39, v.astype(np.float64)), f)


def test_index_out_of_range_or_negative_is_an_invalid_mesh():
    v, f = ALL["torus"](12, 8)
    bad = f.astype(np.int64)
    bad[3, 1] = len(v)
    with pytest.raises(wfc.InvalidMesh, match="references vertex"):
        wfc.encode(v, bad)
    bad[3, 1] = -1
    with pytest.raises(wfc.InvalidMesh, match=r"faces\[3, 1\] = -1"):
        wfc.encode(v, bad)
    bad[3, 1] = 2 ** 33
    with pytest.raises(wfc.InvalidMesh):
        wfc.encode(v, bad)


@pytest.mark.parametrize("vertices, faces", [
    (np.zeros((4, 2)), np.zeros((1, 3), int)),
    (np.zeros((4, 3)), np.zeros((3,), int)),
    (np.zeros((4, 3, 1)), np.zeros((1, 3), int)),
    (np.zeros((4, 3)), np.zeros((1, 3))),  # float faces
    (np.array([["a", "b", "c"]]), np.zeros((1, 3), int)),
    ([[0, 0, 0], [1, 0]], [[0, 1, 2]]),  # ragged
])
def test_wrong_shape_or_dtype_is_invalid_argument_and_value_error(vertices, faces):
    with pytest.raises(ValueError) as e:
        wfc.encode(vertices, faces)
    assert isinstance(e.value, wfc.InvalidArgument) or "inhomogeneous" in str(e.value)


@pytest.mark.parametrize("kwargs", [{"level": 11}, {"level": -1}, {"quantization_bits": 31},
                                    {"quantization_bits": 0}, {"reconstruction": "magic"},
                                    {"lossless": True, "grid": (0, 0, 0, 1)}, {"grid": (0, 0, 1)},
                                    {"grid": (0, 0, 0, -1.0)}])
def test_bad_options_are_invalid_argument(kwargs):
    v, f = ALL["one_triangle"]()
    with pytest.raises(wfc.InvalidArgument):
        wfc.encode(v, f, **kwargs)


def test_unknown_keyword_arguments_raise_type_error():
    v, f = ALL["one_triangle"]()
    with pytest.raises(TypeError):
        wfc.encode(v, f, quantisation_bits=12)
    with pytest.raises(TypeError):
        wfc.decode(wfc.encode(v, f), limit=None)
    with pytest.raises(TypeError):
        wfc.decode(wfc.encode(v, f), limits={"max_vertice": 3})
    with pytest.raises(TypeError):
        wfc.encode(v, f, 14)  # options are keyword-only


def test_errors_pickle_with_name_and_code():
    e = pickle.loads(pickle.dumps(wfc.ChecksumMismatch("edge stream: CRC differs", name="checksum_mismatch",
                                                       code=8)))
    assert type(e) is wfc.ChecksumMismatch and e.name == "checksum_mismatch" and e.code == 8
    assert e.message == "edge stream: CRC differs"


def test_io_error_is_an_os_error(tmp_path):
    with pytest.raises(wfc.IoError) as e:
        wfc.load(tmp_path / "missing.ply")
    assert isinstance(e.value, OSError)
    with pytest.raises(OSError):
        wfc.load(tmp_path / "missing.wfc")
