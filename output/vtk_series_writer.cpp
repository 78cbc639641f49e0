#include "output/vtk_series_writer.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cstdio>
#include <sstream>

#include "core/errors.hpp"
#include "output/atomic_file.hpp"

namespace meshfree {

namespace {

vtkNew<vtkDoubleArray> make_array(const std::string& name, int components, Index n) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name.c_str());
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(n);
  return a;
}

}  // namespace

VtkSeriesWriter::VtkSeriesWriter(std::filesystem::path dir, std::string case_name)
    : dir_(std::move(dir)), case_(std::move(case_name)) {}

std::filesystem::path VtkSeriesWriter::write(double time, const NodeSet& nodes,
                                             const PointFields& fields) {
  const Index n = nodes.size();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> cells;
  for (Index i = 0; i < n; ++i) {
    double p[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < nodes.dim(); ++a) p[a] = nodes.coord(i, a);
    points->SetPoint(i, p);
    const vtkIdType id = i;
    cells->InsertNextCell(1, &id);
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->SetCells(VTK_VERTEX, cells);
  auto* pd = grid->GetPointData();
  for (const auto& [name, v] : fields.scalars) {
    if (v.size() != n) throw RunError("VtkSeriesWriter: field " + name + " has the wrong size");
    auto a = make_array(name, 1, n);
    for (Index i = 0; i < n; ++i) a->SetValue(i, v[i]);
    pd->AddArray(a);
  }
  for (const auto& [name, m] : fields.vectors) {
    if (m.cols() != n || m.rows() > 3)
      throw RunError("VtkSeriesWriter: vector field " + name + " has the wrong shape");
    auto a = make_array(name, 3, n);
    for (Index i = 0; i < n; ++i) {
      double t[3] = {0.0, 0.0, 0.0};
      for (Eigen::Index c = 0; c < m.rows(); ++c) t[c] = m(c, i);
      a->SetTuple(i, t);
    }
    pd->AddArray(a);
  }
  vtkNew<vtkIntArray> kind;
  kind->SetName("boundary_kind");
  kind->SetNumberOfTuples(n);
  auto dx = make_array("dx", 1, n);
  for (Index i = 0; i < n; ++i) {
    kind->SetValue(i, static_cast<int>(nodes.tag(i).kind));
    dx->SetValue(i, nodes.spacing(i));
  }
  pd->AddArray(kind);
  pd->AddArray(dx);

  char name[64];
  std::snprintf(name, sizeof name, "_%04zu.vtu", frames_.size());
  const std::string file = case_ + name;
  write_atomically(dir_ / file, [&](const std::filesystem::path& tmp) {
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(grid);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    if (writer->Write() != 1) throw RunError("VTK could not write " + (dir_ / file).string());
  });
  frames_.emplace_back(time, file);
  write_pvd();
  return dir_ / file;
}

void VtkSeriesWriter::write_pvd() const {
  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "  <Collection>\n";
  char t[64];
  for (const auto& [time, file] : frames_) {
    std::snprintf(t, sizeof t, "%.12g", time);
    x << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
  }
  x << "  </Collection>\n</VTKFile>\n";
  write_text_atomically(pvd_path(), x.str());
}

}  // namespace meshfree
