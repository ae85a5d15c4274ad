// foam2h5 end to end on copies of the bend90 fixture case: good exports (wall no-slip at points,
// bend description embedded, OpenFOAM's vorticity used when present) and every bad input of
// issue 2 - each a one-line error naming the problem and a non-zero exit, never a crash.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include "field_data.h"
#include "test_support.h"

namespace erodem::field {
namespace {
namespace fs = std::filesystem;

const std::string kFoam2h5 = ERODEM_FOAM2H5;

struct CliRun {
  int status;
  std::string output;     // stdout + stderr
  std::string error_line; // the one "foam2h5: ..." line that is not a warning
  int error_lines;
};

CliRun run(const std::string& args) {
  CliRun r{};
  FILE* p = popen((kFoam2h5 + " " + args + " 2>&1").c_str(), "r");
  std::array<char, 4096> buf;
  while (fgets(buf.data(), buf.size(), p))
    r.output += buf.data();
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  std::istringstream lines(r.output);
  std::string line;
  while (std::getline(lines, line))
    if (line.rfind("foam2h5: ", 0) == 0 && line.rfind("foam2h5: warning", 0) != 0) {
      r.error_line = line;
      ++r.error_lines;
    }
  return r;
}

// A fresh copy of the meshed bend90 case (U and p at time 0).
std::string case_copy(const std::string& name) {
  const std::string dir = test::scratch_path("foam2h5_" + name);
  fs::remove_all(dir);
  fs::copy(test::kBend90Dir, dir, fs::copy_options::recursive);
  fs::remove(dir + "/field.h5");
  return dir;
}

void expect_one_line_error(const CliRun& r, std::initializer_list<std::string> words) {
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(r.error_lines, 1) << r.output;
  for (const std::string& w : words)
    EXPECT_NE(r.error_line.find(w), std::string::npos) << "'" << w << "' not in: " << r.output;
  EXPECT_EQ(r.output.find("ERR|"), std::string::npos) << "VTK's own log leaked: " << r.output;
}

TEST(Foam2h5, MissingDirectory) {
  const CliRun r = run("/nonexistent/case -o /tmp/never.h5");
  expect_one_line_error(r, {"/nonexistent/case", "does not exist"});
  const CliRun file = run(test::kBend90Dir + "/system/controlDict -o /tmp/never.h5");
  expect_one_line_error(file, {"controlDict", "is not a directory"});
}

TEST(Foam2h5, UnwritableOutputLeavesNoFile) {
  const CliRun r = run(test::kBend90Dir + " -o /nonexistent/dir/f.h5");
  expect_one_line_error(r, {"/nonexistent/dir/f.h5", "cannot write field file"});
}

TEST(Foam2h5, NoTimeDirectory) {
  const std::string c = case_copy("notime");
  fs::remove_all(c + "/0");
  expect_one_line_error(run(c + " -o " + c + "/f.h5"), {"no time directory", c});
}

TEST(Foam2h5, MissingU) {
  const std::string c = case_copy("noU");
  fs::remove(c + "/0/U");
  expect_one_line_error(run(c + " -o " + c + "/f.h5"), {"missing U", "time 0"});
}

TEST(Foam2h5, CorruptFieldFile) {
  const std::string c = case_copy("corruptU");
  std::ofstream(c + "/0/U") << "FoamFile { version 2.0; format ascii; class volVectorField; "
                               "object U; }\ndimensions [0 1 -1 0 0 0 0];\ninternalField "
                               "nonuniform List<vector> 3696\n(\n(1 2 3)\n(1 2 garbage\n";
  const CliRun r = run(c + " -o " + c + "/f.h5");
  expect_one_line_error(r, {"cannot read case", "0/U"});
  EXPECT_FALSE(fs::exists(c + "/f.h5"));
}

TEST(Foam2h5, TruncatedFieldFile) {
  const std::string c = case_copy("truncU");
  std::stringstream s;
  s << std::ifstream(c + "/0/U").rdbuf();
  const std::string text = s.str();
  std::ofstream(c + "/0/U") << text.substr(0, text.find("outlet"));
  expect_one_line_error(run(c + " -o " + c + "/f.h5"), {"field U", "boundaryField outlet"});
}

TEST(Foam2h5, MissingRhoNeedsOption) {
  const std::string c = case_copy("norho");
  std::ofstream(c + "/constant/transportProperties")
      << "FoamFile { version 2.0; format ascii; class dictionary; object transportProperties; }\n"
         "transportModel Newtonian;\nnu [0 2 -1 0 0 0 0] 1.6e-05;\n";
  expect_one_line_error(run(c + " -o " + c + "/f.h5"), {"transportProperties", "'rho'", "--rho"});
  const CliRun ok = run(c + " -o " + c + "/f.h5 --rho 1.25");
  ASSERT_EQ(ok.status, 0) << ok.output;
  const FieldData d = read_field_h5(c + "/f.h5");
  EXPECT_EQ(d.rho, 1.25);
  EXPECT_EQ(d.nu, 1.6e-05); // the dimensioned form "nu [dims] value;" is read too
}

TEST(Foam2h5, UnknownTime) {
  const std::string c = case_copy("badtime");
  expect_one_line_error(run(c + " -o " + c + "/f.h5 --time 7"), {"--time 7", "available: 0"});
}

TEST(Foam2h5, UsageErrors) {
  CliRun r = run("--frobnicate");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.error_line.find("unknown option '--frobnicate'"), std::string::npos) << r.output;
  r = run(test::kBend90Dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.error_line.find("missing -o"), std::string::npos) << r.output;
  r = run("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("usage: foam2h5 CASE -o FIELD.h5"), std::string::npos);
  r = run("--summary " + test::kBend90Dir + "/0/U");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.error_line.find("not an HDF5 file"), std::string::npos) << r.output;
}

TEST(Foam2h5, ExportCarriesNoSlipWallPointsAndProvenance) {
  const std::string c = case_copy("good");
  std::ofstream(c + "/constant/erodem_bend.json") << "{\"radius_m\": 0.06, \"angle_deg\": 90}\n";
  const CliRun r = run(c + " -o " + c + "/f.h5");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("3696 cells"), std::string::npos) << r.output; // the printed summary
  const FieldData d = read_field_h5(c + "/f.h5");
  EXPECT_EQ(d.bend_json, "{\"radius_m\": 0.06, \"angle_deg\": 90}\n");
  EXPECT_EQ(d.openfoam_version, "OPENFOAM=1912 patch=200626"); // from log.blockMesh's header
  EXPECT_EQ(d.time, 0.0);
  EXPECT_NE(d.source_case.find("foam2h5_good"), std::string::npos);
  ASSERT_NE(d.find("p"), nullptr);
  EXPECT_NE(d.find("p")->note.find("kinematic"), std::string::npos);
  // 0/U: internal (0 10 0), walls noSlip: points on the walls only (not the inlet/outlet rims)
  // carry U = 0, interior points the uniform 10 m/s.
  const FieldMesh& m = d.mesh;
  std::vector<int> on(m.n_points(), 0); // bit 1: wall, bit 2: inlet/outlet
  for (std::int64_t f = 0; f < m.n_faces(); ++f) {
    if (m.face_patch[f] < 0) continue;
    const int bit = m.patch_names[m.face_patch[f]] == "walls" ? 1 : 2;
    for (std::int64_t i = m.face_offsets[f]; i < m.face_offsets[f + 1]; ++i)
      on[m.face_points[i]] |= bit;
  }
  const FieldArray& U = *d.find("U");
  int walls = 0, interior = 0;
  for (std::int64_t p = 0; p < m.n_points(); ++p) {
    const Vec3 u = test::row(U.point, p);
    if (on[p] == 1) {
      ++walls;
      EXPECT_EQ(u, (Vec3{0, 0, 0})) << "wall point " << p;
    } else if (on[p] == 0) {
      ++interior;
      EXPECT_NEAR(u[1], 10.0, 1e-5) << "interior point " << p;
    }
  }
  EXPECT_GT(walls, 500);
  EXPECT_GT(interior, 2000);
  ASSERT_NE(d.find("vorticity"), nullptr);
  EXPECT_NE(d.find("vorticity")->note.find("foam2h5"), std::string::npos); // computed fallback
}

TEST(Foam2h5, UsesOpenFOAMsVorticityWhenPresent) {
  const std::string c = case_copy("vort");
  const std::string cmd =
      "cd " + c + " && postProcess -func vorticity -time 0 > log.vorticity 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "postProcess failed, see " << c << "/log.vorticity";
  ASSERT_TRUE(fs::exists(c + "/0/vorticity"));
  const CliRun r = run(c + " -o " + c + "/f.h5");
  ASSERT_EQ(r.status, 0) << r.output;
  const FieldData d = read_field_h5(c + "/f.h5");
  ASSERT_NE(d.find("vorticity"), nullptr);
  EXPECT_NE(d.find("vorticity")->note.find("OpenFOAM"), std::string::npos);
}

} // namespace
} // namespace erodem::field
