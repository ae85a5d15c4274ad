// field.h5 schema version 1 (docs/field_h5_schema.md): writer and validating reader on the serial
// HDF5 C++ API. Every problem becomes a one-line FieldError naming the file and what is wrong.
#include <H5Cpp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "field_data.h"

namespace erodem::field {
namespace {

// Units of the root attributes (attributes cannot carry attributes of their own).
constexpr const char* kAttributeUnits = "time: s; rho: kg/m3; mu: Pa s; nu: m2/s";
constexpr const char* kIndexUnits = "1"; // indices, counts: dimensionless

struct UnitRow {
  const char* name;
  const char* units;
};
constexpr UnitRow kFieldUnits[] = {
    {"U", "m/s"},         {"p", "m2/s2"},  {"k", "m2/s2"},
    {"epsilon", "m2/s3"}, {"nut", "m2/s"}, {"vorticity", "1/s"},
};

// ---- writing ---------------------------------------------------------------------------------
void write_str_attr(H5::H5Object& obj, const char* name, const std::string& value) {
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  obj.createAttribute(name, type, H5::DataSpace(H5S_SCALAR)).write(type, value);
}
void write_double_attr(H5::H5Object& obj, const char* name, double value) {
  obj.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR))
      .write(H5::PredType::NATIVE_DOUBLE, &value);
}
void write_int_attr(H5::H5Object& obj, const char* name, int value) {
  obj.createAttribute(name, H5::PredType::NATIVE_INT, H5::DataSpace(H5S_SCALAR))
      .write(H5::PredType::NATIVE_INT, &value);
}

template <class T> const H5::PredType& native_type();
template <> const H5::PredType& native_type<double>() {
  return H5::PredType::NATIVE_DOUBLE;
}
template <> const H5::PredType& native_type<std::int64_t>() {
  return H5::PredType::NATIVE_INT64;
}
template <> const H5::PredType& native_type<std::int32_t>() {
  return H5::PredType::NATIVE_INT32;
}

template <class T>
H5::DataSet write_array(H5::Group& g, const char* name, const std::vector<T>& v, hsize_t cols,
                        const std::string& units) {
  hsize_t dims[2] = {static_cast<hsize_t>(v.size() / cols), cols};
  H5::DataSpace space(cols == 1 ? 1 : 2, dims);
  H5::DataSet ds = g.createDataSet(name, native_type<T>(), space);
  if (!v.empty()) ds.write(v.data(), native_type<T>());
  write_str_attr(ds, "units", units);
  return ds;
}

// ---- reading ---------------------------------------------------------------------------------
class Reader {
public:
  explicit Reader(std::string path) : path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string& what) const { throw FieldError(path_ + ": " + what); }
  const std::string& path() const { return path_; }

  void open() {
    if (H5Fis_hdf5(path_.c_str()) <= 0) {
      std::ifstream probe(path_);
      fail(probe ? "not an HDF5 file (truncated or corrupt?)" : "cannot open file (missing?)");
    }
    try {
      file_ = H5::H5File(path_, H5F_ACC_RDONLY);
    } catch (const H5::Exception& e) {
      fail("cannot open HDF5 file (truncated or corrupt?): " + e.getDetailMsg());
    }
  }

  bool exists(const std::string& name) const {
    // H5Lexists needs every parent group to exist, so walk the path.
    std::string partial;
    std::istringstream parts(name);
    std::string part;
    while (std::getline(parts, part, '/')) {
      if (part.empty()) continue;
      partial += "/" + part;
      if (H5Lexists(file_.getId(), partial.c_str(), H5P_DEFAULT) <= 0) return false;
    }
    return true;
  }

  H5::DataSet dataset(const std::string& name) const {
    if (!exists(name)) fail("missing dataset " + name);
    try {
      return file_.openDataSet(name);
    } catch (const H5::Exception& e) {
      fail("cannot open dataset " + name + ": " + e.getDetailMsg());
    }
  }

  std::string str_attr(const H5::H5Object& obj, const std::string& where, const char* name) const {
    if (H5Aexists(obj.getId(), name) <= 0)
      fail("missing attribute '" + std::string(name) + "' on " + where);
    try {
      H5::Attribute a = obj.openAttribute(name);
      if (a.getTypeClass() != H5T_STRING)
        fail("attribute '" + std::string(name) + "' on " + where + " is not a string");
      std::string value;
      a.read(a.getStrType(), value);
      return value;
    } catch (const H5::Exception& e) {
      fail("cannot read attribute '" + std::string(name) + "' on " + where + ": " +
           e.getDetailMsg());
    }
  }

  double num_attr(const H5::H5Object& obj, const std::string& where, const char* name) const {
    if (H5Aexists(obj.getId(), name) <= 0)
      fail("missing attribute '" + std::string(name) + "' on " + where);
    try {
      H5::Attribute a = obj.openAttribute(name);
      if (a.getTypeClass() != H5T_FLOAT && a.getTypeClass() != H5T_INTEGER)
        fail("attribute '" + std::string(name) + "' on " + where + " is not a number");
      if (a.getSpace().getSimpleExtentNpoints() != 1)
        fail("attribute '" + std::string(name) + "' on " + where + " is not a scalar");
      double v = 0;
      a.read(H5::PredType::NATIVE_DOUBLE, &v);
      return v;
    } catch (const H5::Exception& e) {
      fail("cannot read attribute '" + std::string(name) + "' on " + where + ": " +
           e.getDetailMsg());
    }
  }

  // Reads dataset `name` as a (rows x cols) array; cols == 0 means 1-D. rows < 0: any.
  template <class T>
  std::vector<T> array(const std::string& name, std::int64_t rows, hsize_t cols,
                       std::string* units = nullptr) const {
    H5::DataSet ds = dataset(name);
    try {
      const H5T_class_t cls = ds.getTypeClass();
      const bool want_float = std::is_floating_point<T>::value;
      if (want_float ? cls != H5T_FLOAT : cls != H5T_INTEGER)
        fail("dataset " + name + " has type class " + std::to_string(cls) + ", expected " +
             (want_float ? "float" : "integer"));
      H5::DataSpace space = ds.getSpace();
      const int rank = space.getSimpleExtentNdims();
      hsize_t dims[2] = {0, 0};
      if (rank < 1 || rank > 2) fail("dataset " + name + " has rank " + std::to_string(rank));
      space.getSimpleExtentDims(dims);
      const int want_rank = cols == 0 ? 1 : 2;
      if (rank != want_rank || (cols != 0 && dims[1] != cols) ||
          (rows >= 0 && dims[0] != static_cast<hsize_t>(rows))) {
        std::ostringstream msg;
        msg << "dataset " << name << " has shape (" << dims[0];
        if (rank == 2) msg << ", " << dims[1];
        msg << "), expected (" << (rows >= 0 ? std::to_string(rows) : std::string("n"));
        if (cols != 0) msg << ", " << cols;
        msg << ")";
        fail(msg.str());
      }
      const std::string u = str_attr(ds, "dataset " + name, "units");
      if (units) *units = u;
      std::vector<T> v(dims[0] * (cols == 0 ? 1 : cols));
      if (!v.empty()) ds.read(v.data(), native_type<T>());
      if constexpr (std::is_floating_point<T>::value) {
        auto bad = std::find_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); });
        if (bad != v.end())
          fail("dataset " + name + " holds a non-finite value (NaN/inf) at flat index " +
               std::to_string(bad - v.begin()));
      }
      return v;
    } catch (const H5::Exception& e) {
      fail("cannot read dataset " + name + " (truncated or corrupt?): " + e.getDetailMsg());
    }
  }

  std::vector<std::string> members(const std::string& group) const {
    if (!exists(group)) fail("missing group " + group);
    H5::Group g = file_.openGroup(group);
    std::vector<std::string> names;
    for (hsize_t i = 0; i < g.getNumObjs(); ++i)
      names.push_back(g.getObjnameByIdx(i));
    std::sort(names.begin(), names.end());
    return names;
  }

  std::vector<std::string> strings(const std::string& name) const {
    H5::DataSet ds = dataset(name);
    try {
      if (ds.getTypeClass() != H5T_STRING) fail("dataset " + name + " is not a string list");
      const hssize_t n = ds.getSpace().getSimpleExtentNpoints();
      std::vector<char*> raw(n, nullptr);
      H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
      if (n > 0) ds.read(raw.data(), type);
      std::vector<std::string> out;
      for (char* s : raw)
        out.emplace_back(s ? s : "");
      if (n > 0) H5::DataSet::vlenReclaim(raw.data(), type, ds.getSpace());
      return out;
    } catch (const H5::Exception& e) {
      fail("cannot read string list " + name + ": " + e.getDetailMsg());
    }
  }

  const H5::H5File& file() const { return file_; }

private:
  std::string path_;
  H5::H5File file_;
};

} // namespace

const char* expected_units(const std::string& name) {
  for (const UnitRow& r : kFieldUnits)
    if (name == r.name) return r.units;
  return nullptr;
}

const FieldArray* FieldData::find(const std::string& name) const {
  for (const FieldArray& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}
FieldArray* FieldData::find(const std::string& name) {
  for (FieldArray& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

void validate(const FieldData& d, const std::string& what) {
  auto fail = [&](const std::string& msg) { throw FieldError(what + ": " + msg); };
  const FieldMesh& m = d.mesh;
  const std::int64_t np = m.n_points(), nf = m.n_faces(), nc = m.n_cells();
  if (np == 0 || nf == 0 || nc == 0) fail("empty mesh (no points, faces or cells)");
  if (static_cast<std::int64_t>(m.face_offsets.size()) != nf + 1 || m.face_offsets[0] != 0 ||
      m.face_offsets[nf] != static_cast<std::int64_t>(m.face_points.size()))
    fail("mesh face_offsets do not match the face_points list");
  for (std::int64_t f = 0; f < nf; ++f)
    if (m.face_offsets[f + 1] - m.face_offsets[f] < 3)
      fail("mesh face " + std::to_string(f) + " has fewer than 3 points");
  for (std::int64_t p : m.face_points)
    if (p < 0 || p >= np) fail("mesh face point index " + std::to_string(p) + " out of range");
  if (static_cast<std::int64_t>(m.neighbour.size()) != nf ||
      static_cast<std::int64_t>(m.face_patch.size()) != nf)
    fail("mesh owner/neighbour/face_patch sizes differ");
  for (std::int64_t f = 0; f < nf; ++f) {
    if (m.owner[f] < 0 || m.owner[f] >= nc || m.neighbour[f] < -1 || m.neighbour[f] >= nc)
      fail("mesh face " + std::to_string(f) + " has owner/neighbour out of [0, n_cells)");
    const bool boundary = m.neighbour[f] < 0;
    if (boundary != (m.face_patch[f] >= 0) ||
        m.face_patch[f] >= static_cast<std::int32_t>(m.patch_names.size()))
      fail("mesh face " + std::to_string(f) +
           " has an inconsistent patch (boundary faces need a patch, internal faces -1)");
  }
  if (static_cast<std::int64_t>(m.cell_volumes.size()) != nc)
    fail("mesh cell_volumes size differs from the cell count");
  const CellBins& b = m.bins;
  const std::int64_t nbins = b.dims[0] * b.dims[1] * b.dims[2];
  if (b.dims[0] < 1 || b.dims[1] < 1 || b.dims[2] < 1 ||
      static_cast<std::int64_t>(b.offsets.size()) != nbins + 1 || b.offsets[0] != 0 ||
      b.offsets[nbins] != static_cast<std::int64_t>(b.cells.size()) ||
      !(b.size[0] > 0 && b.size[1] > 0 && b.size[2] > 0))
    fail("mesh locator bin grid is inconsistent");
  for (std::int64_t i = 0; i < nbins; ++i)
    if (b.offsets[i + 1] < b.offsets[i]) fail("mesh locator bin offsets decrease");
  for (std::int64_t c : b.cells)
    if (c < 0 || c >= nc)
      fail("mesh locator bin lists cell " + std::to_string(c) + " out of range");
  if (!(d.rho > 0) || !std::isfinite(d.rho)) fail("rho must be > 0 kg/m3");
  if (!(d.nu > 0) || !std::isfinite(d.nu)) fail("nu must be > 0 m2/s");
  if (!d.find("U")) fail("missing field U");
  for (const FieldArray& f : d.fields) {
    if (f.components != 1 && f.components != 3)
      fail("field " + f.name + " has " + std::to_string(f.components) + " components (1 or 3)");
    if (static_cast<std::int64_t>(f.cell.size()) != f.components * nc ||
        static_cast<std::int64_t>(f.point.size()) != f.components * np)
      fail("field " + f.name + " does not have one value per cell and per point");
    if (const char* u = expected_units(f.name); u && f.units != u)
      fail("field " + f.name + " has units '" + f.units + "', expected '" + u + "'");
    if (f.name == "U" && f.components != 3) fail("field U must be a vector");
    for (const auto* vals : {&f.cell, &f.point})
      for (double x : *vals)
        if (!std::isfinite(x)) fail("field " + f.name + " holds a non-finite value (NaN/inf)");
  }
}

void write_field_h5(const std::string& path, const FieldData& d) {
  validate(d, path);
  H5::Exception::dontPrint();
  // Written next to the target and renamed at the end, so a failed export never leaves a
  // half-written field.h5 that looks newer than its case.
  const std::string partial = path + ".partial";
  try {
    H5::H5File file(partial, H5F_ACC_TRUNC);
    write_str_attr(file, "schema", kSchemaName);
    write_int_attr(file, "schema_version", kSchemaVersion);
    write_str_attr(file, "source_case", d.source_case);
    write_double_attr(file, "time", d.time);
    write_str_attr(file, "openfoam_version", d.openfoam_version);
    write_str_attr(file, "created_by", d.created_by);
    write_str_attr(file, "created_at", d.created_at);
    write_double_attr(file, "rho", d.rho);
    write_double_attr(file, "nu", d.nu);
    write_double_attr(file, "mu", d.rho * d.nu);
    write_str_attr(file, "attribute_units", kAttributeUnits);
    if (!d.bend_json.empty()) write_str_attr(file, "bend_json", d.bend_json);

    const FieldMesh& m = d.mesh;
    H5::Group mesh = file.createGroup("/mesh");
    write_array(mesh, "points", m.points, 3, "m");
    write_array(mesh, "face_offsets", m.face_offsets, 1, kIndexUnits);
    write_array(mesh, "face_points", m.face_points, 1, kIndexUnits);
    write_array(mesh, "owner", m.owner, 1, kIndexUnits);
    write_array(mesh, "neighbour", m.neighbour, 1, kIndexUnits);
    write_array(mesh, "face_patch", m.face_patch, 1, kIndexUnits);
    {
      std::vector<const char*> names;
      for (const std::string& s : m.patch_names)
        names.push_back(s.c_str());
      hsize_t n = names.size();
      H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
      H5::DataSet ds = mesh.createDataSet("patch_names", type, H5::DataSpace(1, &n));
      if (n > 0) ds.write(names.data(), type);
      write_str_attr(ds, "units", kIndexUnits);
    }
    write_array(mesh, "cell_centres", m.cell_centres, 3, "m");
    write_array(mesh, "cell_volumes", m.cell_volumes, 1, "m3");
    std::vector<double> box(m.bounds_min.begin(), m.bounds_min.end());
    box.insert(box.end(), m.bounds_max.begin(), m.bounds_max.end());
    write_array(mesh, "bounding_box", box, 3, "m");
    H5::Group loc = file.createGroup("/mesh/locator");
    write_array(loc, "bin_origin", std::vector<double>(m.bins.origin.begin(), m.bins.origin.end()),
                1, "m");
    write_array(loc, "bin_size", std::vector<double>(m.bins.size.begin(), m.bins.size.end()), 1,
                "m");
    write_array(loc, "bin_dims", std::vector<std::int64_t>(m.bins.dims.begin(), m.bins.dims.end()),
                1, kIndexUnits);
    write_array(loc, "bin_offsets", m.bins.offsets, 1, kIndexUnits);
    write_array(loc, "bin_cells", m.bins.cells, 1, kIndexUnits);

    H5::Group fields = file.createGroup("/fields");
    H5::Group cell = file.createGroup("/fields/cell");
    H5::Group point = file.createGroup("/fields/point");
    for (const FieldArray& f : d.fields) {
      const hsize_t cols = static_cast<hsize_t>(f.components);
      H5::DataSet c = write_array(cell, f.name.c_str(), f.cell, cols, f.units);
      H5::DataSet p = write_array(point, f.name.c_str(), f.point, cols, f.units);
      if (!f.note.empty()) {
        write_str_attr(c, "note", f.note);
        write_str_attr(p, "note", f.note);
      }
    }
    file.close();
  } catch (const H5::Exception& e) {
    std::remove(partial.c_str());
    throw FieldError(path + ": cannot write field file: " + e.getDetailMsg());
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    std::remove(partial.c_str());
    throw FieldError(path + ": cannot write field file (rename from " + partial + " failed)");
  }
}

FieldData read_field_h5(const std::string& path) {
  H5::Exception::dontPrint();
  Reader r(path);
  r.open();
  FieldData d;
  const H5::H5File& file = r.file();
  const std::string schema = r.str_attr(file, "the root group", "schema");
  if (schema != kSchemaName)
    r.fail("schema '" + schema + "' is not '" + kSchemaName + "' (not an erodem field file)");
  const double version = r.num_attr(file, "the root group", "schema_version");
  if (version != kSchemaVersion)
    r.fail("schema_version " + std::to_string(static_cast<long long>(version)) +
           " is not supported (this build reads version " + std::to_string(kSchemaVersion) + ")");
  d.source_case = r.str_attr(file, "the root group", "source_case");
  d.time = r.num_attr(file, "the root group", "time");
  d.openfoam_version = r.str_attr(file, "the root group", "openfoam_version");
  d.created_by = r.str_attr(file, "the root group", "created_by");
  d.created_at = r.str_attr(file, "the root group", "created_at");
  d.rho = r.num_attr(file, "the root group", "rho");
  d.nu = r.num_attr(file, "the root group", "nu");
  if (H5Aexists(file.getId(), "bend_json") > 0)
    d.bend_json = r.str_attr(file, "the root group", "bend_json");

  FieldMesh& m = d.mesh;
  m.points = r.array<double>("/mesh/points", -1, 3);
  const std::int64_t np = m.n_points();
  m.owner = r.array<std::int64_t>("/mesh/owner", -1, 0);
  const std::int64_t nf = m.n_faces();
  m.face_offsets = r.array<std::int64_t>("/mesh/face_offsets", nf + 1, 0);
  m.face_points = r.array<std::int64_t>("/mesh/face_points", -1, 0);
  m.neighbour = r.array<std::int64_t>("/mesh/neighbour", nf, 0);
  m.face_patch = r.array<std::int32_t>("/mesh/face_patch", nf, 0);
  m.patch_names = r.strings("/mesh/patch_names");
  m.cell_centres = r.array<double>("/mesh/cell_centres", -1, 3);
  const std::int64_t nc = m.n_cells();
  m.cell_volumes = r.array<double>("/mesh/cell_volumes", nc, 0);
  const std::vector<double> box = r.array<double>("/mesh/bounding_box", 2, 3);
  for (int i = 0; i < 3; ++i) {
    m.bounds_min[i] = box[i];
    m.bounds_max[i] = box[3 + i];
  }
  const auto origin = r.array<double>("/mesh/locator/bin_origin", 3, 0);
  const auto size = r.array<double>("/mesh/locator/bin_size", 3, 0);
  const auto dims = r.array<std::int64_t>("/mesh/locator/bin_dims", 3, 0);
  for (int i = 0; i < 3; ++i) {
    m.bins.origin[i] = origin[i];
    m.bins.size[i] = size[i];
    m.bins.dims[i] = dims[i];
  }
  m.bins.offsets = r.array<std::int64_t>("/mesh/locator/bin_offsets", -1, 0);
  m.bins.cells = r.array<std::int64_t>("/mesh/locator/bin_cells", -1, 0);

  const std::vector<std::string> cell_names = r.members("/fields/cell");
  const std::vector<std::string> point_names = r.members("/fields/point");
  if (cell_names != point_names)
    r.fail("/fields/cell and /fields/point hold different field names");
  for (const std::string& name : cell_names) {
    FieldArray f;
    f.name = name;
    const H5::DataSet ds = r.dataset("/fields/cell/" + name);
    f.components = ds.getSpace().getSimpleExtentNdims() == 1 ? 1 : static_cast<int>([&] {
      hsize_t dd[2];
      ds.getSpace().getSimpleExtentDims(dd);
      return dd[1];
    }());
    const hsize_t cols = f.components == 1 ? 0 : static_cast<hsize_t>(f.components);
    std::string point_units;
    f.cell = r.array<double>("/fields/cell/" + name, nc, cols, &f.units);
    f.point = r.array<double>("/fields/point/" + name, np, cols, &point_units);
    if (point_units != f.units) r.fail("field " + name + " has different cell and point units");
    if (H5Aexists(ds.getId(), "note") > 0) f.note = r.str_attr(ds, "dataset " + name, "note");
    d.fields.push_back(std::move(f));
  }
  validate(d, path);
  return d;
}

} // namespace erodem::field
