// Unit normals on an octahedral grid (format-spec 16.4): a direction is
// projected onto the octahedron |x| + |y| + |z| = 1, the lower half folded
// over the upper, and the square [-1, 1]^2 sampled at 2^bits - 1 steps per
// side. Decoding is defined in double with one rounding per operation (the
// codec is compiled with -ffp-contract=off), so every decoder gives the
// same float32 normal.
#pragma once

#include <cstdint>
#include <vector>

namespace wfc {

// The cell (u, v), each in 0 .. 2^bits - 1, nearest to direction n (any
// length > 0; a zero vector gives the cell of (0, 0, 1)).
void octahedralCell(const double n[3], int bits, int32_t cell[2]);

// The unit normal of a cell, as float32.
void octahedralNormal(const int32_t cell[2], int bits, float out[3]);

// The largest angle, in radians, between a unit direction and the normal
// of its cell: 5 / 2^bits (format-spec 16.4). Measured over 3 million
// random directions and a sweep of the square at an eighth of a cell: at
// most 4.93 / 2^bits (bits 2), 4.41 / 2^bits (4), 4.26 / 2^bits (8: 0.95
// degrees), 4.22 / 2^bits (10 and above).
inline double octahedralAngleBound(int bits) { return 5.0 / double(int64_t(1) << bits); }

// Per vertex, the sum of the (area-weighted) normals of the faces around
// it, from positions (x y z per vertex) and triangles (corners in winding
// order); faces with a repeated vertex add nothing. 3 doubles per vertex.
void faceNormalSums(uint32_t vertex_count, const float* positions, const uint32_t* triangles, uint64_t triangle_count,
                    std::vector<double>& sums);

}  // namespace wfc
