// See foam_case_reader.h. vtkOpenFOAMReader gives cells, not faces: faces are rebuilt by matching
// the cells' faces by their point sets (each internal face seen twice), oriented out of the owner
// (the lower cell index, as in OpenFOAM), and boundary faces get their patch from the patch blocks
// (matched through point coordinates, which VTK reads identically for both).
#include "foam_case_reader.h"

#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataObjectTreeIterator.h>
#include <vtkGenericCell.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkOpenFOAMReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <unordered_map>

#include "physics/vec3.h"
#include "vtk_messages.h"

namespace erodem::foam2h5 {
namespace fs = std::filesystem;
using field::FieldArray;
using field::FieldMesh;
using physics::operator+;
using physics::operator-;
using physics::operator*;
using physics::cross;
using physics::dot;
using physics::Vec3;

namespace {

bool exists_maybe_gz(const fs::path& p) {
  return fs::exists(p) || fs::exists(fs::path(p.string() + ".gz"));
}

void check_case_layout(const std::string& case_dir, const TimeDir& time) {
  if (!fs::is_directory(case_dir))
    throw CaseError("case directory '" + case_dir + "' does not exist");
  const fs::path mesh = fs::path(case_dir) / "constant" / "polyMesh";
  for (const char* f : {"points", "faces", "owner", "neighbour", "boundary"})
    if (!exists_maybe_gz(mesh / f))
      throw CaseError("case '" + case_dir + "' has no mesh: missing constant/polyMesh/" + f +
                      " (run blockMesh first)");
  if (!fs::exists(fs::path(case_dir) / "system" / "controlDict"))
    throw CaseError("case '" + case_dir + "' has no system/controlDict");
  if (!exists_maybe_gz(fs::path(case_dir) / time.name / "U"))
    throw CaseError("case '" + case_dir + "' time " + time.name +
                    ": missing U (the velocity field is required)");
}

std::string key_of(std::vector<std::int64_t> ids) {
  std::sort(ids.begin(), ids.end());
  return std::string(reinterpret_cast<const char*>(ids.data()), ids.size() * sizeof(ids[0]));
}

std::string coord_key(const double x[3]) {
  return std::string(reinterpret_cast<const char*>(x), 3 * sizeof(double));
}

// Copies a VTK array of `ncomp` components into a flat vector of n tuples.
bool copy_array(vtkDataArray* a, vtkIdType n, int ncomp, std::vector<double>& out) {
  if (!a || a->GetNumberOfTuples() != n || a->GetNumberOfComponents() != ncomp) return false;
  out.resize(static_cast<std::size_t>(n) * ncomp);
  for (vtkIdType i = 0; i < n; ++i)
    for (int k = 0; k < ncomp; ++k)
      out[ncomp * i + k] = a->GetComponent(i, k);
  return true;
}

void build_faces(vtkUnstructuredGrid* grid, FieldMesh& m,
                 std::unordered_map<std::string, std::int64_t>& face_index) {
  const vtkIdType nc = grid->GetNumberOfCells(), np = grid->GetNumberOfPoints();
  m.points.resize(3 * np);
  for (vtkIdType p = 0; p < np; ++p)
    grid->GetPoint(p, &m.points[3 * p]);
  auto pt = [&](std::int64_t p) {
    return Vec3{m.points[3 * p], m.points[3 * p + 1], m.points[3 * p + 2]};
  };

  m.face_offsets.assign(1, 0);
  auto cell = vtkSmartPointer<vtkGenericCell>::New();
  std::vector<std::int64_t> ids;
  for (vtkIdType c = 0; c < nc; ++c) {
    grid->GetCell(c, cell);
    if (cell->GetCellDimension() != 3)
      throw CaseError("internal mesh cell " + std::to_string(c) + " is not a 3-D cell");
    Vec3 cc{0, 0, 0};
    const vtkIdType ncp = cell->GetNumberOfPoints();
    for (vtkIdType i = 0; i < ncp; ++i)
      cc = cc + pt(cell->GetPointId(i));
    cc = (1.0 / static_cast<double>(ncp)) * cc;
    for (int j = 0; j < cell->GetNumberOfFaces(); ++j) {
      vtkCell* face = cell->GetFace(j);
      const vtkIdType n = face->GetNumberOfPoints();
      ids.resize(n);
      for (vtkIdType i = 0; i < n; ++i)
        ids[i] = face->GetPointId(i);
      const std::string key = key_of(ids);
      auto [it, inserted] = face_index.emplace(key, m.n_faces());
      if (!inserted) {
        const std::int64_t f = it->second;
        if (m.neighbour[f] >= 0)
          throw CaseError("mesh face shared by more than two cells (cell " + std::to_string(c) +
                          ")");
        m.neighbour[f] = c;
        continue;
      }
      // Newell normal; flip so that it points out of the owner (this cell).
      Vec3 nrm{0, 0, 0}, fc{0, 0, 0};
      for (vtkIdType i = 0; i < n; ++i) {
        const Vec3 a = pt(ids[i]), b = pt(ids[(i + 1) % n]);
        nrm = nrm + cross(a, b);
        fc = fc + a;
      }
      fc = (1.0 / static_cast<double>(n)) * fc;
      if (dot(nrm, fc - cc) < 0) std::reverse(ids.begin() + 1, ids.end());
      m.face_points.insert(m.face_points.end(), ids.begin(), ids.end());
      m.face_offsets.push_back(static_cast<std::int64_t>(m.face_points.size()));
      m.owner.push_back(c);
      m.neighbour.push_back(-1);
    }
  }
  m.face_patch.assign(m.n_faces(), -1);
}

void assign_patches(vtkMultiBlockDataSet* out, FieldMesh& m,
                    const std::unordered_map<std::string, std::int64_t>& face_index) {
  std::unordered_map<std::string, std::int64_t> point_of;
  point_of.reserve(m.n_points());
  for (std::int64_t p = 0; p < m.n_points(); ++p)
    point_of.emplace(coord_key(&m.points[3 * p]), p);

  auto it = vtkSmartPointer<vtkDataObjectTreeIterator>::New();
  it->SetDataSet(out);
  it->VisitOnlyLeavesOn();
  std::vector<std::int64_t> ids;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem()) {
    auto* poly = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
    if (!poly) continue;
    const char* name = it->GetCurrentMetaData()->Get(vtkCompositeDataSet::NAME());
    const auto patch = static_cast<std::int32_t>(m.patch_names.size());
    m.patch_names.emplace_back(name ? name : "patch" + std::to_string(patch));
    for (vtkIdType f = 0; f < poly->GetNumberOfCells(); ++f) {
      vtkCell* face = poly->GetCell(f);
      ids.resize(face->GetNumberOfPoints());
      for (std::size_t i = 0; i < ids.size(); ++i) {
        double x[3];
        poly->GetPoint(face->GetPointId(static_cast<int>(i)), x);
        const auto p = point_of.find(coord_key(x));
        if (p == point_of.end())
          throw CaseError("patch " + m.patch_names.back() + ": a face point is not a mesh point");
        ids[i] = p->second;
      }
      const auto fi = face_index.find(key_of(ids));
      if (fi == face_index.end() || m.neighbour[fi->second] >= 0)
        throw CaseError("patch " + m.patch_names.back() + ": face " + std::to_string(f) +
                        " is not a boundary face of the internal mesh");
      m.face_patch[fi->second] = patch;
    }
  }
  for (std::int64_t f = 0; f < m.n_faces(); ++f)
    if (m.neighbour[f] < 0 && m.face_patch[f] < 0)
      throw CaseError("boundary face " + std::to_string(f) + " belongs to no patch");
}

} // namespace

void read_foam_case(const std::string& case_dir, const TimeDir& time, field::FieldData& data) {
  check_case_layout(case_dir, time);
  VtkMessages messages;
  auto reader = vtkSmartPointer<vtkOpenFOAMReader>::New();
  reader->SetFileName((fs::path(case_dir) / "system" / "controlDict").c_str());
  reader->SkipZeroTimeOff();
  reader->CreateCellToPointOn(); // point values with boundary values (no-slip on walls)
  reader->DecomposePolyhedraOff();
  reader->ReadZonesOff();
  reader->Use64BitFloatsOn();
  reader->UpdateInformation();
  if (messages.has_errors())
    throw CaseError("cannot read case '" + case_dir + "': " + messages.first());
  reader->DisableAllCellArrays();
  reader->DisableAllPointArrays();
  reader->DisableAllLagrangianArrays();
  for (const char* name : kExportedFields)
    if (exists_maybe_gz(fs::path(case_dir) / time.name / name)) reader->SetCellArrayStatus(name, 1);
  reader->DisableAllPatchArrays();
  reader->SetPatchArrayStatus("internalMesh", 1);
  for (int i = 0; i < reader->GetNumberOfPatchArrays(); ++i) {
    const std::string name = reader->GetPatchArrayName(i);
    if (name.rfind("patch/", 0) == 0) reader->SetPatchArrayStatus(name.c_str(), 1);
  }
  reader->UpdateTimeStep(time.value);
  if (messages.has_errors())
    throw CaseError("cannot read case '" + case_dir + "' time " + time.name + ": " +
                    messages.first());

  vtkMultiBlockDataSet* out = reader->GetOutput();
  vtkUnstructuredGrid* grid = nullptr;
  auto it = vtkSmartPointer<vtkDataObjectTreeIterator>::New();
  it->SetDataSet(out);
  it->VisitOnlyLeavesOn();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    if (auto* g = vtkUnstructuredGrid::SafeDownCast(it->GetCurrentDataObject())) grid = g;
  if (!grid || grid->GetNumberOfCells() == 0)
    throw CaseError("case '" + case_dir + "': VTK read no internal mesh" +
                    (messages.first().empty() ? "" : ": " + messages.first()));

  std::unordered_map<std::string, std::int64_t> face_index;
  build_faces(grid, data.mesh, face_index);
  assign_patches(out, data.mesh, face_index);
  field::compute_mesh_geometry(data.mesh);

  const vtkIdType nc = grid->GetNumberOfCells(), np = grid->GetNumberOfPoints();
  for (const char* name : kExportedFields) {
    vtkDataArray* cell = grid->GetCellData()->GetArray(name);
    if (!cell) {
      if (std::strcmp(name, "U") == 0)
        throw CaseError("case '" + case_dir + "' time " + time.name + ": U could not be read" +
                        (messages.first().empty() ? "" : ": " + messages.first()));
      continue;
    }
    FieldArray f;
    f.name = name;
    f.components = cell->GetNumberOfComponents();
    f.units = field::expected_units(name);
    if (f.name == "p") f.note = "kinematic pressure p/rho of incompressible simpleFoam";
    if (f.name == "vorticity") f.note = "curl U from OpenFOAM (postProcess -func vorticity)";
    if (!copy_array(cell, nc, f.components, f.cell) ||
        !copy_array(grid->GetPointData()->GetArray(name), np, f.components, f.point))
      throw CaseError("case '" + case_dir + "' time " + time.name + ": field " + name +
                      " has an unexpected size or no point values" +
                      (messages.first().empty() ? "" : ": " + messages.first()));
    data.fields.push_back(std::move(f));
  }
}

} // namespace erodem::foam2h5
