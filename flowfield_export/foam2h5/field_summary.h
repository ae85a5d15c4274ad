// Human-readable summary of a field.h5 (sizes, patches, bounding box, gas properties, and the
// range and volume-weighted mean of each cell field), printed by `foam2h5 --summary`.
#pragma once

#include <ostream>

#include "field_data.h"

namespace erodem::foam2h5 {

void print_summary(std::ostream& out, const field::FieldData& data, const std::string& path);

} // namespace erodem::foam2h5
