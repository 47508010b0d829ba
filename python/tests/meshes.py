"""Meshes generated for the tests (the tests never read /work/shared), and an independent
check that a decoded mesh is the encoded one."""

from __future__ import annotations

from collections import Counter
from typing import Dict, List, Tuple

import numpy as np


def torus(n: int = 48, m: int = 24, r: float = 2.0) -> Tuple[np.ndarray, np.ndarray]:
    """A closed manifold torus, genus 1, consistently wound."""
    i, j = np.meshgrid(np.arange(n), np.arange(m), indexing="ij")
    a, b = 2 * np.pi * i / n, 2 * np.pi * j / m
    v = np.stack([(r + np.cos(b)) * np.cos(a), (r + np.cos(b)) * np.sin(a), np.sin(b)], -1).reshape(-1, 3)
    idx = lambda p, q: (p % n) * m + (q % m)  # noqa: E731
    i, j = i.ravel(), j.ravel()
    f = np.concatenate([np.stack([idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)], 1),
                        np.stack([idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)], 1)])
    return v.astype(np.float32), f.astype(np.uint32)


def grid(n: int = 20, hole: bool = True) -> Tuple[np.ndarray, np.ndarray]:
    """An open height field with a border and, optionally, a hole."""
    x, y = np.meshgrid(np.arange(n + 1), np.arange(n + 1), indexing="ij")
    z = 0.3 * np.sin(x * 0.7) * np.cos(y * 0.45)
    v = np.stack([x, y, z], -1).reshape(-1, 3) / n
    faces = []
    for a in range(n):
        for b in range(n):
            if hole and n // 3 <= a < n // 2 and n // 3 <= b < n // 2:
                continue
            p, q, r, s = a * (n + 1) + b, (a + 1) * (n + 1) + b, (a + 1) * (n + 1) + b + 1, a * (n + 1) + b + 1
            faces += [(p, q, r), (p, r, s)] if (a + b) % 2 else [(p, q, s), (q, r, s)]
    return v.astype(np.float32), np.array(faces, dtype=np.uint32)


def icosphere(subdivisions: int = 3) -> Tuple[np.ndarray, np.ndarray]:
    """A closed genus-0 sphere."""
    t = (1 + 5 ** 0.5) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
         (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
         (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
         (8, 6, 7), (9, 8, 1)]
    verts: List[Tuple[float, ...]] = [tuple(np.array(p) / np.linalg.norm(p)) for p in v]
    for _ in range(subdivisions):
        cache: Dict[Tuple[int, int], int] = {}

        def mid(a: int, b: int) -> int:
            key = (min(a, b), max(a, b))
            if key not in cache:
                p = (np.array(verts[a]) + np.array(verts[b])) / 2
                verts.append(tuple(p / np.linalg.norm(p)))
                cache[key] = len(verts) - 1
            return cache[key]

        nf = []
        for a, b, c in f:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = nf
    return np.array(verts, dtype=np.float32), np.array(f, dtype=np.uint32)


def nonmanifold() -> Tuple[np.ndarray, np.ndarray]:
    """A fin (three faces on one edge), a bowtie vertex, a face with a repeated vertex, a
    duplicate face, an unreferenced vertex, two components and a flipped face."""
    v, f = grid(6, hole=False)
    n = len(v)
    extra_v = np.array([[0.5, 0.5, 0.9], [0.5, 0.5, -0.9], [1.6, 0.0, 0.0], [1.6, 1.0, 0.2], [2.2, 0.5, 0.1],
                        [2.6, 0.0, 0.3], [2.6, 1.0, 0.0], [9.0, 9.0, 9.0]], dtype=np.float32)
    a, b = int(f[10][0]), int(f[10][1])  # an interior edge of the grid gets a fin
    extra_f = [(a, b, n), (b, a, n + 1), (n + 2, n + 3, n + 4), (n + 4, n + 5, n + 6), (n + 2, n + 2, n + 3),
               tuple(f[3]), tuple(f[5][::-1])]
    f = np.concatenate([f, np.array(extra_f, dtype=np.uint32)])
    return np.concatenate([v, extra_v]), f


def soup(vertices: int = 40, faces: int = 120, seed: int = 7) -> Tuple[np.ndarray, np.ndarray]:
    """Random triangles over few vertices: many 3-cycles that are not faces."""
    rng = np.random.default_rng(seed)
    v = rng.uniform(-1, 1, size=(vertices, 3)).astype(np.float32)
    f = np.array([rng.choice(vertices, 3, replace=False) for _ in range(faces)], dtype=np.uint32)
    return v, f


def one_triangle() -> Tuple[np.ndarray, np.ndarray]:
    return np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=np.float32), np.array([[0, 1, 2]], dtype=np.uint32)


def attributed_ply(path, v, f):
    """An ASCII PLY with normals, RGBA colours, texture coordinates and a generic property, the
    properties the mesh-file library names normal, color, texcoord and by their own name."""
    rng = np.random.default_rng(11)
    n = v / np.linalg.norm(v, axis=1, keepdims=True)
    rgba = rng.integers(0, 256, (len(v), 4))
    uv = rng.random((len(v), 2))
    quality = rng.random(len(v))
    lines = ["ply", "format ascii 1.0", f"element vertex {len(v)}"]
    lines += [f"property float {p}" for p in ("x", "y", "z", "nx", "ny", "nz")]
    lines += [f"property uchar {p}" for p in ("red", "green", "blue", "alpha")]
    lines += [f"property float {p}" for p in ("u", "v", "quality")]
    lines += [f"element face {len(f)}", "property list uchar int vertex_indices", "end_header"]
    for i in range(len(v)):
        values = [*(repr(float(x)) for x in v[i]), *(repr(float(np.float32(x))) for x in n[i]),
                  *(str(int(c)) for c in rgba[i]), *(repr(float(np.float32(x))) for x in (*uv[i], quality[i]))]
        lines.append(" ".join(values))
    lines += ["3 " + " ".join(str(int(x)) for x in face) for face in f]
    path.write_text("\n".join(lines) + "\n")


ALL = {
    "torus": torus,
    "grid_with_hole": grid,
    "icosphere": icosphere,
    "nonmanifold": nonmanifold,
    "soup": soup,
    "one_triangle": one_triangle,
}


def _rotated(face: Tuple[int, int, int]) -> Tuple[int, int, int]:
    k = face.index(min(face))
    return face[k:] + face[:k]  # the same winding, smallest corner first


def face_multiset(faces: np.ndarray) -> Counter:
    return Counter(_rotated(tuple(int(x) for x in face)) for face in faces)


def assert_same_mesh(vertices, faces, decoded, info, keep_order: bool) -> None:
    """Independent of wfc.verify: the decoded faces are the input's as a multiset with their
    winding (the same arrays with keep_order), positions within half a step (equal when
    lossless). The vertex correspondence comes from the grid cells of the positions."""
    v = np.asarray(vertices, dtype=np.float32)
    f = np.asarray(faces, dtype=np.int64)
    dv, df = decoded.vertices, decoded.faces.astype(np.int64)
    assert dv.dtype == np.float32 and df.dtype == np.int64 and decoded.faces.dtype == np.uint32
    assert dv.shape == v.shape and df.shape == f.shape
    if info.lossless:
        tol = 0.0
    else:
        step = info.grid_step
        tol = step / 2 + 4 * np.finfo(np.float32).eps * float(np.abs(v).max(initial=0) + 1)
    if keep_order:
        assert np.array_equal(df, f)
        assert float(np.abs(dv.astype(np.float64) - v).max(initial=0)) <= tol
        return
    if info.lossless:
        index_of = {row.tobytes(): i for i, row in enumerate(v)}
        assert len(index_of) == len(v), "test mesh has two vertices at one position"
        input_of = np.array([index_of[row.tobytes()] for row in dv], dtype=np.int64)
    else:
        # Each decoded vertex is matched with the input vertices of its cell and the cells
        # around it (the encoder's rounding at a cell's edge may differ from numpy's), and must
        # be within half a step of exactly one of them.
        origin = np.array(info.grid_origin, dtype=np.float64)
        cells_in = np.rint((v.astype(np.float64) - origin) / info.grid_step).astype(np.int64)
        by_cell: Dict[Tuple[int, ...], List[int]] = {}
        for i, c in enumerate(map(tuple, cells_in)):
            by_cell.setdefault(c, []).append(i)
        cells_out = np.rint((dv.astype(np.float64) - origin) / info.grid_step).astype(np.int64)
        around = [(a, b, c) for a in (-1, 0, 1) for b in (-1, 0, 1) for c in (-1, 0, 1)]
        matches = []
        for k, c in enumerate(cells_out):
            near = [i for d in around for i in by_cell.get((c[0] + d[0], c[1] + d[1], c[2] + d[2]), [])
                    if float(np.abs(v[i].astype(np.float64) - dv[k]).max()) <= tol]
            assert len(near) == 1, f"decoded vertex {k} is within half a step of {len(near)} input vertices"
            matches.append(near[0])
        input_of = np.array(matches, dtype=np.int64)
    assert len(set(input_of.tolist())) == len(input_of)
    assert float(np.abs(dv.astype(np.float64) - v[input_of]).max(initial=0)) <= tol
    assert face_multiset(input_of[df]) == face_multiset(f)
