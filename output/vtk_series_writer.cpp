#include "output/vtk_series_writer.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkMPIController.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPUnstructuredGridWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>

#include "adapt/delaunay_cells.hpp"
#include "core/errors.hpp"
#include "output/atomic_file.hpp"

namespace meshfree {

namespace {

// FNV-1a over the dimension and the coordinates: the same for the same node set, whatever
// object holds it (adaptive runs make a new one per change).
std::uint64_t node_set_fingerprint(const NodeSet& nodes) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, std::size_t bytes) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) h = (h ^ b[k]) * 1099511628211ull;
  };
  const int dim = nodes.dim();
  mix(&dim, sizeof dim);
  const auto positions = nodes.positions();
  mix(positions.data(), sizeof(double) * static_cast<std::size_t>(positions.size()));
  return h;
}

vtkNew<vtkDoubleArray> make_array(const std::string& name, int components, Index n) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name.c_str());
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(n);
  return a;
}

}  // namespace

VtkCells vtk_cells_from_name(const std::string& name) {
  if (name == "delaunay") return VtkCells::Delaunay;
  if (name == "vertex") return VtkCells::Vertex;
  throw InputError("invalid parameter --vtk-cells = " + name + ": must be delaunay or vertex");
}

VtkSeriesWriter::VtkSeriesWriter(std::filesystem::path dir, std::string case_name, VtkCells cells,
                                 std::optional<double> resume_time, const ProcessGroup* pieces)
    : dir_(std::move(dir)), pieces_(pieces && pieces->size > 1 ? pieces : nullptr), case_(std::move(case_name)),
      cell_mode_(cells) {
  // A restart keeps the frames of the run it continues up to its checkpoint's time (every
  // process reads the same .pvd, so all number the next frame alike); a kept .pvtu keeps the
  // pieces it names, whatever the number of processes that wrote them.
  std::set<std::string> keep;
  if (resume_time) {
    std::ifstream in(pvd_path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::regex entry("timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), entry); it != std::sregex_iterator(); ++it) {
      const double t = std::strtod((*it)[1].str().c_str(), nullptr);
      const std::string file = (*it)[2].str();
      if (t > *resume_time + 1e-12 * std::max(1.0, std::abs(*resume_time)) ||
          file.find('/') != std::string::npos || !std::filesystem::exists(dir_ / file))
        break;
      frames_.emplace_back(t, file);
      keep.insert(file);
      if (file.size() > 5 && file.compare(file.size() - 5, 5, ".pvtu") == 0) {
        std::ifstream pin(dir_ / file);
        const std::string ptext((std::istreambuf_iterator<char>(pin)), std::istreambuf_iterator<char>());
        const std::regex source("<Piece Source=\"([^\"/]+)\"");
        for (auto p = std::sregex_iterator(ptext.begin(), ptext.end(), source); p != std::sregex_iterator(); ++p)
          keep.insert((*p)[1].str());
      }
    }
  }
  // Every process has read the .pvd before the first one rewrites it below: the agreement on the
  // frame count is a collective, so none passes it before all have read (without it, a process
  // late to read the .pvd found it removed, numbered its frames from 0 and overwrote the first
  // frame's piece: seen on a 2 -> 3 process restart under load).
  if (pieces_) {
    const int count = static_cast<int>(frames_.size());
    if (pieces_->max(count) != count || pieces_->max(-count) != -count)
      throw RunError("the processes read different frame lists from " + pvd_path().string());
  }
  // VTK's own console messages off: every write's result and error code are checked and
  // reported as our error (exit 3) instead.
  vtkObject::GlobalWarningDisplayOff();
  // Frames of an earlier run of this case in the folder would mix with ours (a rerun with
  // fewer frames left them orphaned): they go. The folder's lock (output/output_lock) says no
  // run of ours is writing them.
  // Frames of a distributed run are <case>_NNNN.pvtu and <case>_NNNN_<p>.vtu.
  std::error_code ec;
  auto clean = [&] {
    const std::regex frame_name(std::regex_replace(case_, std::regex(R"([.^$|()\[\]{}*+?\\-])"), R"(\$&)") +
                                R"(_[0-9]{4}(_[0-9]+)?\.p?vtu)");
    for (const auto& entry : std::filesystem::directory_iterator(dir_, ec)) {
      const std::string name = entry.path().filename().string();
      if (std::regex_match(name, frame_name) && !keep.count(name)) std::filesystem::remove(entry.path(), ec);
    }
    std::filesystem::remove(pvd_path(), ec);
    if (!frames_.empty()) write_pvd();
  };
  if (pieces_) pieces_->on_root(clean);  // a failure there stops every process
  else clean();
}

std::filesystem::path VtkSeriesWriter::write(double time, const NodeSet& nodes,
                                             const PointFields& fields) {
  const Index n = nodes.size();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (Index i = 0; i < n; ++i) {
    double p[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < nodes.dim(); ++a) p[a] = nodes.coord(i, a);
    points->SetPoint(i, p);
  }
  // Cells of the node set (adapt/delaunay_cells), computed once per node set: frames of the
  // same nodes share them.
  const std::uint64_t key = node_set_fingerprint(nodes);
  if (cell_mode_ == VtkCells::Vertex) {
    cells_ = NodeCells{};
  } else if (key != cells_key_) {
    cells_ = delaunay_cells(nodes);
    cells_key_ = key;
  }
  vtkNew<vtkCellArray> cells;
  int type = VTK_VERTEX;
  if (cells_.points_per_cell == 0) {
    for (Index i = 0; i < n; ++i) {
      const vtkIdType id = i;
      cells->InsertNextCell(1, &id);
    }
  } else {
    type = cells_.points_per_cell == 2 ? VTK_LINE : cells_.points_per_cell == 3 ? VTK_TRIANGLE : VTK_TETRA;
    vtkIdType ids[4];
    for (Index c = 0; c < cells_.count(); ++c) {
      for (int k = 0; k < cells_.points_per_cell; ++k) ids[k] = cells_.connectivity[std::size_t(c) * cells_.points_per_cell + k];
      cells->InsertNextCell(cells_.points_per_cell, ids);
    }
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->SetCells(type, cells);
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
  for (const auto& [name, v] : fields.integers) {
    if (v.size() != n) throw RunError("VtkSeriesWriter: field " + name + " has the wrong size");
    vtkNew<vtkIntArray> a;
    a->SetName(name.c_str());
    a->SetNumberOfTuples(n);
    for (Index i = 0; i < n; ++i) a->SetValue(i, v[i]);
    pd->AddArray(a);
  }
  // The frame's own time (ParaView reads TimeValue when a .vtu is opened alone) and what the
  // boundary_kind codes mean.
  vtkNew<vtkDoubleArray> time_value;
  time_value->SetName("TimeValue");
  time_value->SetNumberOfTuples(1);
  time_value->SetValue(0, time);
  grid->GetFieldData()->AddArray(time_value);
  vtkNew<vtkStringArray> codes;
  codes->SetName("boundary_kind_codes");
  codes->SetNumberOfValues(3);
  codes->SetValue(static_cast<int>(BoundaryKind::Interior), "0 interior");
  codes->SetValue(static_cast<int>(BoundaryKind::Dirichlet), "1 Dirichlet");
  codes->SetValue(static_cast<int>(BoundaryKind::Neumann), "2 Neumann");
  grid->GetFieldData()->AddArray(codes);

  char name[64];
  std::snprintf(name, sizeof name, "_%04zu.vtu", frames_.size());
  const std::string file = case_ + name;
  if (pieces_) {
    const std::string pvtu = write_pieces(file.substr(0, file.size() - 4), grid);
    frames_.emplace_back(time, pvtu);
    pieces_->on_root([&] { write_pvd(); });
    return dir_ / pvtu;
  }
  write_atomically(dir_ / file, [&](const std::filesystem::path& tmp) {
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(grid);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    // Write()'s result alone misses a short write (a full disk, a file-size limit): the
    // writer's error code says it.
    if (writer->Write() != 1 || writer->GetErrorCode() != 0)
      throw RunError("VTK could not write " + (dir_ / file).string() + " (" +
                     vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode()) + ")");
  });
  frames_.emplace_back(time, file);
  write_pvd();
  return dir_ / file;
}

std::string VtkSeriesWriter::write_pieces(const std::string& frame, vtkUnstructuredGrid* grid) {
  const std::filesystem::path staging = dir_ / ".pieces";
  std::error_code ec;
  if (pieces_->is_root()) std::filesystem::create_directories(staging, ec);
  MPI_Barrier(pieces_->comm);
  // VTK names piece p <frame>_<p>.vtu beside the .pvtu; the first process writes the .pvtu too,
  // listing the pieces its MPI controller says were written (VTK's controller on the processes
  // of the run, MPI already started by PETSc).
  static vtkMPIController* controller = [] {
    vtkMPIController* c = vtkMPIController::New();
    c->Initialize(nullptr, nullptr, 1);
    return c;
  }();
  vtkNew<vtkXMLPUnstructuredGridWriter> writer;
  writer->SetController(controller);
  const std::filesystem::path summary = staging / (frame + ".pvtu");
  writer->SetFileName(summary.c_str());
  writer->SetInputData(grid);
  writer->SetNumberOfPieces(pieces_->size);
  writer->SetStartPiece(pieces_->rank);
  writer->SetEndPiece(pieces_->rank);
  writer->SetWriteSummaryFile(1);  // on every process: the controller's process 0 writes it, the rest take part in the gather
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  const std::string piece = frame + "_" + std::to_string(pieces_->rank) + ".vtu";
  std::string failure;
  if (writer->Write() != 1 || writer->GetErrorCode() != 0)
    failure = "VTK could not write the piece " + (staging / piece).string() + " (" +
              vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode()) + ")";
  if (failure.empty()) {
    std::filesystem::rename(staging / piece, dir_ / piece, ec);
    if (ec) failure = "could not move " + (staging / piece).string() + " into " + dir_.string() + ": " + ec.message();
  }
  // Every piece in place (or the frame failed on every process), then the .pvtu.
  const int failed = pieces_->max(failure.empty() ? 0 : 1);
  if (failed && failure.empty()) failure = "another process could not write its piece of " + frame;
  if (!failure.empty()) throw RunError(failure);
  pieces_->on_root([&] {
    std::filesystem::rename(summary, dir_ / (frame + ".pvtu"), ec);
    if (ec) throw RunError("could not move " + summary.string() + " into " + dir_.string() + ": " + ec.message());
    std::filesystem::remove(staging, ec);
  });
  return frame + ".pvtu";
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
