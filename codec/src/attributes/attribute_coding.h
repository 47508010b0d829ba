// Vertex attributes between their values and the integer cells the streams
// code (format-spec 16): the encoder's choice of coding per attribute, and
// both directions of each coding.
#pragma once

#include <cstdint>
#include <vector>

#include "container/container.h"
#include "wfc/wfc.h"

namespace wfc {

// Checks an attribute of a mesh with vertex_count vertices (kind, type,
// components, data size, name length; octahedral coding needs finite
// normals), else kInvalidMesh or kInvalidArgument.
Status validateAttribute(const VertexAttribute& attribute, size_t vertex_count, size_t index);

// The descriptor the encoder writes for an attribute (format-spec 16.2):
//   integer types -> kCodingInteger when max - min < 2^31, else raw;
//   float32 with 0 bits, or with a value that is not finite -> raw;
//   normals -> octahedral (normal_bits): directions, decoded at length 1;
//   other float32 -> a grid with the kind's bits, origin the per-component
//     minimum, step the largest per-component extent / (2^bits - 1), as for
//     positions.
Status chooseAttributeCoding(const VertexAttribute& attribute, const EncodeOptions& options, AttributeHeader& out);

// The cells of the grid and integer codings, components per vertex, of the
// vertices in the order given (cells[i] from vertex order[i]).
void attributeCells(const VertexAttribute& attribute, const AttributeHeader& coding,
                    const std::vector<uint32_t>& order, std::vector<int32_t>& cells);

// The decoded attribute of cells (grid, integer): kCorruptStream if a grid
// cell decodes outside the float range.
Status attributeFromCells(const AttributeHeader& coding, const std::vector<int32_t>& cells, VertexAttribute& out);

// The descriptor's attribute, without values.
VertexAttribute emptyAttribute(const AttributeHeader& coding);

// For the octahedral coding: the cells of the normals (2 per vertex) in the
// order given, and the decoded normals of cells.
void normalCells(const VertexAttribute& attribute, int bits, const std::vector<uint32_t>& order,
                 std::vector<int32_t>& cells);
void normalsFromCells(const std::vector<int32_t>& cells, int bits, VertexAttribute& out);

// Raw coding: the values' bytes (little-endian) in the order given, and
// back. readRaw fails on a stream of the wrong size.
void rawBytes(const VertexAttribute& attribute, const std::vector<uint32_t>& order, std::vector<uint8_t>& out);
Status attributeFromRaw(const AttributeHeader& coding, const uint8_t* data, size_t size, uint32_t vertex_count,
                        VertexAttribute& out);

// The largest error a decoded value may have, per coding: half a grid step
// (grid), 0 (integer, raw), or the octahedral angle bound in radians.
double attributeErrorBound(const AttributeHeader& coding);

}  // namespace wfc
