// field.h5 schema v1: round trip of the writer and reader, and every kind of bad file the reader
// must turn into a one-line FieldError naming the file and the problem (issue 2, "Bad input").
#include <H5Cpp.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "field_data.h"
#include "frozen_field.h"
#include "tet_field.h"
#include "test_support.h"

namespace erodem::field {
namespace {

std::string temp_path(const std::string& name) {
  return test::scratch_path(name);
}

std::string written_box(const std::string& name) {
  const std::string path = temp_path(name);
  write_field_h5(path, test::box_field());
  return path;
}

// Runs load(path), expects a FieldError whose message is one line, names the file and holds
// every one of `words`.
void expect_field_error(const std::string& path, std::initializer_list<const char*> words) {
  try {
    FrozenField::load(path);
    ADD_FAILURE() << "no FieldError for " << path;
  } catch (const FieldError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    for (const char* w : words)
      EXPECT_NE(msg.find(w), std::string::npos) << "'" << w << "' not in: " << msg;
  }
}

TEST(FieldH5, RoundTripKeepsEverything) {
  const FieldData d = test::box_field();
  const std::string path = temp_path("roundtrip.h5");
  write_field_h5(path, d);
  const FieldData r = read_field_h5(path);
  EXPECT_EQ(r.source_case, d.source_case);
  EXPECT_EQ(r.time, d.time);
  EXPECT_EQ(r.rho, d.rho);
  EXPECT_EQ(r.nu, d.nu);
  EXPECT_EQ(r.bend_json, d.bend_json);
  EXPECT_EQ(r.openfoam_version, "unknown");
  EXPECT_EQ(r.mesh.points, d.mesh.points);
  EXPECT_EQ(r.mesh.face_offsets, d.mesh.face_offsets);
  EXPECT_EQ(r.mesh.face_points, d.mesh.face_points);
  EXPECT_EQ(r.mesh.owner, d.mesh.owner);
  EXPECT_EQ(r.mesh.neighbour, d.mesh.neighbour);
  EXPECT_EQ(r.mesh.face_patch, d.mesh.face_patch);
  EXPECT_EQ(r.mesh.patch_names, d.mesh.patch_names);
  EXPECT_EQ(r.mesh.cell_centres, d.mesh.cell_centres);
  EXPECT_EQ(r.mesh.bins.cells, d.mesh.bins.cells);
  ASSERT_EQ(r.fields.size(), d.fields.size());
  for (const FieldArray& f : d.fields) {
    const FieldArray* g = r.find(f.name);
    ASSERT_NE(g, nullptr) << f.name;
    EXPECT_EQ(g->units, f.units);
    EXPECT_EQ(g->cell, f.cell);
    EXPECT_EQ(g->point, f.point);
  }
  // Root attributes carry their units; every dataset has a `units` attribute.
  H5::H5File file(path, H5F_ACC_RDONLY);
  EXPECT_GT(H5Aexists(file.getId(), "attribute_units"), 0);
  for (const char* ds : {"/mesh/points", "/mesh/owner", "/mesh/cell_centres", "/mesh/bounding_box",
                         "/mesh/locator/bin_cells", "/fields/cell/U", "/fields/point/epsilon"})
    EXPECT_GT(H5Aexists(file.openDataSet(ds).getId(), "units"), 0) << ds;
}

TEST(FieldH5, BoxGeometryIsExact) {
  // 3x3x3 cubes of 1 cm: every cell volume 1e-6 m3, centres at (i + 1/2) h.
  const FieldMesh m = test::box_mesh(3, 3, 3, 0.01);
  for (std::int64_t c = 0; c < m.n_cells(); ++c)
    EXPECT_NEAR(m.cell_volumes[c], 1e-6, 1e-18);
  EXPECT_NEAR(m.cell_centres[0], 0.005, 1e-15);
  EXPECT_NEAR(m.cell_centres[3 * 26 + 2], 0.025, 1e-15);
}

TEST(FieldH5, WriterRefusesNaN) {
  FieldData d = test::box_field();
  d.find("k")->point[5] = std::numeric_limits<double>::quiet_NaN();
  const std::string path = temp_path("nan_written.h5");
  try {
    write_field_h5(path, d);
    ADD_FAILURE() << "NaN written";
  } catch (const FieldError& e) {
    EXPECT_NE(std::string(e.what()).find("field k holds a non-finite value"), std::string::npos)
        << e.what();
  }
}

TEST(FieldH5, MissingFile) {
  expect_field_error(temp_path("no_such_file.h5"), {"cannot open file"});
}

TEST(FieldH5, NotAnHdf5File) {
  const std::string path = temp_path("text.h5");
  std::ofstream(path) << "this is not HDF5\n";
  expect_field_error(path, {"not an HDF5 file"});
}

TEST(FieldH5, TruncatedFile) {
  const std::string path = written_box("full.h5"), cut = temp_path("truncated.h5");
  const auto size = std::filesystem::file_size(path);
  std::filesystem::copy_file(path, cut, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(cut, size / 2);
  expect_field_error(cut, {"truncated or corrupt"});
}

TEST(FieldH5, WrongSchemaVersion) {
  const std::string path = written_box("version2.h5");
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    const int two = 2;
    f.openAttribute("schema_version").write(H5::PredType::NATIVE_INT, &two);
  }
  expect_field_error(path, {"schema_version 2", "version 1"});
}

TEST(FieldH5, WrongSchemaName) {
  const std::string path = written_box("wrongname.h5");
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    f.removeAttr("schema");
    H5::StrType t(H5::PredType::C_S1, H5T_VARIABLE);
    f.createAttribute("schema", t, H5::DataSpace(H5S_SCALAR)).write(t, std::string("other-thing"));
  }
  expect_field_error(path, {"schema 'other-thing'", "erodem-field"});
}

TEST(FieldH5, MissingDataset) {
  const std::string path = written_box("noowner.h5");
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    f.unlink("/mesh/owner");
  }
  expect_field_error(path, {"missing dataset /mesh/owner"});
}

TEST(FieldH5, MissingVelocity) {
  const std::string path = written_box("noU.h5");
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    f.unlink("/fields/cell/U");
    f.unlink("/fields/point/U");
  }
  expect_field_error(path, {"missing field U"});
}

TEST(FieldH5, WrongShape) {
  const std::string path = written_box("shape.h5");
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    f.unlink("/fields/cell/U");
    hsize_t dims[2] = {27, 2};
    std::vector<double> zeros(54, 0.0);
    H5::DataSet ds =
        f.createDataSet("/fields/cell/U", H5::PredType::NATIVE_DOUBLE, H5::DataSpace(2, dims));
    ds.write(zeros.data(), H5::PredType::NATIVE_DOUBLE);
    H5::StrType t(H5::PredType::C_S1, H5T_VARIABLE);
    ds.createAttribute("units", t, H5::DataSpace(H5S_SCALAR)).write(t, std::string("m/s"));
  }
  expect_field_error(path, {"/fields/point/U", "shape"});
}

TEST(FieldH5, NaNInFile) {
  const std::string path = written_box("nan.h5");
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    H5::DataSet ds = f.openDataSet("/fields/cell/epsilon");
    std::vector<double> v(27, 1.0);
    v[13] = std::numeric_limits<double>::quiet_NaN();
    ds.write(v.data(), H5::PredType::NATIVE_DOUBLE);
  }
  expect_field_error(path, {"/fields/cell/epsilon", "NaN"});
}

TEST(FieldH5, MissingUnits) {
  const std::string path = written_box("nounits.h5");
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    f.openDataSet("/mesh/points").removeAttr("units");
  }
  expect_field_error(path, {"missing attribute 'units'", "/mesh/points"});
}

TEST(FieldH5, WrongUnits) {
  const std::string path = written_box("badunits.h5");
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    for (const char* g : {"/fields/cell/k", "/fields/point/k"}) {
      H5::DataSet ds = f.openDataSet(g);
      ds.removeAttr("units");
      H5::StrType t(H5::PredType::C_S1, H5T_VARIABLE);
      ds.createAttribute("units", t, H5::DataSpace(H5S_SCALAR)).write(t, std::string("J/kg/s"));
    }
  }
  expect_field_error(path, {"field k has units 'J/kg/s'", "m2/s2"});
}

TEST(FieldH5, OutOfRangeIndex) {
  const std::string path = written_box("badindex.h5");
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    H5::DataSet ds = f.openDataSet("/mesh/owner");
    std::vector<std::int64_t> owner(ds.getSpace().getSimpleExtentNpoints());
    ds.read(owner.data(), H5::PredType::NATIVE_INT64);
    owner[3] = 1000;
    ds.write(owner.data(), H5::PredType::NATIVE_INT64);
  }
  expect_field_error(path, {"owner/neighbour out of"});
}

TEST(FieldH5, LinearFieldOnBoxIsExact) {
  // Same exactness property as on the bend, on a mesh where it is easy to see: a box of cubes.
  const std::string path = written_box("box_linear.h5");
  const auto f = FrozenField::load(path);
  const test::LinearField lin;
  const FieldMesh m = test::box_mesh(3, 3, 3, 0.01);
  for (const Vec3& x : test::random_interior_points(m, 2000, 3)) {
    Hint h = kNoHint;
    GasSample s;
    ASSERT_EQ(f->sample(x, h, s), Location::Inside);
    const Vec3 u = lin.U(x);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(s.U[k], u[k], 1e-12 * std::fabs(u[k]) + 1e-12);
  }
  // 27 cubes, each split into 6 faces x 2 triangles = 12 tets.
  EXPECT_EQ(dynamic_cast<const TetField&>(*f).n_tets(), 27 * 12);
}

} // namespace
} // namespace erodem::field
