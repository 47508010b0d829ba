// The correction stream (format-spec 7.1): the candidates to remove from
// the reconstruction's result, those to add, and the explicit faces.
#pragma once

#include <cstdint>
#include <vector>

#include "reconstruction/corrections.h"
#include "wfc/wfc.h"

namespace wfc {

void writeCorrections(const Corrections& corrections, std::vector<uint8_t>& out);
// Checks every rule of format-spec 7.1 against the reconstruction's result.
Status readCorrections(const uint8_t* data, size_t size, const std::vector<uint8_t>& accepted, uint32_t vertex_count,
                       uint64_t triangle_count, Corrections& out);

}  // namespace wfc
