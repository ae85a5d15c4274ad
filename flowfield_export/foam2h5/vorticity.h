// Fallback vorticity = curl U when the case has no `vorticity` field (erodem-case normally runs
// `postProcess -func vorticity`). Cell values: Gauss gradient over each cell's surface, split into
// the same fan triangles as the locator's tets, with face values from the point field (so wall
// points contribute their no-slip value); exact for a linear U. Point values: the mean of the
// adjacent cells' values (weighted by how many of a cell's faces hold the point).
#pragma once

#include "field_data.h"

namespace erodem::foam2h5 {

field::FieldArray compute_vorticity(const field::FieldMesh& mesh, const field::FieldArray& U);

} // namespace erodem::foam2h5
