#include "output/vtk_series_writer.hpp"

#include <vtkCellArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkMPIController.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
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
#include "core/common/errors.hpp"
#include "core/parallel/node_values.hpp"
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

// The node positions as VTK points (z = 0 below 3D).
vtkSmartPointer<vtkPoints> node_points(const NodeSet& nodes) {
  const Index n = nodes.size();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (Index i = 0; i < n; ++i) {
    double p[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < nodes.dim(); ++a) p[a] = nodes.coord(i, a);
    points->SetPoint(i, p);
  }
  return points;
}

// The cells on the grid: the list's, or one vertex per node when it has none.
void set_cells(vtkUnstructuredGrid* grid, const NodeCells& cell_list, Index n) {
  vtkNew<vtkCellArray> cells;
  int type = VTK_VERTEX;
  if (cell_list.points_per_cell == 0) {
    for (Index i = 0; i < n; ++i) {
      const vtkIdType id = i;
      cells->InsertNextCell(1, &id);
    }
  } else {
    const int per = cell_list.points_per_cell;
    type = per == 2 ? VTK_LINE : per == 3 ? VTK_TRIANGLE : VTK_TETRA;
    vtkIdType ids[4];
    for (Index c = 0; c < cell_list.count(); ++c) {
      for (int k = 0; k < per; ++k) ids[k] = cell_list.connectivity[std::size_t(c) * per + k];
      cells->InsertNextCell(per, ids);
    }
  }
  grid->SetCells(type, cells);
}

// The case's fields: scalars, then vectors (padded to 3 components).
void add_fields(vtkPointData* pd, const PointFields& fields, Index n) {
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
}

// Every frame's node arrays: boundary_kind, dx, the duplicate flags of other pieces' points
// (when flags), then the case's integer fields.
void add_node_arrays(vtkPointData* pd, const NodeSet& nodes, const PointFields& fields,
                     Index duplicates_from, bool flags) {
  const Index n = nodes.size();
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
  // Other pieces' points, which ParaView counts once. Every piece carries the flags, all zero
  // when it holds none: the .pvtu declares the arrays of the first piece, and VTK's parallel
  // reader fills a piece's missing array with whatever memory held.
  if (flags) {
    vtkNew<vtkUnsignedCharArray> ghost;
    ghost->SetName(vtkDataSetAttributes::GhostArrayName());
    ghost->SetNumberOfTuples(n);
    for (Index i = 0; i < n; ++i)
      ghost->SetValue(i, i < duplicates_from ? 0 : vtkDataSetAttributes::DUPLICATEPOINT);
    pd->AddArray(ghost);
  }
  for (const auto& [name, v] : fields.integers) {
    if (v.size() != n) throw RunError("VtkSeriesWriter: field " + name + " has the wrong size");
    vtkNew<vtkIntArray> a;
    a->SetName(name.c_str());
    a->SetNumberOfTuples(n);
    for (Index i = 0; i < n; ++i) a->SetValue(i, v[i]);
    pd->AddArray(a);
  }
}

// The frame's field data: its time and what the boundary_kind codes mean.
void add_frame_data(vtkUnstructuredGrid* grid, double time) {
  // ParaView reads TimeValue when a .vtu is opened alone.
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
}

}  // namespace

VtkCells vtk_cells_from_name(const std::string& name) {
  if (name == "delaunay") return VtkCells::Delaunay;
  if (name == "vertex") return VtkCells::Vertex;
  throw InputError("invalid parameter --vtk-cells = " + name + ": must be delaunay or vertex");
}

VtkSeriesWriter::VtkSeriesWriter(std::filesystem::path dir, std::string case_name, VtkCells cells,
                                 std::optional<double> resume_time, const ProcessGroup* pieces)
    : dir_(std::move(dir)),
      pieces_(pieces && pieces->size > 1 ? pieces : nullptr),
      case_(std::move(case_name)),
      cell_mode_(cells) {
  // A restart keeps the frames of the run it continues up to its checkpoint's time (every
  // process reads the same .pvd, so all number the next frame alike); a kept .pvtu keeps the
  // pieces it names, whatever the number of processes that wrote them.
  std::set<std::string> keep;
  if (resume_time) {
    std::ifstream in(pvd_path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::regex entry("timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), entry);
         it != std::sregex_iterator(); ++it) {
      const double t = std::strtod((*it)[1].str().c_str(), nullptr);
      const std::string file = (*it)[2].str();
      if (t > *resume_time + 1e-12 * std::max(1.0, std::abs(*resume_time)) ||
          file.find('/') != std::string::npos || !std::filesystem::exists(dir_ / file))
        break;
      frames_.emplace_back(t, file);
      keep.insert(file);
      if (file.size() > 5 && file.compare(file.size() - 5, 5, ".pvtu") == 0) {
        std::ifstream pin(dir_ / file);
        const std::string ptext((std::istreambuf_iterator<char>(pin)),
                                std::istreambuf_iterator<char>());
        const std::regex source("<Piece Source=\"([^\"/]+)\"");
        for (auto p = std::sregex_iterator(ptext.begin(), ptext.end(), source);
             p != std::sregex_iterator(); ++p)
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
    const std::regex frame_name(
        std::regex_replace(case_, std::regex(R"([.^$|()\[\]{}*+?\\-])"), R"(\$&)") +
        R"(_[0-9]{4}(_[0-9]+)?\.p?vtu)");
    for (const auto& entry : std::filesystem::directory_iterator(dir_, ec)) {
      const std::string name = entry.path().filename().string();
      if (std::regex_match(name, frame_name) && !keep.count(name))
        std::filesystem::remove(entry.path(), ec);
    }
    std::filesystem::remove(pvd_path(), ec);
    if (!frames_.empty()) write_pvd();
  };
  if (pieces_)
    pieces_->on_root(clean);  // a failure there stops every process
  else
    clean();
}

void VtkSeriesWriter::piece_cells(const DistributedBlock& block, const NodeCells& cells) {
  seam_block_.emplace();  // what the seams need of the block: its owned nodes
  seam_block_->owned = block.owned;
  seam_block_->global_count = block.global_count;
  seam_block_->split = true;
  // The cells' nodes other pieces own follow the owned rows, in node-set order.
  const Index m = block.owned_count();
  std::vector<std::pair<Index, Index>> own;  // (node-set index, owned row), sorted
  own.reserve(static_cast<std::size_t>(m));
  for (Index r = 0; r < m; ++r) own.emplace_back(block.owned[r], r);
  std::sort(own.begin(), own.end());
  auto owned_row = [&](Index f) {
    const auto it = std::lower_bound(own.begin(), own.end(), std::pair<Index, Index>(f, -1));
    return it != own.end() && it->first == f ? it->second : Index{-1};
  };
  seam_.clear();
  for (Index f : cells.connectivity)
    if (owned_row(f) < 0) seam_.push_back(f);
  std::sort(seam_.begin(), seam_.end());
  seam_.erase(std::unique(seam_.begin(), seam_.end()), seam_.end());
  seam_cells_ = cells;
  for (Index& f : seam_cells_.connectivity) {
    const Index r = owned_row(f);
    f = r >= 0 ? r
               : m + static_cast<Index>(std::lower_bound(seam_.begin(), seam_.end(), f) -
                                        seam_.begin());
  }
}

void VtkSeriesWriter::close_seams(const DistributedBlock& block,
                                  const std::array<Index, 3>& grid_size) {
  if (!pieces_ || pieces_->size == 1 || !block.split) return;
  const int dim = grid_size[2] > 1 ? 3 : 2;
  piece_cells(block, tensor_grid_cells(dim, grid_size, block.owned, [](Index f) { return f; }));
}

void VtkSeriesWriter::close_seams(const DistributedBlock& block, const NodeSet& whole) {
  if (!pieces_ || pieces_->size == 1 || !block.split || whole.dim() < 2) return;
  if (const std::optional<std::array<Index, 3>> size = flat_grid_size(whole))
    return close_seams(block, *size);
  // Any other layout: the whole set's Delaunay cells (every process triangulates the same
  // points in the same order, so they agree), each to the piece that owns its lowest node.
  std::vector<char> mine(static_cast<std::size_t>(whole.size()), 0);
  for (Index i : block.owned) mine[static_cast<std::size_t>(i)] = 1;
  const NodeCells all = delaunay_cells(whole);
  NodeCells kept;
  kept.points_per_cell = all.points_per_cell;
  const std::size_t per = static_cast<std::size_t>(all.points_per_cell);
  for (std::size_t c = 0; c < static_cast<std::size_t>(all.count()); ++c) {
    const auto first = all.connectivity.begin() + static_cast<std::ptrdiff_t>(c * per);
    if (mine[static_cast<std::size_t>(
            *std::min_element(first, first + static_cast<std::ptrdiff_t>(per)))])
      kept.connectivity.insert(kept.connectivity.end(), first,
                               first + static_cast<std::ptrdiff_t>(per));
  }
  piece_cells(block, kept);
}

std::filesystem::path VtkSeriesWriter::write(double time, const NodeSet& nodes,
                                             const PointFields& fields) {
  if (!seam_block_ || cell_mode_ == VtkCells::Vertex)
    return write_frame(time, nodes, fields, nodes.size());
  const DistributedBlock& block = *seam_block_;
  const Index m = block.owned_count(), dim = nodes.dim();
  if (nodes.size() != m)
    throw RunError("VtkSeriesWriter: the piece is not the block's owned nodes");
  for (const auto& [name, v] : fields.scalars)
    if (v.size() != m) throw RunError("VtkSeriesWriter: field " + name + " has the wrong size");
  for (const auto& [name, v] : fields.vectors)
    if (v.cols() != m || v.rows() > 3)
      throw RunError("VtkSeriesWriter: vector field " + name + " has the wrong shape");
  for (const auto& [name, v] : fields.integers)
    if (v.size() != m) throw RunError("VtkSeriesWriter: field " + name + " has the wrong size");
  // Every value a point carries, packed a row a node: coordinates, spacing, boundary kind, the
  // scalars, the vectors (3 each), the integers; the other pieces' nodes' rows come from them.
  const Index columns = dim + 2 +
                        static_cast<Index>(fields.scalars.size() + 3 * fields.vectors.size() +
                                           fields.integers.size());
  Fields packed(m, columns);
  for (Index r = 0; r < m; ++r) {
    Index c = 0;
    for (int a = 0; a < dim; ++a) packed(r, c++) = nodes.coord(r, a);
    packed(r, c++) = nodes.spacing(r);
    packed(r, c++) = static_cast<double>(nodes.tag(r).kind);
    for (const auto& [name, v] : fields.scalars) packed(r, c++) = v[r];
    for (const auto& [name, v] : fields.vectors)
      for (Eigen::Index k = 0; k < 3; ++k) packed(r, c++) = k < v.rows() ? v(k, r) : 0.0;
    for (const auto& [name, v] : fields.integers) packed(r, c++) = v[r];
  }
  const Fields seam = values_at_nodes(*pieces_, block, packed, seam_);
  const Index s = seam.rows();
  NodeSet piece = nodes;
  PointFields all;
  Index c = dim + 2;
  for (const auto& [name, v] : fields.scalars) {
    Eigen::VectorXd w(m + s);
    w << v, seam.col(c++);
    all.scalars.emplace_back(name, std::move(w));
  }
  for (const auto& [name, v] : fields.vectors) {
    Eigen::MatrixXd w = Eigen::MatrixXd::Zero(v.rows(), m + s);
    w.leftCols(m) = v;
    for (Eigen::Index k = 0; k < v.rows(); ++k) w.row(k).tail(s) = seam.col(c + k).transpose();
    c += 3;
    all.vectors.emplace_back(name, std::move(w));
  }
  for (const auto& [name, v] : fields.integers) {
    Eigen::VectorXi w(m + s);
    w.head(m) = v;
    for (Index k = 0; k < s; ++k) w[m + k] = static_cast<int>(std::lround(seam(k, c)));
    ++c;
    all.integers.emplace_back(name, std::move(w));
  }
  piece.reserve(m + s);
  for (Index k = 0; k < s; ++k) {
    BoundaryTag tag;
    tag.kind = static_cast<BoundaryKind>(std::lround(seam(k, dim + 1)));
    const double dx = seam(k, dim);
    piece.add(seam.row(k).head(dim).transpose(), dx, std::pow(dx, static_cast<double>(dim)), tag);
  }
  return write_frame(time, piece, all, m);
}

std::filesystem::path VtkSeriesWriter::write_frame(double time, const NodeSet& nodes,
                                                   const PointFields& fields,
                                                   Index duplicates_from) {
  const Index n = nodes.size();
  // Cells of the node set (adapt/delaunay_cells), computed once per node set: frames of the
  // same nodes share them; a distributed piece has the cells close_seams gave it.
  const bool seams = seam_block_ && cell_mode_ != VtkCells::Vertex;
  const std::uint64_t key = seams ? 0 : node_set_fingerprint(nodes);
  if (!seams && cell_mode_ == VtkCells::Vertex) {
    cells_ = NodeCells{};
  } else if (!seams && key != cells_key_) {
    cells_ = delaunay_cells(nodes);
    if (inside_) cells_ = cells_inside(cells_, nodes, inside_);
    cells_key_ = key;
  }
  const NodeCells& cell_list = seams ? seam_cells_ : cells_;
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(node_points(nodes));
  set_cells(grid, cell_list, n);
  add_fields(grid->GetPointData(), fields, n);
  add_node_arrays(grid->GetPointData(), nodes, fields, duplicates_from,
                  duplicates_from < n || pieces_);
  add_frame_data(grid, time);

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
  writer->SetWriteSummaryFile(1);  // on every process: the controller's process 0 writes it, the
                                   // rest take part in the gather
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
    if (ec)
      failure = "could not move " + (staging / piece).string() + " into " + dir_.string() + ": " +
                ec.message();
  }
  // Every piece in place (or the frame failed on every process), then the .pvtu.
  const int failed = pieces_->max(failure.empty() ? 0 : 1);
  if (failed && failure.empty()) failure = "another process could not write its piece of " + frame;
  if (!failure.empty()) throw RunError(failure);
  pieces_->on_root([&] {
    std::filesystem::rename(summary, dir_ / (frame + ".pvtu"), ec);
    if (ec)
      throw RunError("could not move " + summary.string() + " into " + dir_.string() + ": " +
                     ec.message());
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
