# Type stubs of the extension wfc._wfc (python/src/wfc_module.cpp). Use the wfc package's
# functions (wfc/__init__.py), which check and convert their arguments, not these.
from typing import Any, Dict, List, Sequence, Tuple

import numpy as np
import numpy.typing as npt

# Attributes going in: (name as UTF-8 bytes, kind's number 0..3, an (n, k) array of float32,
# int8, uint8, int16, uint16, int32 or uint32); coming out: (name bytes, kind name, values
# (n, k), or (n,) when k is 1, of the stream's type).
_AttributeIn = Tuple[bytes, int, np.ndarray]
_AttributeOut = Tuple[bytes, str, np.ndarray]
_Mesh = Tuple[npt.NDArray[np.float32], npt.NDArray[np.uint32], List[_AttributeOut]]
# normal_bits, texcoord_bits, color_bits, generic_bits
_AttributeBits = Tuple[int, int, int, int]

def encode(vertices: np.ndarray, faces: np.ndarray, attributes: Sequence[_AttributeIn], quantization_bits: int,
           level: int, keep_order: bool, lossless: bool, has_grid: bool, gx: float, gy: float, gz: float,
           gstep: float, reconstruction: str, bits: _AttributeBits, weld: bool) -> bytes: ...
def decode(data: npt.NDArray[np.uint8], max_vertices: int, max_triangles: int, max_edges: int,
           max_memory_bytes: int, max_candidates: int, max_work: int) -> _Mesh: ...
def default_limits() -> Tuple[int, int, int, int, int, int]: ...
# "attributes": [(name bytes, kind, type, components, coding, bits, bytes), ...]
def read_info(data: npt.NDArray[np.uint8]) -> Dict[str, Any]: ...
def analyze(vertices: np.ndarray, faces: np.ndarray, quantization_bits: int, lossless: bool, has_grid: bool,
            gx: float, gy: float, gz: float, gstep: float, reconstruction: str) -> Dict[str, Any]: ...
def verify(vertices: np.ndarray, faces: np.ndarray, attributes: Sequence[_AttributeIn], decoded_vertices: np.ndarray,
           decoded_faces: np.ndarray, decoded_attributes: Sequence[_AttributeIn], quantization_bits: int,
           keep_order: bool, lossless: bool, has_grid: bool, gx: float, gy: float, gz: float, gstep: float,
           bits: _AttributeBits) -> Tuple[float, float]: ...
def read_mesh_file(path: str) -> _Mesh: ...
# (bytes, a message per attribute left out: only with drop)
def write_mesh(vertices: np.ndarray, faces: np.ndarray, attributes: Sequence[_AttributeIn], format: str,
               drop: bool) -> Tuple[bytes, List[str]]: ...
# (bytes, [(mesh, primitive, compressed, vertices, triangles, accessor_bytes, stream_bytes, why_not)])
def compress_gltf(data: npt.NDArray[np.uint8], binary: bool, name: str, folder: str, has_folder: bool,
                  quantization_bits: int, level: int, lossless: bool, bits: _AttributeBits, fallback: bool,
                  verify: bool, binary_out: bool) -> Tuple[bytes, List[Tuple[int, int, bool, int, int, int, int, str]]]: ...
def error_names() -> List[Tuple[int, str]]: ...
