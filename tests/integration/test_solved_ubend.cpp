// Physics of the solved default U-bend (R/D = 3.25, 30.48 m/s), read back from field.h5 through
// the field library, as a user's particle run sees it (issue 2):
//  1. mass conservation: the volume flow through five cross-sections (inlet leg, bend at 45, 90,
//     135 deg, outlet leg) of the exported cell values equals the inlet flow U_in * A_inlet within
//     1 %; A_inlet is summed from the inlet patch faces. The same flow of the interpolated field
//     (what particles see) is printed and held to 3 %: the linear interpolant runs from the wall's
//     no-slip 0 to the wall cell's centre value across a log layer, which it cannot follow
//     (about -1.5 % of the flow; OpenFOAM's cellPoint does the same); with the wall-function
//     profile of the wall cells (coupling/field/wall_profile.h, fix cfd/frozen `wall_profile
//     spalding`) the interpolated flow is held to 0.5 % of the inlet flow;
//  2. friction: the pressure gradient in the developed part of the inlet leg is within 15 % of
//     the Blasius smooth-pipe correlation f = 0.316 Re^-1/4 (Blasius 1913; valid 4e3 < Re < 1e5),
//     dp/dx = -f / D * U^2 / 2 for the kinematic pressure that simpleFoam solves;
//  3. the paper's Fig. 5: at the bend entry the gas near the outer wall is slower than near the
//     inner wall (the pressure gradient of the turn pushes the core inward).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "field_data.h"
#include "frozen_field.h"
#include "physics/constants.h"
#include "physics/vec3.h"
#include "require.h"
#include "solved_run.h"
#include "tet_field.h"
#include "wall_profile.h"

namespace erodem::field {
namespace {
namespace fs = std::filesystem;
using physics::kPi;
using physics::operator+;
using physics::operator-;
using physics::operator*;
using physics::cross;
using physics::dot;
using physics::norm;

// `key = number` from the [section] of the case's case.toml (the few keys this test needs).
double case_value(const std::string& run, const std::string& section, const std::string& key) {
  std::ifstream in(run + "/case.toml");
  std::string line;
  bool inside = false;
  const std::regex entry("^\\s*" + key + "\\s*=\\s*([-+0-9.eE]+)");
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '[') inside = (line.rfind("[" + section + "]", 0) == 0);
    std::smatch m;
    if (inside && std::regex_search(line, m, entry)) return std::stod(m[1]);
  }
  throw std::runtime_error("case.toml: no " + section + "." + key);
}

// Volume flow through the disc of radius `radius` at `centre` with unit normal `n`: midpoint
// rule in polar coordinates. Points between the faceted mesh wall and the circle are Outside and
// contribute the no-slip 0, so the integral covers exactly the mesh's cross-section.
// With `cell_values`, the value of the cell that holds the point is used instead of the
// interpolant (piecewise constant: the flow of the exported solution itself); with `nu_wall` > 0
// the wall cells take Spalding's profile (sample_wall_profile) instead of the linear interpolant.
double disc_flow(const TetField& f, const FieldArray& u_cells, bool cell_values, const Vec3& centre,
                 const Vec3& n, double radius, double nu_wall = 0) {
  Vec3 e2{0, 0, 1};  // the bend-plane normal of the default frame is in every section's plane
  const Vec3 e1 = cross(e2, n);
  constexpr int kRings = 160, kSpokes = 256;
  const double dr = radius / kRings, dphi = 2 * kPi / kSpokes;
  double q = 0;
  Hint hint = kNoHint;
  for (int i = 0; i < kRings; ++i) {
    const double r = (i + 0.5) * dr;
    for (int j = 0; j < kSpokes; ++j) {
      const double phi = (j + 0.5) * dphi;
      const Vec3 x = centre + (r * std::cos(phi)) * e1 + (r * std::sin(phi)) * e2;
      GasSample s;
      if ((nu_wall > 0 ? sample_wall_profile(f, x, hint, nu_wall, s) : f.sample(x, hint, s)) !=
          Location::Inside)
        continue;
      if (cell_values) {
        const std::int64_t c = f.cell_of(hint);
        s.U = {u_cells.cell[3 * c], u_cells.cell[3 * c + 1], u_cells.cell[3 * c + 2]};
      }
      q += dot(s.U, n) * r * dr * dphi;
    }
  }
  return q;
}

// Sum of the inlet patch's face areas (each polygon fanned from its first point).
double patch_area(const FieldMesh& m, const std::string& patch) {
  int id = -1;
  for (std::size_t p = 0; p < m.patch_names.size(); ++p)
    if (m.patch_names[p] == patch) id = static_cast<int>(p);
  if (id < 0) throw std::runtime_error("no patch " + patch);
  double area = 0;
  auto pt = [&](std::int64_t i) {
    return Vec3{m.points[3 * i], m.points[3 * i + 1], m.points[3 * i + 2]};
  };
  for (std::int64_t fc = 0; fc < m.n_faces(); ++fc) {
    if (m.face_patch[fc] != id) continue;
    const std::int64_t b = m.face_offsets[fc], e = m.face_offsets[fc + 1];
    Vec3 sum{0, 0, 0};
    for (std::int64_t i = b + 1; i + 1 < e; ++i) {
      const Vec3 p0 = pt(m.face_points[b]);
      const Vec3 c = cross(pt(m.face_points[i]) - p0, pt(m.face_points[i + 1]) - p0);
      sum = sum + 0.5 * c;
    }
    area += norm(sum);
  }
  return area;
}

class SolvedUBend : public ::testing::Test {
 protected:
  void SetUp() override {
    run_ = erodem::test::solved_run();
    ERODEM_REQUIRE(fs::exists(run_ + "/field.h5") && fs::exists(run_ + "/case.toml"),
                   "no solved run at " << run_ << " (ctest -L slow makes it, or set "
                   << "ERODEM_SOLVED_RUN)");
    ASSERT_EQ(case_value(run_, "geometry", "bend_angle"), 180.0) << run_ << " is not a U-bend";
    field_ = FrozenField::load(run_ + "/field.h5");
    d_ = case_value(run_, "geometry", "diameter");
    big_r_ = d_ * case_value(run_, "geometry", "r_over_d");
    leg_ = case_value(run_, "geometry", "inlet_length");
    u_in_ = case_value(run_, "gas", "velocity");
  }
  std::string run_;
  std::unique_ptr<FrozenField> field_;
  double d_ = 0, big_r_ = 0, leg_ = 0, u_in_ = 0;
};

TEST_F(SolvedUBend, VolumeFlowThroughFiveSectionsEqualsInletFlow) {
  const FieldData data = read_field_h5(run_ + "/field.h5");
  const TetField field(data, run_ + "/field.h5");
  const FieldArray* u_cells = data.find("U");
  ASSERT_NE(u_cells, nullptr);
  const double q_in = u_in_ * patch_area(data.mesh, "inlet");
  std::vector<std::pair<Vec3, Vec3>> sections;  // centre, flow direction
  sections.push_back({{-0.5 * leg_, 0, 0}, {1, 0, 0}});
  for (double deg : {45.0, 90.0, 135.0}) {
    const double t = deg * kPi / 180;
    sections.push_back({{big_r_ * std::sin(t), big_r_ * (1 - std::cos(t)), 0},
                        {std::cos(t), std::sin(t), 0}});
  }
  sections.push_back({{-0.5 * leg_, 2 * big_r_, 0}, {-1, 0, 0}});
  for (const auto& [c, n] : sections) {
    const double q_cells = disc_flow(field, *u_cells, true, c, n, 0.5 * d_);
    const double q_interp = disc_flow(field, *u_cells, false, c, n, 0.5 * d_);
    const double q_wall = disc_flow(field, *u_cells, false, c, n, 0.5 * d_, data.nu);
    std::cout << "[ figures  ] section (" << c[0] << ", " << c[1] << ", " << c[2]
              << "): flow / inlet flow = " << q_cells / q_in << " (cell values), "
              << q_interp / q_in << " (interpolated), " << q_wall / q_in
              << " (interpolated, Spalding wall profile); inlet " << q_in << " m3/s\n";
    EXPECT_NEAR(q_cells / q_in, 1.0, 0.01);
    EXPECT_NEAR(q_interp / q_in, 1.0, 0.03);
    EXPECT_NEAR(q_wall / q_in, 1.0, 0.005);
  }
}

TEST_F(SolvedUBend, InletLegPressureGradientMatchesBlasius) {
  const FieldData data = read_field_h5(run_ + "/field.h5");
  const FieldArray* p = data.find("p");
  ASSERT_NE(p, nullptr);
  const double nu = data.nu;
  const double re = u_in_ * d_ / nu;
  const double f = 0.316 * std::pow(re, -0.25);
  const double expected = -f / d_ * 0.5 * u_in_ * u_in_;  // kinematic [m/s2]
  // Cell-mean kinematic pressure in 5 slabs of the inlet leg from -15 D to -2.5 D (developed part,
  // away from the bend's upstream influence); least-squares slope.
  const auto& m = data.mesh;
  const double x0 = -15 * d_, x1 = -2.5 * d_;
  constexpr int kSlabs = 5;
  std::vector<double> sum(kSlabs, 0), vol(kSlabs, 0);
  for (std::int64_t c = 0; c < m.n_cells(); ++c) {
    const double x = m.cell_centres[3 * c], y = m.cell_centres[3 * c + 1];
    if (y > big_r_ || x < x0 || x >= x1) continue;  // inlet leg only (the outlet leg is at y = 2R)
    const int s = static_cast<int>((x - x0) / (x1 - x0) * kSlabs);
    sum[s] += p->cell[c] * m.cell_volumes[c];
    vol[s] += m.cell_volumes[c];
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int s = 0; s < kSlabs; ++s) {
    const double x = x0 + (s + 0.5) * (x1 - x0) / kSlabs, y = sum[s] / vol[s];
    sx += x; sy += y; sxx += x * x; sxy += x * y;
  }
  const double slope = (kSlabs * sxy - sx * sy) / (kSlabs * sxx - sx * sx);
  std::cout << "[ figures  ] Re " << re << ", Blasius dp/dx " << expected << " m/s2, solved "
            << slope << " m/s2 (ratio " << slope / expected << ")\n";
  EXPECT_NEAR(slope / expected, 1.0, 0.15);
}

TEST_F(SolvedUBend, OuterWallGasSlowerThanInnerAtBendEntry) {
  // Points 75 % of the way from the axis to the wall, in the bend plane, at 5..15 deg.
  const double offset = 0.75 * 0.5 * d_;
  double outer = 0, inner = 0;
  for (double deg = 5; deg <= 15; deg += 2.5) {
    const double t = deg * kPi / 180;
    const Vec3 radial{std::sin(t), -std::cos(t), 0};  // from the bend centre outward
    const Vec3 centre{0, big_r_, 0};
    Hint h = kNoHint;
    GasSample so, si;
    ASSERT_EQ(field_->sample(centre + (big_r_ + offset) * radial, h, so), Location::Inside);
    h = kNoHint;
    ASSERT_EQ(field_->sample(centre + (big_r_ - offset) * radial, h, si), Location::Inside);
    outer += norm(so.U);
    inner += norm(si.U);
  }
  std::cout << "[ figures  ] mean speed at the bend entry: outer " << outer / 5 << ", inner "
            << inner / 5 << " m/s\n";
  EXPECT_LT(outer, inner);
}

}  // namespace
}  // namespace erodem::field
