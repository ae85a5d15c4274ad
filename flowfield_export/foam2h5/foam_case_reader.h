// Reads one time of an OpenFOAM case with VTK's vtkOpenFOAMReader into the field.h5 schema's
// in-memory form: the polyhedral mesh (faces rebuilt from the VTK cells, owner/neighbour, patches),
// cell fields and point fields (VTK's cell-to-point with boundary values, so wall points carry
// the no-slip value). Throws CaseError with one line on any problem.
#pragma once

#include <string>

#include "case_files.h"
#include "field_data.h"

namespace erodem::foam2h5 {

// Fields foam2h5 exports when the case has them (U is required).
inline const char* const kExportedFields[] = {"U", "p", "k", "epsilon", "nut", "vorticity"};

// Fills data.mesh (topology + geometry) and data.fields; leaves the provenance attributes alone.
void read_foam_case(const std::string& case_dir, const TimeDir& time, field::FieldData& data);

} // namespace erodem::foam2h5
