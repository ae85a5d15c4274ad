// The two CSV files of fix wear/siem (docs/fix_wear_siem.md, "Output" and "Impacts file"): the
// per-triangle wear file and the per-impact file. Each starts with its schema line, then `#`
// comment lines (`# key = value` among them), a header row and the rows. Plain writers: the fix
// gathers the rows of all ranks and calls these on rank 0.
#pragma once

#include <string>
#include <vector>

namespace erodem::plugins {

// First line of each file, exactly (readers check the name and version).
constexpr const char* kTrianglesSchema = "# schema: erodem.wear_siem.triangles 2";
constexpr const char* kImpactsSchema = "# schema: erodem.wear_siem.impacts 3";

// Columns of a per-triangle row as gathered: id, cx, cy, cz, nx, ny, nz, area, E, impacts.
constexpr int kTriangleColumns = 10;

struct WearFileInfo {
  std::string mesh;     // fix mesh/surface ID
  double window_start;  // [s]
  double window_end;    // [s] (= time)
  double flow_pressure; // p [Pa]
  double k;             // eq. 27 factor
  double wall_density;  // [kg/m3]; <= 0: not given (written as nan)
  long step;
};

// rows: kTriangleColumns doubles per triangle, any order (sorted by id here). False if the file
// could not be written.
bool write_triangles_csv(const std::string& path, const WearFileInfo& info,
                         const std::vector<double>& rows);

struct ImpactsFileInfo {
  std::string mesh;
  double window_start; // [s]: the rows lie in (window_start, window_end]
  double window_end;   // [s] (= time)
  long step;
};

// rows: ImpactRecord::kSize doubles per impact (wear_siem_records.h), any order (sorted by time,
// particle, triangle here). False if the file could not be written.
bool write_impacts_csv(const std::string& path, const ImpactsFileInfo& info,
                       const std::vector<double>& rows);

} // namespace erodem::plugins
