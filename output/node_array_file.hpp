// Node arrays of a checkpoint, written and read by every process at once through MPI-IO
//: one file holds the arrays one after another, each in node-set order, a node's
// values together (rows x columns doubles, row-major, in this machine's byte order). Each
// process writes and reads only the rows it owns, through a file view of those rows, so no
// process ever holds a whole field, and a file written by P processes reads back on any other
// count (the rows are placed by node-set index, not by process). On one process it is an
// ordinary binary file.
#pragma once

#include <mpi.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/operators/fields.hpp"

namespace meshfree {

// Where one array lies in the file.
struct NodeArrayEntry {
  std::string name;
  int columns = 0;
  std::int64_t offset = 0;  // bytes from the start of the file
};

// Writes the arrays to `path` (created, or replaced and cut to size): each is this process's
// rows, one for each node-set index in `owned`, of a node set of `global_rows` nodes. Every
// array has owned.size() rows. Collective over comm; a failure on any process (an array of
// the wrong size, the file that cannot be opened or written) is a RunError on every process,
// with the first failing process's reason.
std::vector<NodeArrayEntry> write_node_arrays(
    MPI_Comm comm, const std::filesystem::path& path, std::span<const Index> owned,
    Index global_rows, const std::vector<std::pair<std::string, const Fields*>>& arrays);

// This process's rows (those `owned` lists, in that order) of one array of the file. The file
// must hold global_rows x entry.columns values at entry.offset. Collective; RunError on every
// process if any failed (missing or short file).
Fields read_node_array(MPI_Comm comm, const std::filesystem::path& path,
                       const NodeArrayEntry& entry, std::span<const Index> owned,
                       Index global_rows);

}  // namespace meshfree
