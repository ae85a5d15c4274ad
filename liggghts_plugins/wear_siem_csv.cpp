// The CSV files of fix wear/siem (see wear_siem_csv.h; read by cases/post/erodem_post/wearfile.py
// and impacts.py).
#include "wear_siem_csv.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>

#include "physics/constants.h"
#include "physics/siem.h"
#include "wear_siem_records.h"

namespace erodem::plugins {

namespace {
constexpr double kRadToDeg = 180.0 / physics::kPi;
} // namespace

bool write_triangles_csv(const std::string& path, const WearFileInfo& info,
                         const std::vector<double>& all) {
  std::vector<const double*> rows;
  for (size_t r = 0; r + kTriangleColumns <= all.size(); r += kTriangleColumns)
    rows.push_back(&all[r]);
  std::sort(rows.begin(), rows.end(), [](const double* a, const double* b) { return a[0] < b[0]; });

  const double window = info.window_end - info.window_start;
  std::ofstream out(path);
  out << std::setprecision(10);
  out << kTrianglesSchema << "\n"
      << "# erodem wear/siem: shear impact energy wear (docs/model.md eqs. 27-28)\n"
      << "# mesh = " << info.mesh << "\n"
      << "# window_start_s = " << info.window_start << "\n"
      << "# window_end_s = " << info.window_end << "\n"
      << "# flow_pressure_Pa = " << info.flow_pressure << "\n"
      << "# k = " << info.k << "\n"
      << "# wall_density_kg_m3 = ";
  if (info.wall_density > 0.0)
    out << info.wall_density;
  else
    out << "nan";
  out << "\n# time = " << info.window_end << "\n"
      << "# step = " << info.step << "\n"
      << "# units: tri = global triangle id (STL order); c = centroid [m]; n = unit normal; "
         "W = E_shear/(k p) [m3]; rate = W/(area (window_end - window_start)) [m/s]; "
         "mass_rate = wall_density * rate [kg/(m2 s)]\n"
      << "tri,cx_m,cy_m,cz_m,nx,ny,nz,area_m2,E_shear_J,W_m3,impacts,rate_m_s,"
         "mass_rate_kg_m2_s\n";
  for (const double* r : rows) {
    const double volume = physics::siem_removed_volume(r[8], info.flow_pressure, info.k);
    const double rate = window > 0.0 ? volume / (r[7] * window) : 0.0;
    out << static_cast<long>(r[0]);
    for (int c = 1; c < 8; ++c)
      out << ',' << r[c];
    out << ',' << r[8] << ',' << volume << ',' << static_cast<long>(r[9]) << ',' << rate << ',';
    if (info.wall_density > 0.0)
      out << info.wall_density * rate;
    else
      out << "nan";
    out << '\n';
  }
  return out.good();
}

bool write_impacts_csv(const std::string& path, const ImpactsFileInfo& info,
                       const std::vector<double>& all) {
  constexpr int kSize = ImpactRecord::kSize;
  // Sorted by (time, particle, triangle): the order in which ranks and triangles were visited
  // does not show, so 1 and 2 ranks write the same file.
  std::vector<const double*> rows;
  rows.reserve(all.size() / kSize);
  for (size_t r = 0; r + kSize <= all.size(); r += kSize)
    rows.push_back(&all[r]);
  std::sort(rows.begin(), rows.end(), [](const double* a, const double* b) {
    return std::lexicographical_compare(a, a + ImpactRecord::kTriangle + 1, b,
                                        b + ImpactRecord::kTriangle + 1);
  });

  FILE* out = std::fopen(path.c_str(), "w");
  if (out == nullptr) return false;
  std::fprintf(out,
               "%s\n"
               "# erodem fix wear/siem impacts: one row per particle-wall impact (a contact "
               "that begins)\n"
               "# mesh = %s\n# window_start_s = %.12g\n# window_end_s = %.12g\n"
               "# time = %.12g\n# step = %ld\n# impacts = %zu\n",
               kImpactsSchema, info.mesh.c_str(), info.window_start, info.window_end,
               info.window_end, info.step, rows.size());
  std::fprintf(out,
               "# units: time_s [s] (end of the step in which the contact begins); particle: "
               "atom tag; tri: global triangle id (STL order); x_m,y_m,z_m: contact point "
               "[m]; nx,ny,nz: unit vector particle centre -> contact point (into the wall); "
               "vx_m_s,vy_m_s,vz_m_s: particle centre velocity relative to the wall [m/s]; "
               "speed_m_s: its magnitude; normal_speed_m_s: its component along n (> 0 "
               "towards the wall); tangential_speed_m_s: magnitude of the rest [m/s]; "
               "angle_deg: atan2(normal, tangential) [deg] (90 head-on, 0 grazing); radius_m "
               "[m]; weight: originals the particle stands for (alpha^3 under "
               "coarsegraining, 1 without)\n");
  std::fprintf(out, "time_s,particle,tri,x_m,y_m,z_m,nx,ny,nz,vx_m_s,vy_m_s,vz_m_s,speed_m_s,"
                    "normal_speed_m_s,tangential_speed_m_s,angle_deg,radius_m,weight\n");
  for (const double* r : rows) {
    const double* n = r + ImpactRecord::kNormal;
    const double* v = r + ImpactRecord::kVelocity;
    const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double v_n = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
    const double t[3] = {v[0] - v_n * n[0], v[1] - v_n * n[1], v[2] - v_n * n[2]};
    const double v_t = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    const double angle = std::atan2(v_n, v_t) * kRadToDeg;
    const double* p = r + ImpactRecord::kPoint;
    std::fprintf(out,
                 "%.12g,%ld,%ld,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,"
                 "%.12g,%.12g,%.12g,%.12g,%.12g\n",
                 r[ImpactRecord::kTime], static_cast<long>(r[ImpactRecord::kParticle]),
                 static_cast<long>(r[ImpactRecord::kTriangle]), p[0], p[1], p[2], n[0], n[1], n[2],
                 v[0], v[1], v[2], speed, v_n, v_t, angle, r[ImpactRecord::kRadius],
                 r[ImpactRecord::kWeight]);
  }
  bool ok = std::ferror(out) == 0;
  if (std::fclose(out) != 0) ok = false;
  return ok;
}

} // namespace erodem::plugins
