// See field_summary.h. Vectors are summarised by their magnitude.
#include "field_summary.h"

#include <algorithm>
#include <cmath>
#include <iomanip>

namespace erodem::foam2h5 {

void print_summary(std::ostream& out, const field::FieldData& d, const std::string& path) {
  const field::FieldMesh& m = d.mesh;
  const std::int64_t nc = m.n_cells();
  out << "field " << path << "\n"
      << "  case " << d.source_case << ", time " << d.time << " s, OpenFOAM " << d.openfoam_version
      << ", written by " << d.created_by << " at " << d.created_at << "\n"
      << "  mesh: " << m.n_points() << " points, " << m.n_faces() << " faces, " << nc
      << " cells; bins " << m.bins.dims[0] << "x" << m.bins.dims[1] << "x" << m.bins.dims[2]
      << "\n";
  double volume = 0;
  for (double v : m.cell_volumes)
    volume += v;
  out << std::setprecision(6) << "  box [m]: (" << m.bounds_min[0] << " " << m.bounds_min[1] << " "
      << m.bounds_min[2] << ") .. (" << m.bounds_max[0] << " " << m.bounds_max[1] << " "
      << m.bounds_max[2] << "), volume " << volume << " m3\n";
  std::vector<std::int64_t> count(m.patch_names.size(), 0);
  for (std::int32_t p : m.face_patch)
    if (p >= 0) ++count[p];
  out << "  patches:";
  for (std::size_t p = 0; p < count.size(); ++p)
    out << " " << m.patch_names[p] << " (" << count[p] << " faces)";
  out << "\n  gas: rho " << d.rho << " kg/m3, nu " << d.nu << " m2/s, mu " << d.rho * d.nu
      << " Pa s\n";
  out << "  bend description: " << (d.bend_json.empty() ? "none" : "present") << "\n";
  for (const field::FieldArray& f : d.fields) {
    double lo = INFINITY, hi = -INFINITY, mean = 0;
    for (std::int64_t c = 0; c < nc; ++c) {
      double v = 0;
      for (int k = 0; k < f.components; ++k)
        v += f.cell[f.components * c + k] * f.cell[f.components * c + k];
      v = f.components == 1 ? f.cell[c] : std::sqrt(v);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      mean += v * m.cell_volumes[c];
    }
    out << "  " << std::left << std::setw(10) << f.name << std::right
        << (f.components == 3 ? "|.| " : "    ") << "min " << std::setw(12) << lo << "  max "
        << std::setw(12) << hi << "  mean " << std::setw(12) << mean / volume << "  [" << f.units
        << "]\n";
  }
}

} // namespace erodem::foam2h5
