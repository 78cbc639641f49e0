#include "output/node_array_file.hpp"

#include <algorithm>
#include <climits>
#include <numeric>

#include "core/common/errors.hpp"

namespace meshfree {

namespace {

// Throws on every process when any process has a non-empty `error`: the lowest failing
// process's text, as an InputError (a bad --restart) or a RunError. Collective.
void agree(MPI_Comm comm, const std::string& error, bool input = false) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  int failing = error.empty() ? size : rank;
  MPI_Allreduce(MPI_IN_PLACE, &failing, 1, MPI_INT, MPI_MIN, comm);
  if (failing == size) return;
  int length = rank == failing ? static_cast<int>(error.size()) : 0;
  MPI_Bcast(&length, 1, MPI_INT, failing, comm);
  std::string text(static_cast<std::size_t>(length), ' ');
  if (rank == failing) text = error;
  MPI_Bcast(text.data(), length, MPI_CHAR, failing, comm);
  if (input) throw InputError(text);
  throw RunError(text);
}

std::string mpi_error_text(int code) {
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  return std::string(text, static_cast<std::size_t>(length));
}

// A file every process has open: each collective call's result is agreed on, and on a failure
// anywhere every process closes the file and throws (so no process waits in a call the others
// left).
struct OpenFile {
  MPI_Comm comm;
  MPI_File file;
  std::string what;    // "cannot write <path>"
  bool input = false;  // failures are a bad --restart
  void check(int rc, const std::string& error = {}) const {
    std::string e = rc != MPI_SUCCESS ? what + " (" + mpi_error_text(rc) + ")" : error;
    int failed = e.empty() ? 0 : 1;
    MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MAX, comm);
    if (failed == 0) return;
    MPI_File f = file;
    MPI_File_close(&f);
    agree(comm, e, input);
    throw RunError(what);  // not reached: agree throws when any process failed
  }
  void fail(const std::string& error) const { check(MPI_SUCCESS, error); }
  void close() const {
    MPI_File f = file;
    const int rc = MPI_File_close(&f);
    agree(comm, rc == MPI_SUCCESS ? "" : what + " (" + mpi_error_text(rc) + ")");
  }
};

// The owned rows in ascending node-set order (a file view's displacements must not decrease).
std::vector<std::size_t> ascending(std::span<const Index> owned) {
  std::vector<std::size_t> order(owned.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return owned[a] < owned[b]; });
  return order;
}

// The file type that selects the owned rows (in `order`, ascending) of an array of `columns`
// values a row; freed with the view.
struct RowView {
  MPI_Datatype file_type = MPI_DATATYPE_NULL;
  MPI_Datatype row_type = MPI_DATATYPE_NULL;
  RowView(std::span<const Index> owned, const std::vector<std::size_t>& order, int columns) {
    std::vector<MPI_Aint> displacements(order.size());
    for (std::size_t k = 0; k < order.size(); ++k)
      displacements[k] =
          static_cast<MPI_Aint>(owned[order[k]]) * columns * static_cast<MPI_Aint>(sizeof(double));
    MPI_Type_contiguous(columns, MPI_DOUBLE, &row_type);
    MPI_Type_commit(&row_type);
    MPI_Type_create_hindexed_block(static_cast<int>(order.size()), 1, displacements.data(),
                                   row_type, &file_type);
    MPI_Type_commit(&file_type);
  }
  ~RowView() {
    MPI_Type_free(&file_type);
    MPI_Type_free(&row_type);
  }
  RowView(const RowView&) = delete;
  RowView& operator=(const RowView&) = delete;
};

// The checks both directions share: the counts fit MPI's int and every row is in the set.
std::string count_error(std::span<const Index> owned, Index global_rows, int columns) {
  if (static_cast<long long>(owned.size()) * std::max(columns, 1) > INT_MAX)
    return "a checkpoint array of " + std::to_string(owned.size()) + " x " +
           std::to_string(columns) + " values on one process is beyond MPI's count";
  for (Index i : owned)
    if (i < 0 || i >= global_rows)
      return "a checkpoint row " + std::to_string(i) + " outside the node set of " +
             std::to_string(global_rows);
  return {};
}

}  // namespace

std::vector<NodeArrayEntry> write_node_arrays(
    MPI_Comm comm, const std::filesystem::path& path, std::span<const Index> owned,
    Index global_rows, const std::vector<std::pair<std::string, const Fields*>>& arrays) {
  std::vector<NodeArrayEntry> entries;
  std::int64_t end = 0;
  std::string error;
  for (const auto& [name, a] : arrays) {
    entries.push_back({name, static_cast<int>(a->cols()), end});
    end += static_cast<std::int64_t>(global_rows) * a->cols() *
           static_cast<std::int64_t>(sizeof(double));
    if (error.empty() && a->rows() != static_cast<Index>(owned.size()))
      error = "the checkpoint array " + name + " has " + std::to_string(a->rows()) +
              " rows, not this process's " + std::to_string(owned.size());
    if (error.empty()) error = count_error(owned, global_rows, static_cast<int>(a->cols()));
  }
  agree(comm, error);

  MPI_File file;
  const int rc =
      MPI_File_open(comm, path.c_str(), MPI_MODE_CREATE | MPI_MODE_WRONLY, MPI_INFO_NULL, &file);
  agree(comm, rc == MPI_SUCCESS ? ""
                                : "cannot open the checkpoint " + path.string() + " (" +
                                      mpi_error_text(rc) + ")");
  const OpenFile open{comm, file, "cannot write the checkpoint " + path.string()};
  open.check(
      MPI_File_set_size(file, static_cast<MPI_Offset>(end)));  // a longer earlier file is cut
  const std::vector<std::size_t> order = ascending(owned);
  std::vector<double> packed;
  for (std::size_t e = 0; e < arrays.size(); ++e) {
    const Fields& a = *arrays[e].second;
    const int columns = static_cast<int>(a.cols());
    if (columns == 0) continue;
    const RowView view(owned, order, columns);
    packed.resize(static_cast<std::size_t>(a.size()));
    for (std::size_t k = 0; k < order.size(); ++k)
      std::copy_n(a.row(static_cast<Index>(order[k])).data(), columns,
                  packed.begin() + static_cast<std::ptrdiff_t>(k * columns));
    open.check(MPI_File_set_view(file, static_cast<MPI_Offset>(entries[e].offset), MPI_DOUBLE,
                                 view.file_type, "native", MPI_INFO_NULL));
    open.check(MPI_File_write_all(file, packed.data(), static_cast<int>(packed.size()), MPI_DOUBLE,
                                  MPI_STATUS_IGNORE));
  }
  open.check(MPI_File_sync(file));
  open.close();
  return entries;
}

Fields read_node_array(MPI_Comm comm, const std::filesystem::path& path,
                       const NodeArrayEntry& entry, std::span<const Index> owned,
                       Index global_rows) {
  Fields out(static_cast<Index>(owned.size()), entry.columns);
  agree(comm, count_error(owned, global_rows, entry.columns));
  MPI_File file;
  const int rc = MPI_File_open(comm, path.c_str(), MPI_MODE_RDONLY, MPI_INFO_NULL, &file);
  agree(comm,
        rc == MPI_SUCCESS ? ""
                          : "invalid parameter --restart: cannot open " + path.string() + " (" +
                                mpi_error_text(rc) + ")",
        true);
  const OpenFile open{comm, file, "invalid parameter --restart: cannot read " + path.string(),
                      true};
  MPI_Offset size = 0;
  open.check(MPI_File_get_size(file, &size));
  const std::int64_t need = entry.offset + static_cast<std::int64_t>(global_rows) * entry.columns *
                                               static_cast<std::int64_t>(sizeof(double));
  if (entry.offset < 0 || size < need)
    open.fail("invalid parameter --restart: " + path.string() + " holds " + std::to_string(size) +
              " bytes, the array " + entry.name + " needs " + std::to_string(need));
  if (entry.columns > 0) {
    const std::vector<std::size_t> order = ascending(owned);
    const RowView view(owned, order, entry.columns);
    std::vector<double> packed(static_cast<std::size_t>(out.size()));
    MPI_Status status;
    open.check(MPI_File_set_view(file, static_cast<MPI_Offset>(entry.offset), MPI_DOUBLE,
                                 view.file_type, "native", MPI_INFO_NULL));
    open.check(MPI_File_read_all(file, packed.data(), static_cast<int>(packed.size()), MPI_DOUBLE,
                                 &status));
    int got = 0;
    MPI_Get_count(&status, MPI_DOUBLE, &got);
    open.check(MPI_SUCCESS, got == static_cast<int>(packed.size())
                                ? ""
                                : "invalid parameter --restart: " + path.string() +
                                      " ends inside the array " + entry.name);
    for (std::size_t k = 0; k < order.size(); ++k)
      std::copy_n(packed.begin() + static_cast<std::ptrdiff_t>(k * entry.columns), entry.columns,
                  out.row(static_cast<Index>(order[k])).data());
  }
  open.close();
  return out;
}

}  // namespace meshfree
