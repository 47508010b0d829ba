// Large inputs: Loop subdivision through OpenMesh, the only place in the
// benchmark that talks to OpenMesh.
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>

#include "bench_mesh.h"

namespace wfc_bench {
namespace {

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;

wfc::Mesh toArrays(const TriMesh& om) {
  wfc::Mesh m;
  m.positions.reserve(3 * om.n_vertices());
  for (const auto vh : om.vertices()) {
    const auto& p = om.point(vh);
    m.positions.insert(m.positions.end(), {p[0], p[1], p[2]});
  }
  m.triangles.reserve(3 * om.n_faces());
  for (const auto fh : om.faces())
    for (const auto vh : om.fv_range(fh)) m.triangles.push_back(uint32_t(vh.idx()));
  return m;
}

}  // namespace

bool loopSubdivide(const BenchMesh& base, const std::vector<int>& steps, std::vector<BenchMesh>& out,
                   std::string& error) {
  TriMesh om;
  std::vector<TriMesh::VertexHandle> handles;
  handles.reserve(base.mesh.vertexCount());
  for (size_t i = 0; i < base.mesh.vertexCount(); ++i) {
    const float* p = &base.mesh.positions[3 * i];
    handles.push_back(om.add_vertex(TriMesh::Point(p[0], p[1], p[2])));
  }
  for (size_t k = 0; k < base.mesh.triangleCount(); ++k) {
    const uint32_t* t = &base.mesh.triangles[3 * k];
    if (!om.add_face(handles[t[0]], handles[t[1]], handles[t[2]]).is_valid()) {
      error = base.name + ": OpenMesh refuses face " + std::to_string(k) + " (not a manifold mesh)";
      return false;
    }
  }
  OpenMesh::Subdivider::Uniform::LoopT<TriMesh> loop;
  int done = 0;
  for (int want : steps) {
    if (want > done) {
      loop.attach(om);
      loop(size_t(want - done));
      loop.detach();
      done = want;
    }
    BenchMesh m;
    m.name = base.name + "_loop" + std::to_string(want);
    m.source = "large";
    m.note = base.name + " after " + std::to_string(want) + " Loop subdivision steps (OpenMesh LoopT)";
    m.mesh = toArrays(om);
    out.push_back(std::move(m));
  }
  return true;
}

}  // namespace wfc_bench
