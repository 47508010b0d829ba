// Test meshes for the wfc round-trip tests, and the comparisons that decide
// whether a decoded mesh is "the same" as the encoded one.
//
// Every generator says what it breaks in the naive reconstruction "every
// 3-cycle of the edge graph is a face" (seed paper, section 3): false
// triangles (3-cycles that are not faces) the naive decoder would add, and
// faces it would lose (duplicates, faces with a repeated vertex). Closed
// orientable models are wound consistently with outward normals.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "wfc/wfc.h"

namespace wfc_test {

using Triple = std::array<uint32_t, 3>;
using Edge = std::pair<uint32_t, uint32_t>;  // first < second

// ---------------------------------------------------------------------------
// Generators.

// Closed manifold genus 0. Icosahedron subdivided `level` times (level 2: 162
// vertices, 320 faces). Every 3-cycle is a face: the control case that the
// naive algorithm gets right and that must cost zero corrections.
wfc::Mesh icosphere(int level);
// Unit cube, 12 triangles, quad diagonals through corners 0 and 7: no false
// triangle.
wfc::Mesh cube();
// Unit cube whose diagonals form the inscribed tetrahedron {0,3,5,6}: the
// neighbours of each odd corner are joined by three diagonals, so the 4 faces
// of that tetrahedron are false triangles.
wfc::Mesh cubeWithTetrahedronDiagonals();
wfc::Mesh tetrahedron();
// n x m quads in the plane z = 0, each split into 2 triangles. Open surface:
// the border edges are in one face only.
wfc::Mesh triangulatedGrid(int n, int m);
// icosphere(2) without its first face: the hole's rim is a 3-cycle, so the
// naive decoder fills the hole (1 false triangle).
wfc::Mesh icosphereWithHole();
// icosphere(1) and a smaller, shifted icosphere(1): two components.
wfc::Mesh twoDisjointSpheres();
// `pages` triangles on the edge (0,1): a non-manifold edge in `pages` faces.
wfc::Mesh book(int pages);
// Two tetrahedra touching at one vertex (a bow-tie of solids): a
// non-manifold vertex whose link is two cycles.
wfc::Mesh tetrahedraSharingVertex();
// Two triangles sharing only a vertex.
wfc::Mesh trianglesSharingVertex();
// Tetrahedron with face 0 three times and face 1 twice (the copy starting at
// another corner). The naive decoder yields each 3-cycle once and loses 3.
wfc::Mesh duplicateFaces();
// Tetrahedron with face 0 repeated with opposite winding: one 3-cycle, two
// faces of opposite orientation.
wfc::Mesh duplicateFaceOppositeWinding();
// Tetrahedron plus faces with a repeated vertex: (a,a,b) on an existing edge,
// (a,b,a) whose edge is in no other face, (a,a,a) on a used vertex and on a
// vertex no other face uses, and a repeated (a,a,b). None is a 3-cycle.
wfc::Mesh facesWithRepeatedVertex();
// One triangle plus unreferenced vertices, one of them first (index 0) and
// one far outside the triangle (it alone sets the bounding box's max).
wfc::Mesh isolatedVertices();
// Vertices, no faces: the edge graph is empty.
wfc::Mesh pointCloud();
wfc::Mesh emptyMesh();
wfc::Mesh singleTriangle();

// The paper's models (seed sections 3 to 5).

// "4D-Cube" (Fig. 1) with triangulated faces: outer cube (+-2)^3, inner cube
// (+-1)^3, their corners joined; the solid is the four frusta around the z
// axis, i.e. a cube with a square (tapered) tunnel along z through the inner
// cube. 16 quads, 32 triangles, genus 1. Untriangulated, the wire-frame is
// ambiguous (the tunnel could run along x, y or z); with the diagonals it is
// not, and the naive algorithm is right (no false triangle, seed 4.1).
wfc::Mesh fourDCube();
// Fig. 6a / Fig. 8: three triangular prisms mitred into a ring around the z
// axis (9 vertices, 18 faces, genus 1). 9 false triangles: the 3 corner
// cross-sections, the 3 longitudinal loops (each profile vertex's path around
// the ring is a 3-cycle) and the 3 helical loops of quad diagonals (each
// segment's diagonal steps one profile vertex on, and 3 steps close the loop).
// The paper counts 4 for its triangulation; this one is harder.
wfc::Mesh triangularRingTriangularProfile();
// Fig. 6b: the same ring with a square profile (12 vertices, 24 faces). The
// corner cross-sections are 4-cycles; the 4 longitudinal loops are false
// triangles.
wfc::Mesh triangularRingSquareProfile();
// Fig. 2: T_ABCD u T_ABCE with D and E on opposite sides of ABC: a triangular
// bipyramid, 6 faces; ABC is a false triangle inside the solid.
wfc::Mesh tetrahedraUnion();
// Fig. 3: T_ABCD - T_ABCE with E inside T_ABCD: a tetrahedron with a
// tetrahedral dent whose mouth is ABC. Closed, 6 faces; the false triangle ABC
// would close the dent.
wfc::Mesh tetrahedraDifference();
// T_ABCD, T_ABCE, T_ABCF (seed 4.1 names T_ABCF but draws no figure). Decided
// here: the complex of the 9 side faces of the three tetrahedra, each oriented
// outward of its own tetrahedron, base ABC in none. D and F lie above ABC with
// T_ABCD inside T_ABCF, so faces meet only along AB, BC, CA; those three edges
// are each in 3 faces (non-manifold) and ABC is a false triangle.
wfc::Mesh threeTetrahedraOnFace();
// Fig. 4: a triangular prism of two segments (caps at both ends, 14 faces).
// The middle cross-section is a false triangle.
wfc::Mesh twoSegmentPrism();
// Fig. 9 with Table 2's coordinates: A..E = vertices 0..4 (paper IDs 1..5).
// Table 1 has no edge 1-5, so the tetrahedra are {1,2,3,4} and {2,3,4,5}
// glued on 234: faces 123, 124, 134, 235, 245, 345, wound outward. 234 is the
// false triangle.
wfc::Mesh paperFig9JoinedTetrahedra();
// Table 1 of the seed, 1-based vertex IDs, in table order.
std::vector<Edge> paperTable1Edges();

// Csaszar / Moebius 7-vertex torus: the edge graph is K7, all 35 triples are
// 3-cycles, 14 are faces (vertex i: (i, i+1, i+3) and (i, i+3, i+2) mod 7; the
// second family is wound against the brief's (i, i+2, i+3) so that the
// orientation is consistent). 21 false triangles; every edge is in 5 3-cycles,
// so no stage of the paper applies cleanly. Positions are on a torus but do
// not embed it (the surface self-intersects).
wfc::Mesh csaszarTorus();
// Tetrahedron whose faces are each split into three (new vertex at the face
// centroid, pushed outward), `depth` times. Every split face stays a 3-cycle:
// 4 (3^depth - 1) / 2 false triangles, all separating.
wfc::Mesh stackedTriangulation(int depth);

// Beyond the brief, for properties the codec promises.

// cube() with corner 7 split into two vertices at the same position (a seam:
// the x = 1 face uses the copy) plus an unreferenced copy of corner 0. Only
// connectivity tells the coincident vertices apart.
wfc::Mesh coincidentVertices();
// Moebius strip of `segments` quads: non-orientable, so no consistent winding
// exists and winding propagation must fail somewhere.
wfc::Mesh mobiusStrip(int segments);
// icosphere(1) with every fifth face reversed: inconsistent winding on an
// orientable surface.
wfc::Mesh inconsistentlyOrientedSphere();
// Tetrahedron with -0.0, subnormal and non-dyadic coordinates: lossless mode
// must keep their bits.
wfc::Mesh specialFloats();

// Every generator above, named for test parameters.
struct NamedMesh {
  std::string name;
  wfc::Mesh mesh;
  // 3-cycles of the edge graph that are not faces (what the naive decoder
  // adds); checked by a test so that the documentation stays true.
  size_t false_triangles = 0;
  // Each edge in exactly one face each way and positive signed volume.
  bool closed_outward = false;
  // Has faces with a repeated vertex: their edges in the wire-frame are the
  // codec's choice, so edge and 3-cycle counts are not checked.
  bool has_repeated_vertex_faces = false;
  // Two distinct vertices at the same position: canonical-mode comparisons
  // fall back to position classes, and vertex-order independence is not
  // asked (ties between coincident vertices may follow input order).
  bool has_coincident_vertices = false;
};
const std::vector<NamedMesh>& allTestMeshes();
const NamedMesh& testMesh(const std::string& name);

// ---------------------------------------------------------------------------
// Mesh facts.

// The triple rotated (winding kept) to its lexicographically smallest
// rotation, so its smallest index comes first.
Triple canonicalTriple(Triple t);
// All faces as canonical triples, sorted: the face multiset with winding.
std::vector<Triple> canonicalFaces(const wfc::Mesh& mesh);
// Undirected edges of the faces, sorted, without self-loops.
std::vector<Edge> uniqueEdges(const wfc::Mesh& mesh);
// 3-cycles of the graph given by `edges` as sorted triples (a < b < c).
std::vector<Triple> triangleCycles(const std::vector<Edge>& edges);
// 3-cycles of the mesh's edge graph whose vertex set is no face's.
std::vector<Triple> falseTriangles(const wfc::Mesh& mesh);
// Number of faces on each undirected edge (faces with a repeated vertex
// count once per distinct edge).
std::vector<std::pair<Edge, int>> edgeFaceCounts(const wfc::Mesh& mesh);
// Sum over faces of det(a, b, c) / 6: positive for a closed surface wound
// outward.
double signedVolume(const wfc::Mesh& mesh);
// True when every directed edge of a non-degenerate face occurs once and its
// reverse once.
bool isConsistentlyOrientedClosed(const wfc::Mesh& mesh);

// ---------------------------------------------------------------------------
// Mesh transforms that must not change a canonical stream.

wfc::Mesh shuffleFaces(const wfc::Mesh& mesh, uint32_t seed);
// Face i starts at its corner (i + 1) % 3, winding kept.
wfc::Mesh rotateCorners(const wfc::Mesh& mesh);
wfc::Mesh permuteVertices(const wfc::Mesh& mesh, uint32_t seed);

// ---------------------------------------------------------------------------
// Position grids and comparisons.

// Draco's grid computed in double: origin = per-axis min, step = largest
// extent / (2^bits - 1). step is 0 for a mesh without vertices or extent.
struct Grid {
  double origin[3] = {0, 0, 0};
  double step = 0;
};
Grid dracoGrid(const wfc::Mesh& mesh, int bits);

// How decoded positions must relate to the original ones.
struct PositionCheck {
  bool lossless = false;  // bit-exact floats
  Grid grid;              // otherwise within grid.step / 2 (plus float rounding)
};
PositionCheck losslessCheck();
PositionCheck quantizedCheck(const wfc::Mesh& original, int bits);

// keep_order: same vertex count and order (positions per index), same
// triangle array (face order and first corners).
::testing::AssertionResult sameMeshInOrder(const wfc::Mesh& original, const wfc::Mesh& decoded,
                                           const PositionCheck& check);

// Canonical mode: same mesh up to a vertex permutation. Each decoded vertex is
// matched to the class of original vertices at its position (bits when
// lossless, otherwise the only class within half a step); faces are compared
// as multisets of class triples with winding, and the number of vertices in
// each class must agree. When no two original vertices share a position this
// is exact equality up to permutation; otherwise coincident vertices are
// interchangeable. Fails if two original classes are too close to tell apart.
::testing::AssertionResult sameMeshUpToVertexPermutation(const wfc::Mesh& original,
                                                         const wfc::Mesh& decoded,
                                                         const PositionCheck& check);

}  // namespace wfc_test
