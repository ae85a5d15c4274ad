// fix wear/siem's global restart data as one buffer of doubles (the per-particle contact state is
// a fix property/atom and goes into restart files on its own).
//
// Layout: format, number of meshes, then per mesh: triangle count, (id, E_shear, impacts) per
// triangle; then (format 2) the time of the last impacts file, the simulated time and the step at
// which the restart file was written, and per mesh: the number of impact rows not yet written,
// then the rows (ImpactRecord::kSize doubles each). Formats 1 (no impact data) and 2 (impact rows
// without the weight column, read as weight 1) are still read.
#pragma once

#include <stdexcept>
#include <vector>

#include "wear_siem_records.h"

namespace erodem::plugins {

struct WearSiemRestart {
  std::vector<std::vector<SiemTriangleTotals>> totals; // per mesh, by global triangle id
  bool has_impacts = true;                              // false: format 1 data
  double last_impacts_time = 0.0;                       // [s]
  double written_time = 0.0;                            // [s]
  double written_step = 0.0;
  std::vector<std::vector<double>> impact_rows;         // per mesh, ImpactRecord rows
};

constexpr int kWearSiemRestartFormat = 3;

std::vector<double> encode_wear_siem_restart(const WearSiemRestart& data);

// Throws std::runtime_error (message without the style name) on an unknown format or a mesh
// count other than `n_meshes`.
WearSiemRestart decode_wear_siem_restart(const double* buffer, int n_meshes);

} // namespace erodem::plugins
