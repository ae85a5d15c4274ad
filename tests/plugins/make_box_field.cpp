// Test helper: writes a field.h5 (schema of coupling/field) for a box of hexahedral cells holding
// the linear gas velocity  U(x) = U0 + G y e_x  (uniform flow plus simple shear of rate G [1/s]),
// whose vorticity curl U = (0, 0, -G) is stored unless --no-vorticity. The field is linear, so the
// library's linear interpolation reproduces it exactly: tests of fix cfd/frozen can compare a
// particle's motion with analytic or ODE solutions without interpolation error.
//
// With --k K (and --epsilon E) it also stores turbulence k [m2/s2] and epsilon [m2/s3], uniform, or
// with --k-wave A P both multiplied by 1 + A sin(2 pi y / P) (k/epsilon stays uniform; a period P
// equal to the box's y length makes it periodic there): the dispersion tests' fields.
//
// The boundary faces form the patch `walls`; with --walls AXES (e.g. `y`) only the faces normal to
// those axes do, the others are the patch `sides` (a channel between two walls: the near-wall
// tests of fix cfd/frozen).
//
// make_box_field OUT.h5 --box X0 Y0 Z0 X1 Y1 Z1 --cells NX NY NZ [--U UX UY UZ] [--shear G]
//                [--rho RHO] [--nu NU] [--no-vorticity] [--k K --epsilon E [--k-wave A P]]
//                [--walls AXES]
//                                                              (SI: m, m/s, 1/s, kg/m3, m2/s)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "field_data.h"
#include "physics/constants.h"

namespace {

using erodem::field::FieldArray;
using erodem::field::FieldData;
using erodem::field::FieldMesh;
using erodem::field::Vec3;

struct Args {
  std::string out;
  Vec3 lo{0, 0, 0}, hi{1, 1, 1};
  int n[3] = {2, 2, 2};
  Vec3 u0{0, 0, 0};
  double shear = 0;
  double rho = 1.2;     // air at 20 C [kg/m3]
  double nu = 1.5e-5;   // air at 20 C [m2/s]
  bool vorticity = true;
  double k = -1;        // < 0: no k, epsilon in the file
  double epsilon = 0;
  double wave_amplitude = 0, wave_period = 1;
  bool wall[3] = {true, true, true};  // boundary faces normal to x, y, z are the patch `walls`
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "make_box_field: %s\nusage: make_box_field OUT.h5 --box X0 Y0 Z0 X1 Y1 Z1 --cells NX "
               "NY NZ [--U UX UY UZ] [--shear G] [--rho RHO] [--nu NU] [--no-vorticity]\n",
               why);
  std::exit(2);
}

double number(const char* s) {
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  if (end == s || *end) usage((std::string("not a number: ") + s).c_str());
  return v;
}

Args parse(int argc, char** argv) {
  Args a;
  if (argc < 2) usage("missing output file");
  a.out = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string k = argv[i];
    auto need = [&](int m) {
      if (i + m >= argc) usage((k + " needs " + std::to_string(m) + " values").c_str());
    };
    if (k == "--box") {
      need(6);
      for (int d = 0; d < 3; ++d) a.lo[d] = number(argv[++i]);
      for (int d = 0; d < 3; ++d) a.hi[d] = number(argv[++i]);
    } else if (k == "--cells") {
      need(3);
      for (int d = 0; d < 3; ++d) a.n[d] = static_cast<int>(number(argv[++i]));
    } else if (k == "--U") {
      need(3);
      for (int d = 0; d < 3; ++d) a.u0[d] = number(argv[++i]);
    } else if (k == "--shear") {
      need(1);
      a.shear = number(argv[++i]);
    } else if (k == "--rho") {
      need(1);
      a.rho = number(argv[++i]);
    } else if (k == "--nu") {
      need(1);
      a.nu = number(argv[++i]);
    } else if (k == "--k") {
      need(1);
      a.k = number(argv[++i]);
    } else if (k == "--epsilon") {
      need(1);
      a.epsilon = number(argv[++i]);
    } else if (k == "--k-wave") {
      need(2);
      a.wave_amplitude = number(argv[++i]);
      a.wave_period = number(argv[++i]);
    } else if (k == "--walls") {
      need(1);
      const std::string axes = argv[++i];
      for (int d = 0; d < 3; ++d) a.wall[d] = axes.find("xyz"[d]) != std::string::npos;
    } else if (k == "--no-vorticity") {
      a.vorticity = false;
    } else {
      usage(("unknown option " + k).c_str());
    }
  }
  if (a.k >= 0 && !(a.epsilon > 0)) usage("--k needs --epsilon E > 0");
  if (!(std::fabs(a.wave_amplitude) < 1) || !(a.wave_period > 0))
    usage("--k-wave needs |A| < 1 and P > 0");
  for (int d = 0; d < 3; ++d)
    if (a.n[d] < 1 || !(a.hi[d] > a.lo[d])) usage("need cells >= 1 and X1 > X0 in every direction");
  return a;
}

// Hex box mesh in OpenFOAM's face convention: each face's points run counter-clockwise seen from
// the side its normal points to; internal faces point from owner to neighbour, boundary faces out.
FieldMesh box_mesh(const Args& a) {
  FieldMesh m;
  const int nx = a.n[0], ny = a.n[1], nz = a.n[2];
  auto pid = [&](int i, int j, int k) -> std::int64_t { return i + (nx + 1) * (j + (ny + 1) * k); };
  auto cid = [&](int i, int j, int k) -> std::int64_t { return i + nx * (j + ny * k); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        m.points.push_back(a.lo[0] + (a.hi[0] - a.lo[0]) * i / nx);
        m.points.push_back(a.lo[1] + (a.hi[1] - a.lo[1]) * j / ny);
        m.points.push_back(a.lo[2] + (a.hi[2] - a.lo[2]) * k / nz);
      }
  m.face_offsets.push_back(0);
  m.patch_names = {"walls"};
  if (!(a.wall[0] && a.wall[1] && a.wall[2])) m.patch_names.push_back("sides");
  int axis = 0;  // the normal of the faces being added
  auto add_face = [&](std::array<std::int64_t, 4> p, bool flip, std::int64_t owner,
                      std::int64_t neighbour) {
    if (flip) std::swap(p[1], p[3]);
    for (auto q : p) m.face_points.push_back(q);
    m.face_offsets.push_back(static_cast<std::int64_t>(m.face_points.size()));
    m.owner.push_back(owner);
    m.neighbour.push_back(neighbour);
    m.face_patch.push_back(neighbour >= 0 ? -1 : a.wall[axis] ? 0 : 1);
  };
  // Face normal to x at point index i (spans j..j+1, k..k+1), oriented +x; same for y, z.
  auto xface = [&](int i, int j, int k) {
    return std::array<std::int64_t, 4>{pid(i, j, k), pid(i, j + 1, k), pid(i, j + 1, k + 1), pid(i, j, k + 1)};
  };
  auto yface = [&](int i, int j, int k) {
    return std::array<std::int64_t, 4>{pid(i, j, k), pid(i, j, k + 1), pid(i + 1, j, k + 1), pid(i + 1, j, k)};
  };
  auto zface = [&](int i, int j, int k) {
    return std::array<std::int64_t, 4>{pid(i, j, k), pid(i + 1, j, k), pid(i + 1, j + 1, k), pid(i, j + 1, k)};
  };
  for (int pass = 0; pass < 2; ++pass) {  // internal faces first, then the boundary
    const bool internal = pass == 0;
    axis = 0;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i <= nx; ++i) {
          if (internal && i > 0 && i < nx) add_face(xface(i, j, k), false, cid(i - 1, j, k), cid(i, j, k));
          if (!internal && i == 0) add_face(xface(i, j, k), true, cid(0, j, k), -1);
          if (!internal && i == nx) add_face(xface(i, j, k), false, cid(nx - 1, j, k), -1);
        }
    axis = 1;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j <= ny; ++j)
        for (int i = 0; i < nx; ++i) {
          if (internal && j > 0 && j < ny) add_face(yface(i, j, k), false, cid(i, j - 1, k), cid(i, j, k));
          if (!internal && j == 0) add_face(yface(i, j, k), true, cid(i, 0, k), -1);
          if (!internal && j == ny) add_face(yface(i, j, k), false, cid(i, ny - 1, k), -1);
        }
    axis = 2;
    for (int k = 0; k <= nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          if (internal && k > 0 && k < nz) add_face(zface(i, j, k), false, cid(i, j, k - 1), cid(i, j, k));
          if (!internal && k == 0) add_face(zface(i, j, k), true, cid(i, j, 0), -1);
          if (!internal && k == nz) add_face(zface(i, j, k), false, cid(i, j, nz - 1), -1);
        }
  }
  erodem::field::compute_mesh_geometry(m);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse(argc, argv);
  try {
    FieldData d;
    d.source_case = "synthetic box (tests/plugins/make_box_field)";
    d.created_by = "make_box_field";
    d.created_at = erodem::field::utc_now_iso8601();
    d.rho = a.rho;
    d.nu = a.nu;
    d.mesh = box_mesh(a);
    const FieldMesh& m = d.mesh;

    FieldArray u{"U", 3, "m/s", "U0 + G y e_x", {}, {}};
    FieldArray w{"vorticity", 3, "1/s", "curl U = (0, 0, -G)", {}, {}};
    auto sample = [&](const double* x, std::vector<double>& uu, std::vector<double>& ww) {
      uu.push_back(a.u0[0] + a.shear * x[1]);
      uu.push_back(a.u0[1]);
      uu.push_back(a.u0[2]);
      ww.insert(ww.end(), {0.0, 0.0, -a.shear});
    };
    for (std::int64_t c = 0; c < m.n_cells(); ++c) sample(&m.cell_centres[3 * c], u.cell, w.cell);
    for (std::int64_t p = 0; p < m.n_points(); ++p) sample(&m.points[3 * p], u.point, w.point);
    d.fields.push_back(u);
    if (a.vorticity) d.fields.push_back(w);
    if (a.k >= 0) {
      FieldArray k{"k", 1, "m2/s2", "K (1 + A sin(2 pi y / P))", {}, {}};
      FieldArray e{"epsilon", 1, "m2/s3", "E (1 + A sin(2 pi y / P))", {}, {}};
      auto turb = [&](const double* x) {
        const double f =
            1.0 + a.wave_amplitude * std::sin(2.0 * erodem::physics::kPi * x[1] / a.wave_period);
        return std::pair<double, double>{a.k * f, a.epsilon * f};
      };
      for (std::int64_t c = 0; c < m.n_cells(); ++c) {
        const auto [kc, ec] = turb(&m.cell_centres[3 * c]);
        k.cell.push_back(kc);
        e.cell.push_back(ec);
      }
      for (std::int64_t p = 0; p < m.n_points(); ++p) {
        const auto [kp, ep] = turb(&m.points[3 * p]);
        k.point.push_back(kp);
        e.point.push_back(ep);
      }
      d.fields.push_back(k);
      d.fields.push_back(e);
    }
    erodem::field::write_field_h5(a.out, d);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_box_field: %s\n", e.what());
    return 1;
  }
  return 0;
}
