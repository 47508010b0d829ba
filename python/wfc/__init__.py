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

Every codec error is a :class:`WfcError` subclass carrying the stable ``name`` and ``code``.
``encode``, ``decode``, ``load`` and ``save`` release the GIL while the codec runs.
"""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass, field, fields
from typing import Any, Dict, Mapping, NamedTuple, Optional, Sequence, Tuple, Union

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
    "Mesh", "DecodeLimits", "StreamInfo", "StreamSize", "CheckReport",
    "encode", "decode", "info", "check", "verify", "load", "save", "from_trimesh", "to_trimesh",
    "MESH_FORMATS", "ERROR_CLASSES", "WfcError", "InvalidArgument", "InvalidMesh", "Unrepresentable",
    "Truncated", "BadMagic", "UnsupportedVersion", "ReservedBitsSet", "ChecksumMismatch", "CorruptStream",
    "TrailingBytes", "LimitExceeded", "DecompressionFailed", "IoError", "UnsupportedFileFormat",
    "MalformedFile", "StrictViolation",
]

ArrayLike = Any  # anything numpy.asarray reads as an (n, 3) array
BytesLike = Union[bytes, bytearray, memoryview, np.ndarray]
PathLike = Union[str, "os.PathLike[str]"]
Grid = Tuple[float, float, float, float]

#: Mesh file extensions that load() and save() read and write besides ".wfc".
MESH_FORMATS = ("ply", "obj", "off", "stl")

_VERTEX_DTYPES = (np.dtype(np.float32), np.dtype(np.float64))
_FACE_DTYPES = (np.dtype(np.uint32), np.dtype(np.int32), np.dtype(np.int64), np.dtype(np.uint64))


@dataclass(eq=False)
class Mesh:
    """A triangle mesh as numpy arrays: ``vertices`` float32 (n, 3) and ``faces`` uint32 (m, 3),
    each face's corners in its winding order. What :func:`decode` and :func:`load` return;
    :func:`save` and :func:`to_trimesh` take it (or anything with ``vertices`` and ``faces``)."""

    vertices: np.ndarray
    faces: np.ndarray

    @property
    def vertex_count(self) -> int:
        return int(len(self.vertices))

    @property
    def face_count(self) -> int:
        return int(len(self.faces))

    def __repr__(self) -> str:
        return f"wfc.Mesh({self.vertex_count} vertices, {self.face_count} faces)"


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
    attributes: Optional[Mapping[str, ArrayLike]] = None,
) -> bytes:
    """Encode a mesh into a wfc stream: the same bytes as ``wfc encode`` for the same mesh and
    options (``-q``, ``--level``, ``--keep-order``, ``--lossless``, ``--grid X,Y,Z,STEP``,
    ``--reconstruct``).

    quantization_bits: 1..30 on Draco's grid (a cube whose side is the largest bounding-box
        extent, step = extent / (2**bits - 1)); ignored when ``lossless``.
    level: compression effort 0..10, like Draco's compression level.
    keep_order: keep vertex order, face order and each face's first corner (otherwise the
        order is canonical: the decoded faces are the same multiset, with their winding).
    lossless: keep float32 positions bit for bit.
    grid: (x, y, z, step): quantize on this grid instead, so that chunks of one model share it
        (x, y, z are rounded to float32, as the CLI does).
    reconstruction: "propagate" (default) or "paper" (Skala's stages 1-4).
    attributes: not supported yet (per-vertex attributes need a format change).
    """
    if attributes is not None:
        raise NotImplementedError("wfc.encode: attributes are not supported by this format version yet")
    q, lossless, grid_args = _options(quantization_bits, lossless, grid)
    return _wfc.encode(_vertices(vertices), _faces(faces), q, int(level), bool(keep_order), lossless, *grid_args,
                       str(reconstruction))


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
    its error (Truncated, ChecksumMismatch, CorruptStream, ...), never a partial mesh."""
    vertices, faces = _wfc.decode(_bytes(data), *_limits(limits))
    return Mesh(vertices, faces)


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
) -> Tuple[float, float]:
    """Is ``decoded`` (a Mesh) exactly the mesh (vertices, faces) encoded with these options? The
    same faces with their winding under the canonical vertex order (the same arrays with
    keep_order), positions within half a step (bit for bit when lossless). Raises
    :class:`InvalidMesh` with the first difference; returns (largest position error, step)."""
    q, lossless, grid_args = _options(quantization_bits, lossless, grid)
    return _wfc.verify(_vertices(vertices), _faces(faces), _vertices(decoded.vertices), _faces(decoded.faces), q,
                       bool(keep_order), lossless, *grid_args)


# ---------------------------------------------------------------- files


def _extension(path: PathLike) -> str:
    return os.path.splitext(os.fspath(path))[1].lower().lstrip(".")


def load(path: PathLike, *, limits: Union[None, DecodeLimits, Mapping[str, int]] = None) -> Mesh:
    """Read a mesh file (.ply .obj .off .stl, with wfc's own strict readers: polygons
    fan-triangulated, every face and vertex kept, STL corners welded when bitwise equal) or
    decode a .wfc stream (``limits`` as for :func:`decode`)."""
    if _extension(path) == "wfc":
        return decode(_read_bytes(path), limits=limits)
    if limits is not None:
        raise TypeError("load: limits apply to .wfc streams only")
    vertices, faces = _wfc.read_mesh_file(os.fspath(path))
    return Mesh(vertices, faces)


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


def save(path: PathLike, mesh: Any, **encode_options: Any) -> None:
    """Write ``mesh`` (a Mesh, a trimesh.Trimesh, anything with ``vertices`` and ``faces``) to a
    mesh file (binary PLY and STL, ASCII OBJ and OFF, exact for float32), or encode it into a
    .wfc stream with ``encode_options`` (the keyword arguments of :func:`encode`). Written
    atomically."""
    ext = _extension(path)
    if ext == "wfc":
        data = encode(mesh.vertices, mesh.faces, **encode_options)
    elif ext in MESH_FORMATS:
        if encode_options:
            raise TypeError(f"save: encode options apply to .wfc files only, got {sorted(encode_options)}")
        data = _wfc.write_mesh(_vertices(mesh.vertices), _faces(mesh.faces), ext)
    else:
        raise UnsupportedFileFormat(f"{os.fspath(path)}: unknown mesh file extension")
    _write_atomically(path, data)


# ---------------------------------------------------------------- trimesh


def from_trimesh(mesh: Any) -> Mesh:
    """A wfc.Mesh with a trimesh.Trimesh's vertices (as float32) and faces, in their order."""
    return Mesh(np.ascontiguousarray(mesh.vertices, dtype=np.float32),
                np.ascontiguousarray(mesh.faces, dtype=np.uint32))


def to_trimesh(mesh: Mesh) -> Any:
    """A trimesh.Trimesh with process=False: no vertex merging, no reordering, no face removal,
    so its arrays are the mesh's (vertices as float64, trimesh's type)."""
    import trimesh

    return trimesh.Trimesh(vertices=mesh.vertices, faces=mesh.faces, process=False, validate=False)


def _check_error_classes() -> None:
    missing = [name for _, name in _wfc.error_names() if name not in ERROR_CLASSES]
    if missing:  # a newer C++ library than this package: raised as plain WfcError
        import warnings

        warnings.warn(f"wfc: no exception class for {missing}", RuntimeWarning)


_check_error_classes()
