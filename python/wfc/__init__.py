"""wfc: the wire-frame mesh codec.

A triangle mesh is stored as its vertices and edges only; the decoder rebuilds the faces, and
the encoder adds the few corrections that make the round trip exact: the same triangles with
the same winding, positions within half a quantization step (bit for bit with ``lossless``).

    >>> import numpy as np, wfc
    >>> data = wfc.encode(vertices, faces)          # bytes, the same as `wfc encode` writes
    >>> mesh = wfc.decode(data)                      # wfc.Mesh: float32 (n, 3), uint32 (m, 3)
    >>> wfc.info(data).total_bytes

Arrays: anything numpy reads as an (n, 3) array of numbers, in C or Fortran order; vertices
float32 or float64 (others are converted to float64 first), faces int32, int64, uint32 or uint64
(other integer types are converted to int64 first). The conversion into the codec's arrays is
done once, in C++, without the GIL. A wrong shape or dtype raises :class:`InvalidArgument` (a
``ValueError``); a NaN or infinite position, or an index out of range, :class:`InvalidMesh`.

Vertex attributes (normals, texture coordinates, colours, any other per-vertex value) travel
with their vertex: ``encode(..., attributes={"normal": normals, "color": rgba})``, and the
decoded :class:`Mesh` has them in ``mesh.attributes`` (name -> array) and
``mesh.attribute_kinds`` (name -> "normal", "texcoord", "color" or "generic").

Every codec error is a :class:`WfcError` subclass carrying the stable ``name`` and ``code``.
``encode``, ``decode``, ``load`` and ``save`` release the GIL while the codec runs.
"""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass, field, fields
from typing import Any, Dict, List, Mapping, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np

from . import _wfc
from ._errors import (
    ERROR_CLASSES,
    BadMagic,
    ChecksumMismatch,
    CorruptStream,
    DecompressionFailed,
    InvalidArgument,
    InvalidMesh,
    IoError,
    LimitExceeded,
    MalformedFile,
    ReservedBitsSet,
    StrictViolation,
    TrailingBytes,
    Truncated,
    Unrepresentable,
    UnsupportedFileFormat,
    UnsupportedVersion,
    WfcError,
)

try:
    from importlib.metadata import version as _version

    __version__: str = _version("wfc")
except Exception:  # running from a source tree without metadata
    __version__ = "0.1.0"

__all__ = [
    "Mesh", "Attribute", "DecodeLimits", "StreamInfo", "StreamSize", "AttributeInfo", "CheckReport",
    "encode", "decode", "info", "check", "verify", "load", "save", "from_trimesh", "to_trimesh",
    "compress_gltf", "GltfPrimitive",
    "MESH_FORMATS", "ATTRIBUTE_KINDS", "ERROR_CLASSES", "WfcError", "InvalidArgument", "InvalidMesh", "Unrepresentable",
    "Truncated", "BadMagic", "UnsupportedVersion", "ReservedBitsSet", "ChecksumMismatch", "CorruptStream",
    "TrailingBytes", "LimitExceeded", "DecompressionFailed", "IoError", "UnsupportedFileFormat",
    "MalformedFile", "StrictViolation",
]

ArrayLike = Any  # anything numpy.asarray reads as an (n, 3) array
BytesLike = Union[bytes, bytearray, memoryview, np.ndarray]
PathLike = Union[str, "os.PathLike[str]"]
Grid = Tuple[float, float, float, float]

#: Mesh file extensions that load() and save() read and write besides ".wfc".
MESH_FORMATS = ("ply", "obj", "off", "stl", "gltf", "glb")

#: What an attribute is (wfc::AttributeKind, in its order): the kind chooses the coding and the
#: bits (normals on an octahedral grid, the others on a grid of their own).
ATTRIBUTE_KINDS = ("normal", "texcoord", "color", "generic")

_VERTEX_DTYPES = (np.dtype(np.float32), np.dtype(np.float64))
_FACE_DTYPES = (np.dtype(np.uint32), np.dtype(np.int32), np.dtype(np.int64), np.dtype(np.uint64))


@dataclass(eq=False)
class Mesh:
    """A triangle mesh as numpy arrays: ``vertices`` float32 (n, 3) and ``faces`` uint32 (m, 3),
    each face's corners in its winding order; ``attributes``, name -> one value per vertex, an
    (n, k) array (n,) when k is 1, of the type the stream carries (float32, int8, uint8, int16,
    uint16, int32 or uint32), in stream order; ``attribute_kinds``, name -> its kind (one of
    :data:`ATTRIBUTE_KINDS`). What :func:`decode` and :func:`load` return; :func:`encode` (its
    ``attributes``), :func:`save` and :func:`to_trimesh` take it (or anything with ``vertices``
    and ``faces``)."""

    vertices: np.ndarray
    faces: np.ndarray
    attributes: Dict[str, np.ndarray] = field(default_factory=dict)
    attribute_kinds: Dict[str, str] = field(default_factory=dict)

    @property
    def vertex_count(self) -> int:
        return int(len(self.vertices))

    @property
    def face_count(self) -> int:
        return int(len(self.faces))

    def __repr__(self) -> str:
        extra = f", attributes {', '.join(map(repr, self.attributes))}" if self.attributes else ""
        return f"wfc.Mesh({self.vertex_count} vertices, {self.face_count} faces{extra})"


class Attribute(NamedTuple):
    """An attribute's values with its kind, for a name whose kind is not the one the name gives
    (:func:`encode`): ``attributes={"vertex_normal": wfc.Attribute(n, "normal")}``."""

    values: ArrayLike
    kind: str  # one of ATTRIBUTE_KINDS


_DEFAULT_LIMITS = _wfc.default_limits()


@dataclass(frozen=True)
class DecodeLimits:
    """Caller limits the decoder checks before anything is decoded (wfc::DecodeLimits).
    ``max_memory_bytes`` (default 2 GiB) bounds the working memory the stream's counts can ask
    for. ``max_candidates`` and ``max_work`` at 0 mean the library's defaults, which grow with
    the edge count."""

    max_vertices: int = _DEFAULT_LIMITS[0]
    max_triangles: int = _DEFAULT_LIMITS[1]
    max_edges: int = _DEFAULT_LIMITS[2]
    max_memory_bytes: int = _DEFAULT_LIMITS[3]
    max_candidates: int = _DEFAULT_LIMITS[4]
    max_work: int = _DEFAULT_LIMITS[5]


class StreamSize(NamedTuple):
    stored_bytes: int  # as in the file
    raw_bytes: int  # the same: streams are stored as coded (since format 5)


class AttributeInfo(NamedTuple):
    """One vertex attribute of a stream (wfc::StreamInfo::Attribute; `wfc info --json`)."""

    name: str
    kind: str  # "normal", "texcoord", "color", "generic"
    type: str  # "float32", "int8", "uint8", "int16", "uint16", "int32", "uint32"
    components: int  # 1..4
    coding: str  # "raw", "grid", "integer", "octahedral"
    bits: int  # grid and octahedral: the quantization bits; else 0
    bytes: int  # its stream's bytes


@dataclass(frozen=True)
class StreamInfo:
    """What a stream's header says (wfc::StreamInfo; `wfc info`)."""

    format_version: int
    keep_order: bool
    lossless: bool
    quantization_bits: int  # 0 when lossless
    reconstruction: str  # "propagate" or "paper"
    vertex_count: int
    triangle_count: int
    edge_count: int
    correction_count: int  # triangles removed + triangles added
    grid_origin: Tuple[float, float, float]
    grid_step: float
    header_bytes: int
    total_bytes: int
    streams: Dict[str, StreamSize] = field(default_factory=dict)  # by name: vertex, edge, correction, ...
    attributes: Tuple[AttributeInfo, ...] = ()  # in stream order

    @property
    def bits_per_vertex(self) -> float:
        return 8.0 * self.total_bytes / self.vertex_count if self.vertex_count else 0.0


@dataclass(frozen=True)
class CheckReport:
    """Does a mesh's wire-frame determine its faces? The counts of `wfc check --json`."""

    reconstruction: str  # what the stream's decoder would run
    vertices: int
    triangles: int
    candidates: int  # 3-cycles of the edge graph
    accepted_stage1: int
    accepted_stage2: int
    accepted_stage3: int
    rejected_stage4: int
    left_undecided: int
    open_border_vertices: int
    decisions: int
    listed_edges: int
    false_accepted: int
    faces_missed: int
    duplicate_copies: int
    removed: int
    added: int
    explicit: int
    corrections: int
    winding_exceptions: int
    determined: bool  # no correction and no decision bit: the edges alone give the faces
    seconds: float


# ---------------------------------------------------------------- arrays in


def _array(x: ArrayLike, what: str, kinds: str, accepted: Tuple[np.dtype, ...], fallback: type) -> np.ndarray:
    a = np.asarray(x)
    if a.size == 0 and a.ndim < 2:  # [] or an empty array: no vertices or faces
        return np.zeros((0, 3), dtype=accepted[0])
    if a.dtype.kind not in kinds:
        raise InvalidArgument(f"{what}: {'integers' if kinds == 'iu' else 'numbers'} expected, got dtype {a.dtype}")
    if a.ndim != 2 or a.shape[1] != 3:
        raise InvalidArgument(f"{what}: shape (n, 3) expected, got {a.shape}")
    if a.dtype not in accepted:  # float16, int8, big-endian, ...: converted once here
        a = a.astype(fallback)
    return a


def _vertices(x: ArrayLike) -> np.ndarray:
    return _array(x, "vertices", "fiub", _VERTEX_DTYPES, np.float64)


def _faces(x: ArrayLike) -> np.ndarray:
    return _array(x, "faces", "iu", _FACE_DTYPES, np.int64)


_ATTRIBUTE_DTYPES = tuple(np.dtype(t) for t in (np.float32, np.int8, np.uint8, np.int16, np.uint16, np.int32,
                                                np.uint32))
_INT32, _UINT32 = np.iinfo(np.int32), np.iinfo(np.uint32)


def _kind_of_name(name: str) -> str:
    """The kind a name gives (case-insensitive): "normal" or "normals"; "texcoord..." or
    "uv..."; "color", "colour", "colors" or "colours"; else generic."""
    low = name.lower()
    if low in ("normal", "normals"):
        return "normal"
    if low.startswith(("texcoord", "uv")):
        return "texcoord"
    if low in ("color", "colour", "colors", "colours"):
        return "color"
    return "generic"


def _attribute_values(x: ArrayLike, what: str, kind: str, vertex_count: int) -> np.ndarray:
    """An (n, k) array of one of the format's seven component types, in the machine's byte
    order. float16 and float64 become float32 (a finite float64 beyond float32 raises); bool
    becomes uint8; int64 becomes int32, else uint32, when every value fits, uint64 uint32."""
    a = np.asarray(x)
    if a.dtype.kind not in "fiub":
        raise InvalidArgument(f"{what}: numbers expected, got dtype {a.dtype}")
    if a.ndim == 1:
        a = a.reshape(-1, 1)
    if a.ndim != 2 or not 1 <= a.shape[1] <= 4:
        raise InvalidArgument(f"{what}: shape (n,) or (n, k) with k 1..4 expected, got {np.shape(x)}")
    if len(a) != vertex_count:
        raise InvalidMesh(f"{what}: {len(a)} values for {vertex_count} vertices")
    if a.dtype.kind == "f" and a.dtype != np.float32:
        if a.dtype.itemsize > 4:  # float64, longdouble: a finite value must stay finite
            with np.errstate(over="ignore"):
                narrowed = a.astype(np.float32)
            overflow = np.isinf(narrowed) & np.isfinite(a)
            if overflow.any():
                i, j = (int(k) for k in np.argwhere(overflow)[0])
                raise InvalidMesh(f"{what}[{i}, {j}] = {float(a[i, j])!r} does not fit a float32")
            a = narrowed
        else:
            a = a.astype(np.float32)
    elif a.dtype.kind == "b":
        a = a.astype(np.uint8)
    elif a.dtype.kind in "iu" and a.dtype.itemsize > 4:  # int64, uint64: numpy's default integers
        lo, hi = (int(a.min()), int(a.max())) if a.size else (0, 0)
        if a.dtype.kind == "i" and _INT32.min <= lo and hi <= _INT32.max:
            a = a.astype(np.int32)
        elif 0 <= lo and hi <= _UINT32.max:
            a = a.astype(np.uint32)
        else:
            raise InvalidArgument(f"{what}: {a.dtype} values from {lo} to {hi} fit neither int32 nor uint32 "
                                  "(the widest integer types of the format)")
    elif not a.dtype.isnative:
        a = a.astype(a.dtype.newbyteorder("="))
    if kind == "normal" and (a.dtype != np.float32 or a.shape[1] != 3):
        raise InvalidArgument(f"{what}: a normal is 3 floats, got {a.shape[1]} of {a.dtype} (store other values "
                              "as wfc.Attribute(values, 'generic'))")
    return a


_AttributesIn = Union[None, Mapping[str, Union[ArrayLike, Attribute]]]


def _attributes(attributes: _AttributesIn, vertex_count: int) -> List[Tuple[bytes, int, np.ndarray]]:
    """(name as bytes, kind's number, values) per attribute, in the mapping's order."""
    if attributes is None:
        return []
    if not isinstance(attributes, Mapping):
        raise InvalidArgument(f"attributes: a mapping of name to values expected, got {type(attributes).__name__}")
    out = []
    for name, value in attributes.items():
        if not isinstance(name, str):
            raise InvalidArgument(f"attributes: names are str, got {name!r}")
        what = f"attributes[{name!r}]"
        encoded = name.encode("utf-8", "surrogateescape")  # a decoded name comes back as it was
        if len(encoded) > 255:
            raise InvalidArgument(f"{what}: a name is at most 255 bytes (UTF-8), this one {len(encoded)}")
        if isinstance(value, Attribute):
            kind = value.kind
            if kind not in ATTRIBUTE_KINDS:
                raise InvalidArgument(f"{what}: kind must be one of {', '.join(ATTRIBUTE_KINDS)}, got {kind!r}")
            value = value.values
        else:
            kind = _kind_of_name(name)
        out.append((encoded, ATTRIBUTE_KINDS.index(kind), _attribute_values(value, what, kind, vertex_count)))
    return out


def _mesh_attributes(mesh: Any) -> Dict[str, Attribute]:
    """A Mesh's attributes with their kinds (for encode, save), or none for other objects."""
    values = getattr(mesh, "attributes", None)
    if not isinstance(values, Mapping):
        return {}
    kinds = getattr(mesh, "attribute_kinds", None) or {}
    return {name: Attribute(a, kinds.get(name, _kind_of_name(name))) for name, a in values.items()}


def _attributes_out(items: Sequence[Tuple[bytes, str, np.ndarray]]) -> Tuple[Dict[str, np.ndarray], Dict[str, str]]:
    """The dicts of a Mesh from the extension's list. A stream's names are free text: one that is
    not UTF-8 keeps its bytes as surrogate escapes, and a repeated one (no encoder of this
    package writes it) gets a suffix ".1", ".2", ... so that no attribute is lost."""
    values: Dict[str, np.ndarray] = {}
    kinds: Dict[str, str] = {}
    for raw, kind, a in items:
        name = base = raw.decode("utf-8", "surrogateescape")
        k = 0
        while name in values:
            k += 1
            name = f"{base}.{k}"
        values[name], kinds[name] = a, kind
    return values, kinds


def _bytes(data: BytesLike) -> np.ndarray:
    if isinstance(data, np.ndarray):
        if data.dtype != np.uint8:
            raise InvalidArgument(f"data: bytes or a uint8 array expected, got dtype {data.dtype}")
        return np.ascontiguousarray(data.reshape(-1))
    try:
        return np.frombuffer(data, dtype=np.uint8)
    except TypeError:
        raise InvalidArgument(f"data: bytes-like expected, got {type(data).__name__}") from None


def _grid_args(grid: Optional[Grid]) -> Tuple[bool, float, float, float, float]:
    if grid is None:
        return (False, 0.0, 0.0, 0.0, 0.0)
    values = tuple(float(v) for v in grid)
    if len(values) != 4:
        raise InvalidArgument(f"grid: (x, y, z, step) expected, got {len(values)} values")
    return (True,) + values  # type: ignore[return-value]


def _options(quantization_bits: int, lossless: bool, grid: Optional[Grid]) -> Tuple[int, bool, Tuple]:
    q = int(quantization_bits)
    if q != quantization_bits:
        raise InvalidArgument(f"quantization_bits: an integer expected, got {quantization_bits!r}")
    if lossless and grid is not None:  # as the CLI: --lossless does not take --grid
        raise InvalidArgument("lossless does not take a grid")
    return q, bool(lossless), _grid_args(grid)


# (name, default, smallest bits but 0, largest) as the CLI's -qn, -qt, -qc, -qg.
_ATTRIBUTE_BITS = (("normal_bits", 8, 2, 16), ("texcoord_bits", 10, 1, 30), ("color_bits", 8, 1, 30),
                   ("generic_bits", 8, 1, 30))


def _attribute_bits(lossless: bool, *given: Optional[int]) -> Tuple[int, int, int, int]:
    """The bits per kind: as given, else the default, or 0 (bit for bit) with lossless, as the
    CLI's --lossless and -qn, -qt, -qc, -qg. Checked here even without an attribute of the kind,
    as the CLI checks its flags."""
    out = []
    for (name, default, lo, hi), bits in zip(_ATTRIBUTE_BITS, given):
        if bits is None:
            out.append(0 if lossless else default)
            continue
        b = int(bits)
        if b != bits or not (b == 0 or lo <= b <= hi):
            raise InvalidArgument(f"{name}: 0 or {lo}..{hi} expected, got {bits!r}")
        out.append(b)
    return tuple(out)  # type: ignore[return-value]


# ---------------------------------------------------------------- the codec


def encode(
    vertices: ArrayLike,
    faces: ArrayLike,
    *,
    quantization_bits: int = 14,
    level: int = 7,
    keep_order: bool = False,
    lossless: bool = False,
    grid: Optional[Grid] = None,
    reconstruction: str = "propagate",
    attributes: _AttributesIn = None,
    normal_bits: Optional[int] = None,
    texcoord_bits: Optional[int] = None,
    color_bits: Optional[int] = None,
    generic_bits: Optional[int] = None,
    weld: bool = False,
) -> bytes:
    """Encode a mesh into a wfc stream: the same bytes as ``wfc encode`` for the same mesh and
    options (``-q``, ``--level``, ``--keep-order``, ``--lossless``, ``--grid X,Y,Z,STEP``,
    ``--reconstruct``, ``-qn``, ``-qt``, ``-qc``, ``-qg``, ``--weld``).

    quantization_bits: 1..30 on Draco's grid (a cube whose side is the largest bounding-box
        extent, step = extent / (2**bits - 1)); ignored when ``lossless``.
    level: compression effort 0..10, like Draco's compression level.
    keep_order: keep vertex order, face order and each face's first corner (otherwise the
        order is canonical: the decoded faces are the same multiset, with their winding).
    lossless: keep float32 positions bit for bit, and float attributes too unless their bits
        are given (as the CLI's --lossless).
    grid: (x, y, z, step): quantize on this grid instead, so that chunks of one model share it
        (x, y, z are rounded to float32, as the CLI does).
    reconstruction: "propagate" (default) or "paper" (Skala's stages 1-4).
    attributes: name -> values, one per vertex, stored in this order: an array (n,) or (n, k),
        k 1..4, of float32, int8, uint8, int16, uint16, int32 or uint32. float16 and float64
        become float32 and bool uint8; int64 becomes int32, else uint32, and uint64 uint32,
        when every value fits. The kind comes from the name ("normal"/"normals";
        "texcoord..."/"uv..."; "color", "colour", "colors", "colours"; else generic), or from
        ``wfc.Attribute(values, kind)``. A normal is (n, 3) floats. A decoded
        ``Mesh.attributes`` can be passed back as it is.
    normal_bits: 0 or 2..16 (default 8): unit normals on an octahedral grid, within
        5 / 2**bits radians; 0 keeps them bit for bit.
    texcoord_bits, color_bits, generic_bits: 0 or 1..30 (default 10, 8, 8): float values on a
        grid of 2**bits - 1 steps over their largest extent, within half a step; 0 keeps them
        bit for bit. Integer values are always kept exactly.
    All four default to 0 with ``lossless``.
    weld: first merge the copies of each vertex (bitwise equal float32 position and equal values
        of every attribute) into the first of them, as Draco's encoder does and as the CLI's
        ``--weld``: the stream then has fewer vertices and other indices, so it no longer
        decodes to the arrays given (a triangle soup shrinks to a fraction of its size).
    """
    q, lossless, grid_args = _options(quantization_bits, lossless, grid)
    bits = _attribute_bits(lossless, normal_bits, texcoord_bits, color_bits, generic_bits)
    v = _vertices(vertices)
    return _wfc.encode(v, _faces(faces), _attributes(attributes, len(v)), q, int(level), bool(keep_order), lossless,
                       *grid_args, str(reconstruction), bits, bool(weld))


def _limits(limits: Union[None, DecodeLimits, Mapping[str, int]]) -> Tuple[int, ...]:
    if limits is None:
        limits = DecodeLimits()
    elif isinstance(limits, Mapping):
        limits = DecodeLimits(**limits)  # an unknown key raises TypeError
    elif not isinstance(limits, DecodeLimits):
        raise TypeError(f"limits: wfc.DecodeLimits or a dict expected, got {type(limits).__name__}")
    values = tuple(int(getattr(limits, f.name)) for f in fields(DecodeLimits))
    if any(v < 0 for v in values):
        raise InvalidArgument("limits: negative value")
    return values


def decode(data: BytesLike, *, limits: Union[None, DecodeLimits, Mapping[str, int]] = None) -> Mesh:
    """Decode a wfc stream (bytes, bytearray, memoryview, mmap or a uint8 array) into a
    :class:`Mesh`. ``limits``: a :class:`DecodeLimits` or a dict of its fields; a stream that
    asks for more raises :class:`LimitExceeded`. Broken input raises the WfcError subclass of
    its error (Truncated, ChecksumMismatch, CorruptStream, ...), never a partial mesh. The
    stream's vertex attributes are in ``mesh.attributes`` and ``mesh.attribute_kinds``."""
    vertices, faces, attributes = _wfc.decode(_bytes(data), *_limits(limits))
    return Mesh(vertices, faces, *_attributes_out(attributes))


def _read_bytes(path: PathLike) -> bytes:
    try:
        with open(path, "rb") as f:
            return f.read()
    except OSError as e:
        raise IoError(f"{os.fspath(path)}: cannot read: {e.strerror or e}") from e


def info(data: Union[BytesLike, PathLike]) -> StreamInfo:
    """The header of a wfc stream (bytes-like, or the path of a .wfc file), checked with its
    checksum, without decoding the streams: `wfc info`."""
    if isinstance(data, (str, os.PathLike)):
        data = _read_bytes(data)
    d = _wfc.read_info(_bytes(data))
    d["streams"] = {name: StreamSize(stored, raw) for name, stored, raw in d["streams"]}
    d["attributes"] = tuple(AttributeInfo(raw.decode("utf-8", "surrogateescape"), *rest)
                            for raw, *rest in d["attributes"])
    return StreamInfo(**d)


def check(
    vertices: ArrayLike,
    faces: ArrayLike,
    *,
    quantization_bits: int = 14,
    lossless: bool = False,
    grid: Optional[Grid] = None,
    reconstruction: str = "propagate",
) -> CheckReport:
    """Does this mesh's wire-frame determine its faces? Runs the decoder's reconstruction on the
    mesh's edge graph, as ``wfc check``: candidates, corrections, decision bits. The options are
    those of :func:`encode` (the default reconstruction's counts depend on the grid)."""
    q, lossless, grid_args = _options(quantization_bits, lossless, grid)
    d = _wfc.analyze(_vertices(vertices), _faces(faces), q, lossless, *grid_args, str(reconstruction))
    return CheckReport(**d)


def verify(
    vertices: ArrayLike,
    faces: ArrayLike,
    decoded: Any,
    *,
    quantization_bits: int = 14,
    keep_order: bool = False,
    lossless: bool = False,
    grid: Optional[Grid] = None,
    attributes: _AttributesIn = None,
    normal_bits: Optional[int] = None,
    texcoord_bits: Optional[int] = None,
    color_bits: Optional[int] = None,
    generic_bits: Optional[int] = None,
) -> Tuple[float, float]:
    """Is ``decoded`` (a Mesh) exactly the mesh (vertices, faces, attributes) encoded with these
    options? The same faces with their winding under the canonical vertex order (the same
    arrays with keep_order), positions within half a step (bit for bit when lossless), each
    attribute within the error of its coding (format-spec 16.6), in the same order. Raises
    :class:`InvalidMesh` with the first difference; returns (largest position error, step)."""
    q, lossless, grid_args = _options(quantization_bits, lossless, grid)
    bits = _attribute_bits(lossless, normal_bits, texcoord_bits, color_bits, generic_bits)
    v, dv = _vertices(vertices), _vertices(decoded.vertices)
    return _wfc.verify(v, _faces(faces), _attributes(attributes, len(v)), dv, _faces(decoded.faces),
                       _attributes(_mesh_attributes(decoded), len(dv)), q, bool(keep_order), lossless, *grid_args,
                       bits)


# ---------------------------------------------------------------- files


def _extension(path: PathLike) -> str:
    return os.path.splitext(os.fspath(path))[1].lower().lstrip(".")


def load(path: PathLike, *, limits: Union[None, DecodeLimits, Mapping[str, int]] = None) -> Mesh:
    """Read a mesh file (.ply .obj .off .stl .gltf .glb, with wfc's own strict readers: polygons
    fan-triangulated, every face and vertex kept, STL corners welded when bitwise equal, a glTF
    scene's triangle primitives merged with their node transforms applied, the
    vertex attributes the reader gives in ``mesh.attributes``) or decode a .wfc stream
    (``limits`` as for :func:`decode`)."""
    if _extension(path) == "wfc":
        return decode(_read_bytes(path), limits=limits)
    if limits is not None:
        raise TypeError("load: limits apply to .wfc streams only")
    vertices, faces, attributes = _wfc.read_mesh_file(os.fspath(path))
    return Mesh(vertices, faces, *_attributes_out(attributes))


def _write_atomically(path: PathLike, data: bytes) -> None:
    """A temporary file beside the target, fsync, then a rename: a failure never leaves a
    partial file (as the CLI writes)."""
    path = os.fspath(path)
    directory = os.path.dirname(os.path.abspath(path))
    try:
        fd, temp = tempfile.mkstemp(prefix=os.path.basename(path) + ".tmp-", dir=directory)
    except OSError as e:
        raise IoError(f"{path}: cannot create a temporary file: {e.strerror or e}") from e
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(temp, 0o666 & ~mask)
        os.replace(temp, path)
    except OSError as e:
        try:
            os.unlink(temp)
        except OSError:
            pass
        raise IoError(f"{path}: write failed: {e.strerror or e}") from e


class GltfPrimitive(NamedTuple):
    """One primitive of a glTF as ``compress_gltf`` left it (the CLI's ``wfc gltf`` summary)."""

    mesh: int
    primitive: int
    compressed: bool
    vertices: int
    triangles: int
    accessor_bytes: int  # what its accessors held in the input
    stream_bytes: int  # its wfc stream, when compressed
    why_not: str  # why it was left as it was


def compress_gltf(
    data: Union[BytesLike, PathLike],
    *,
    output: str = "glb",
    quantization_bits: int = 14,
    level: int = 7,
    lossless: bool = False,
    normal_bits: Optional[int] = None,
    texcoord_bits: Optional[int] = None,
    color_bits: Optional[int] = None,
    generic_bits: Optional[int] = None,
    fallback: bool = False,
    verify: bool = False,
) -> Tuple[bytes, List[GltfPrimitive]]:
    """A glTF with its triangle primitives as wfc streams (the WFC_mesh_compression extension,
    format-spec/gltf-extension.md): the same bytes as the CLI's ``wfc gltf`` for the same file
    and options. Nodes, materials, textures, skins, animations and other primitives are kept.

    data: a .glb or .gltf file's path (a .gltf's buffers may be files beside it), or its bytes
        (a GLB when they start with ``glTF``, else .gltf JSON whose buffers are data: URIs).
    output: "glb", or "gltf" (JSON with its one buffer as a data: URI).
    quantization_bits, level, lossless, *_bits: as for ``encode``.
    fallback: keep the uncompressed data too (readers without the extension still read it).
    verify: decode every stream and check it against its primitive.
    Returns the file's bytes and, per primitive, what was done (``GltfPrimitive``).
    """
    if output not in ("glb", "gltf"):
        raise InvalidArgument(f"output must be 'glb' or 'gltf', got {output!r}")
    if isinstance(data, (str, os.PathLike)):
        path = os.fspath(data)
        raw = _bytes(_read_bytes(path))
        folder = os.path.dirname(path)
        folder = folder + "/" if folder else ""
        name, has_folder = path, True
    else:
        raw = _bytes(data)
        name, folder, has_folder = "glTF bytes", "", False
    binary = bytes(raw[:4]) == b"glTF"
    q, lossless, _ = _options(quantization_bits, lossless, None)
    bits = _attribute_bits(lossless, normal_bits, texcoord_bits, color_bits, generic_bits)
    out, primitives = _wfc.compress_gltf(raw, binary, name, folder, has_folder, q, int(level), lossless, bits,
                                         bool(fallback), bool(verify), output == "glb")
    return out, [GltfPrimitive(*p) for p in primitives]


def _is_trimesh(mesh: Any) -> bool:
    return type(mesh).__module__.split(".")[0] == "trimesh"


def save(path: PathLike, mesh: Any, *, drop_unrepresentable: bool = False, **encode_options: Any) -> None:
    """Write ``mesh`` (a Mesh, a trimesh.Trimesh, anything with ``vertices`` and ``faces``) to a
    mesh file (binary PLY and STL, ASCII OBJ and OFF, GLB, .gltf, exact for float32), or encode it into a
    .wfc stream with ``encode_options`` (the keyword arguments of :func:`encode`). The
    attributes of a Mesh go with it, with their kinds (those of a trimesh as
    :func:`from_trimesh` takes them); ``attributes=`` among the options replaces them. An
    attribute the file format cannot hold (normals in STL, generic values in OBJ or OFF) raises
    :class:`Unrepresentable`, or with ``drop_unrepresentable`` is left out with a
    ``RuntimeWarning`` naming it (as ``wfc decode`` does). Written atomically."""
    if _is_trimesh(mesh):
        mesh = from_trimesh(mesh)
    ext = _extension(path)
    if ext == "wfc":
        if drop_unrepresentable:
            raise TypeError("save: drop_unrepresentable applies to mesh files only (.wfc holds every attribute)")
        encode_options.setdefault("attributes", _mesh_attributes(mesh))
        data = encode(mesh.vertices, mesh.faces, **encode_options)
    elif ext in MESH_FORMATS:
        if encode_options:
            raise TypeError(f"save: encode options apply to .wfc files only, got {sorted(encode_options)}")
        v = _vertices(mesh.vertices)
        data, dropped = _wfc.write_mesh(v, _faces(mesh.faces), _attributes(_mesh_attributes(mesh), len(v)), ext,
                                        bool(drop_unrepresentable))
        if dropped:
            import warnings

            for message in dropped:
                warnings.warn(f"wfc.save: {os.fspath(path)}: {message}", RuntimeWarning, stacklevel=2)
    else:
        raise UnsupportedFileFormat(f"{os.fspath(path)}: unknown mesh file extension")
    _write_atomically(path, data)


# ---------------------------------------------------------------- trimesh


def from_trimesh(mesh: Any) -> Mesh:
    """A wfc.Mesh with a trimesh.Trimesh's vertices (as float32) and faces, in their order, and
    the per-vertex values trimesh holds: "normal" from ``vertex_normals`` only when trimesh has
    them (loaded, assigned, or computed by an earlier access; never computed here), "color"
    from ``visual.vertex_colors`` (RGBA uint8) when the visual is per-vertex colour, "texcoord"
    from ``visual.uv`` when it is a texture, and each entry of ``vertex_attributes`` (kind from
    its name; one the format cannot carry is left out with a warning)."""
    vertices = np.ascontiguousarray(mesh.vertices, dtype=np.float32)
    n = len(vertices)
    found: List[Tuple[str, str, Any]] = []
    cache = getattr(mesh, "_cache", None)
    if cache is not None and "vertex_normals" in cache:  # trimesh computes them lazily otherwise
        found.append(("normal", "normal", mesh.vertex_normals))
    visual = getattr(mesh, "visual", None)
    kind = getattr(visual, "kind", None)
    if kind == "vertex":
        found.append(("color", "color", visual.vertex_colors))
    elif kind == "texture" and getattr(visual, "uv", None) is not None:
        found.append(("texcoord", "texcoord", visual.uv))
    for name, values in dict(getattr(mesh, "vertex_attributes", None) or {}).items():
        found.append((str(name), _kind_of_name(str(name)), values))
    attributes: Dict[str, np.ndarray] = {}
    kinds: Dict[str, str] = {}
    for name, kind, values in found:
        if name in attributes:
            continue
        try:
            a = _attribute_values(values, f"trimesh vertex attribute {name!r}", kind, n)
        except WfcError as e:
            import warnings

            warnings.warn(f"wfc.from_trimesh: left out: {e.message}", RuntimeWarning, stacklevel=2)
            continue
        attributes[name] = a[:, 0] if a.shape[1] == 1 else a
        kinds[name] = kind
    return Mesh(vertices, np.ascontiguousarray(mesh.faces, dtype=np.uint32), attributes, kinds)


def to_trimesh(mesh: Mesh) -> Any:
    """A trimesh.Trimesh with process=False: no vertex merging, no reordering, no face removal,
    so its arrays are the mesh's (vertices as float64, trimesh's type). The first normal
    attribute becomes ``vertex_normals``; the first texcoord of 2 components a
    ``TextureVisuals(uv=...)``; else the first uint8 colour of 3 or 4 components
    ``vertex_colors``; every other attribute an entry of ``vertex_attributes`` under its name."""
    import trimesh

    kinds = getattr(mesh, "attribute_kinds", None) or {}
    normals = colors = uv = None
    extra: Dict[str, np.ndarray] = {}
    for name, a in (getattr(mesh, "attributes", None) or {}).items():
        kind = kinds.get(name, _kind_of_name(name))
        if kind == "normal" and normals is None:
            normals = a
        elif kind == "texcoord" and uv is None and a.ndim == 2 and a.shape[1] == 2:
            uv = a
        elif kind == "color" and colors is None and a.dtype == np.uint8 and a.ndim == 2 and a.shape[1] in (3, 4):
            colors = (name, a)
        else:
            extra[name] = a
    visual = None
    if uv is not None:
        visual = trimesh.visual.TextureVisuals(uv=uv)
        if colors is not None:  # a trimesh visual is colours or a texture, not both
            extra[colors[0]] = colors[1]
            colors = None
    return trimesh.Trimesh(vertices=mesh.vertices, faces=mesh.faces, vertex_normals=normals,
                           vertex_colors=None if colors is None else colors[1], visual=visual,
                           vertex_attributes=extra or None, process=False, validate=False)


def _check_error_classes() -> None:
    missing = [name for _, name in _wfc.error_names() if name not in ERROR_CLASSES]
    if missing:  # a newer C++ library than this package: raised as plain WfcError
        import warnings

        warnings.warn(f"wfc: no exception class for {missing}", RuntimeWarning)


_check_error_classes()
