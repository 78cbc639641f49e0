// VtkSeriesWriter: fields on a node set as a ParaView time series, one .vtu per output time
// (written with VTK's XML writer) and a .pvd collection naming them with their times. The
// points carry Delaunay cells (adapt/delaunay_cells: segments, triangles, tetrahedra), so
// ParaView's interpolating filters work on the files as they are. Every
// file is written atomically and the .pvd is rewritten after each frame, so the series on disk
// is always complete up to the last frame written. A distributed run (pieces given, more than
// one process) writes one piece per process and frame, <case>_NNNN_<p>.vtu, with VTK's parallel
// XML writer, and the first process the <case>_NNNN.pvtu that lists them; the .pvd lists the
// .pvtu files. Each process writes its piece into a staging folder and moves it when done; the
// .pvtu follows once every piece is in place. Pieces of a tensor grid (close_seams) carry the
// grid's cells whose lowest corner they own, with the corners other pieces own as duplicate
// points (vtkGhostType), so that the pieces' cells tile the grid without seams.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "adapt/delaunay_cells.hpp"
#include "core/nodes/node_set.hpp"
#include "core/parallel/distributed_block.hpp"

class vtkUnstructuredGrid;

namespace meshfree {

struct PointFields {
  std::vector<std::pair<std::string, Eigen::VectorXd>> scalars;
  std::vector<std::pair<std::string, Eigen::MatrixXd>> vectors;   // dim x N, padded to 3 components
  std::vector<std::pair<std::string, Eigen::VectorXi>> integers;  // written as Int32 (e.g. level)
};

// The .vtu cells: the nodes' Delaunay cells (default; ParaView's interpolating filters need
// them) or one vertex per node (smaller files, the points only).
enum class VtkCells { Delaunay, Vertex };
VtkCells vtk_cells_from_name(const std::string& name);  // InputError naming --vtk-cells

class VtkSeriesWriter {
 public:
  // Removes the frames (<case>_NNNN.vtu, <case>.pvd) an earlier run left in dir, except, when
  // resume_time is given (a restart from a checkpoint at that time), the frames the .pvd lists
  // at times up to it: the series goes on from them.
  // pieces: the processes of a distributed run (every one constructs the writer; the first
  // clears the folder's old frames).
  VtkSeriesWriter(std::filesystem::path dir, std::string case_name,
                  VtkCells cells = VtkCells::Delaunay,
                  std::optional<double> resume_time = std::nullopt,
                  const ProcessGroup* pieces = nullptr);

  // Writes <case>_<k>.vtu with the node points and their cells, the fields, the node tags
  // (boundary_kind with its codes named in the field data, dx) and the time as TimeValue field
  // data; then rewrites <case>.pvd. time is in the case's own time unit. Returns the .vtu path.
  // With pieces: nodes and fields are this process's piece, every process calls write (it is
  // collective: a failed piece fails the frame on every process), and the path is the .pvtu.
  std::filesystem::path write(double time, const NodeSet& nodes, const PointFields& fields);

  // The pieces are parts of a tensor grid of grid_size nodes whose node-set index is the flat
  // index i + n0 (j + n1 k) (adapt/delaunay_cells' flat_grid_size): write() is then given the
  // block's owned nodes in its owned order, and each frame's piece adds the corners of its cells
  // that other processes own, with their values fetched from them (core/parallel/node_values).
  // Collective at each write; nothing on one process.
  void close_seams(const DistributedBlock& block, const std::array<Index, 3>& grid_size);
  // The same for `whole`, the node set the block splits: as above when it is a tensor grid in
  // flat order; any other layout takes the whole set's Delaunay cells (the same on every
  // process), each in the piece that owns its lowest node (O(N) cells on every process, as the
  // whole set is).
  void close_seams(const DistributedBlock& block, const NodeSet& whole);

  // The domain the cells must lie in when it is not the nodes' convex hull: Delaunay cells whose
  // centroid it does not contain are left out (adapt/delaunay_cells' cells_inside).
  void set_domain(std::function<bool(const Eigen::Vector3d&)> inside) {
    inside_ = std::move(inside);
  }

  std::filesystem::path pvd_path() const { return dir_ / (case_ + ".pvd"); }
  std::size_t frames() const { return frames_.size(); }

 private:
  void write_pvd() const;
  // The frame of these nodes and fields; nodes from `duplicates_from` on are other pieces'
  // corners (cells: seam_cells_).
  std::filesystem::path write_frame(double time, const NodeSet& nodes, const PointFields& fields,
                                    Index duplicates_from);
  // The piece's cells from cells in node-set numbering: seam_ and seam_cells_.
  void piece_cells(const DistributedBlock& block, const NodeCells& cells);
  std::string write_pieces(const std::string& frame, vtkUnstructuredGrid* grid);
  std::filesystem::path dir_;
  const ProcessGroup* pieces_ = nullptr;  // null or one process: a plain series
  std::string case_;
  VtkCells cell_mode_;
  std::vector<std::pair<double, std::string>> frames_;
  std::uint64_t cells_key_ = 0;  // fingerprint of the node set cells_ belong to
  NodeCells cells_;
  std::function<bool(const Eigen::Vector3d&)> inside_;  // empty: the convex hull
  std::optional<DistributedBlock> seam_block_;          // close_seams' block's owned nodes
  std::vector<Index>
      seam_;              // node-set indices of the other pieces' corners this piece's cells need
  NodeCells seam_cells_;  // the piece's cells, owned rows then seam_ numbered
};

}  // namespace meshfree
