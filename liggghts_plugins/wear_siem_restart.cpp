// fix wear/siem's restart buffer (see wear_siem_restart.h).
#include "wear_siem_restart.h"

#include <string>

namespace erodem::plugins {

namespace {
constexpr int kFormatNoImpacts = 1;
constexpr int kFormatNoWeight = 2;  // impact rows of ImpactRecord::kSizeWithoutWeight doubles
constexpr int kTotalsColumns = 3; // id, E_shear, impacts
} // namespace

std::vector<double> encode_wear_siem_restart(const WearSiemRestart& data) {
  std::vector<double> buffer = {static_cast<double>(kWearSiemRestartFormat),
                                static_cast<double>(data.totals.size())};
  for (const auto& mesh : data.totals) {
    buffer.push_back(static_cast<double>(mesh.size()));
    for (const SiemTriangleTotals& row : mesh)
      buffer.insert(buffer.end(), {static_cast<double>(row.id), row.energy, row.impacts});
  }
  buffer.insert(buffer.end(), {data.last_impacts_time, data.written_time, data.written_step});
  for (size_t m = 0; m < data.totals.size(); ++m) {
    const std::vector<double> none;
    const std::vector<double>& rows = m < data.impact_rows.size() ? data.impact_rows[m] : none;
    buffer.push_back(static_cast<double>(rows.size() / ImpactRecord::kSize));
    buffer.insert(buffer.end(), rows.begin(), rows.end());
  }
  return buffer;
}

WearSiemRestart decode_wear_siem_restart(const double* list, int n_meshes) {
  const int format = static_cast<int>(list[0]);
  if (format != kWearSiemRestartFormat && format != kFormatNoImpacts && format != kFormatNoWeight)
    throw std::runtime_error("restart data has an unknown format (" + std::to_string(list[0]) +
                             ")");
  const int stored = static_cast<int>(list[1]);
  if (stored != n_meshes)
    throw std::runtime_error("restart data holds " + std::to_string(stored) +
                             " mesh(es), this fix names " + std::to_string(n_meshes) +
                             "; name the same meshes as before the restart");
  WearSiemRestart data;
  size_t pos = 2;
  for (int m = 0; m < n_meshes; ++m) {
    const int n_rows = static_cast<int>(list[pos++]);
    std::vector<SiemTriangleTotals> rows(n_rows);
    for (int r = 0; r < n_rows; ++r, pos += kTotalsColumns)
      rows[r] = {static_cast<int>(list[pos]), list[pos + 1], list[pos + 2]};
    data.totals.push_back(std::move(rows));
  }
  data.has_impacts = format != kFormatNoImpacts;
  data.impact_rows.resize(n_meshes);
  if (!data.has_impacts) return data;
  data.last_impacts_time = list[pos++];
  data.written_time = list[pos++];
  data.written_step = list[pos++];
  const size_t stored_size = format == kFormatNoWeight ? ImpactRecord::kSizeWithoutWeight
                                                        : ImpactRecord::kSize;
  for (int m = 0; m < n_meshes; ++m) {
    const size_t n_stored = static_cast<size_t>(list[pos++]);
    std::vector<double>& rows = data.impact_rows[m];
    rows.reserve(n_stored * ImpactRecord::kSize);
    for (size_t r = 0; r < n_stored; ++r, pos += stored_size) {
      rows.insert(rows.end(), list + pos, list + pos + stored_size);
      if (stored_size < ImpactRecord::kSize) rows.push_back(1.0);  // originals: weight 1
    }
  }
  return data;
}

} // namespace erodem::plugins
