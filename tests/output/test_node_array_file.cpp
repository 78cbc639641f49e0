// Checkpoint node files (output/node_array_file): rows written in one order come back
// exactly in another (a restart on another process count owns other rows in another order),
// at the node-set positions the file layout promises; a rewrite cuts the file to its new size;
// a short file or a wrong row count is refused; and a checkpoint alternates its two node files,
// so the one its CBOR names is never the one being written. The runs on several processes are
// the restarts of tests/cli/expect_distributed*.sh.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>

#include "core/common/errors.hpp"
#include "core/parallel/distributed_block.hpp"
#include "output/checkpoint.hpp"
#include "output/node_array_file.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

namespace {

// Row i of a node set's field: values that say which node and column they are.
Fields field_of(std::span<const Index> rows, int columns) {
  Fields f(static_cast<Index>(rows.size()), columns);
  for (Index r = 0; r < f.rows(); ++r)
    for (int c = 0; c < columns; ++c) f(r, c) = 1000.0 * rows[r] + c + 0.25;
  return f;
}

std::vector<Index> shuffled(Index n, unsigned seed) {
  std::vector<Index> v(static_cast<std::size_t>(n));
  std::iota(v.begin(), v.end(), Index{0});
  std::shuffle(v.begin(), v.end(), std::mt19937(seed));
  return v;
}

}  // namespace

TEST_CASE("node arrays come back exactly in any row order", "[output][checkpoint][quick]") {
  const fs::path dir = fs::path(MESHFREE_TEST_SCRATCH) / "node_arrays";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Index n = 1237;
  const std::vector<Index> written = shuffled(n, 1), read = shuffled(n, 2);
  const Fields a = field_of(written, 3), b = field_of(written, 1), none(n, 0);
  const std::vector<NodeArrayEntry> entries = write_node_arrays(
      MPI_COMM_SELF, dir / "f", written, n, {{"a", &a}, {"none", &none}, {"b", &b}});
  REQUIRE(entries.size() == 3);
  CHECK(entries[1].offset == 3 * n * 8);
  CHECK(entries[2].offset == 3 * n * 8);
  CHECK(fs::file_size(dir / "f") == static_cast<std::uintmax_t>(4 * n * 8));

  // The file is in node-set order: node i's values at row i.
  std::ifstream in(dir / "f", std::ios::binary);
  std::vector<double> raw(static_cast<std::size_t>(4 * n));
  in.read(reinterpret_cast<char*>(raw.data()),
          static_cast<std::streamsize>(raw.size() * sizeof(double)));
  bool in_order = true;
  for (Index i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) in_order = in_order && raw[3 * i + c] == 1000.0 * i + c + 0.25;
    in_order = in_order && raw[3 * n + i] == 1000.0 * i + 0.25;
  }
  CHECK(in_order);

  // Read back by another owner's rows (a part of them, in another order).
  const std::vector<Index> part(read.begin(), read.begin() + 500);
  CHECK(read_node_array(MPI_COMM_SELF, dir / "f", entries[0], part, n) == field_of(part, 3));
  CHECK(read_node_array(MPI_COMM_SELF, dir / "f", entries[2], part, n) == field_of(part, 1));
  CHECK(read_node_array(MPI_COMM_SELF, dir / "f", entries[1], part, n).cols() == 0);

  // A rewrite with less data cuts the file; an array past its end is refused.
  const std::vector<NodeArrayEntry> one =
      write_node_arrays(MPI_COMM_SELF, dir / "f", written, n, {{"b", &b}});
  CHECK(fs::file_size(dir / "f") == static_cast<std::uintmax_t>(n * 8));
  CHECK_THROWS_AS(read_node_array(MPI_COMM_SELF, dir / "f", entries[0], part, n), InputError);
  CHECK_THROWS_WITH(read_node_array(MPI_COMM_SELF, dir / "f", entries[0], part, n),
                    Catch::Contains("--restart") && Catch::Contains("needs"));
  CHECK(read_node_array(MPI_COMM_SELF, dir / "f", one[0], part, n) == field_of(part, 1));

  // Wrong shapes and missing files.
  const Fields short_rows = a.topRows(10);
  CHECK_THROWS_AS(write_node_arrays(MPI_COMM_SELF, dir / "g", written, n, {{"a", &short_rows}}),
                  RunError);
  const std::vector<Index> outside{0, n};
  CHECK_THROWS_WITH(read_node_array(MPI_COMM_SELF, dir / "f", one[0], outside, n),
                    Catch::Contains("outside"));
  CHECK_THROWS_AS(read_node_array(MPI_COMM_SELF, dir / "missing", one[0], part, n), InputError);
  CHECK_THROWS_AS(
      write_node_arrays(MPI_COMM_SELF, dir / "no" / "such" / "dir", written, n, {{"b", &b}}),
      RunError);
}

TEST_CASE("a checkpoint's fields go to the node file its predecessor does not name",
          "[output][checkpoint][quick]") {
  const fs::path dir = fs::path(MESHFREE_TEST_SCRATCH) / "node_checkpoint";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const ProcessGroup group(MPI_COMM_SELF);
  DistributedBlock block;
  block.global_count = 400;
  block.owned = shuffled(400, 3);
  const std::string file[2] = {"checkpoint.nodes.0", "checkpoint.nodes.1"};
  for (int k = 0; k < 3; ++k) {
    Checkpoint cp("demo", 0.5 * k, k, Json{{"n", 400}});
    cp.node_fields["T"] = field_of(block.owned, 2) * (k + 1.0);
    write_checkpoint(group, block, dir, cp);
    CHECK(fs::exists(dir / file[k % 2]));
    CHECK_FALSE(fs::exists(dir / file[1 - k % 2]));  // the older one, named by no checkpoint now
    const Checkpoint back = read_checkpoint(dir, "demo");
    CHECK(back.node_file == dir / file[k % 2]);
    CHECK(back.step == k);
    DistributedBlock other = block;
    other.owned = shuffled(400, 4);
    CHECK(read_node_field(group, other, back, "T") == field_of(other.owned, 2) * (k + 1.0));
    CHECK_THROWS_WITH(read_node_field(group, other, back, "p"), Catch::Contains("no field p"));
    other.global_count = 401;
    CHECK_THROWS_AS(read_node_field(group, other, back, "T"), InputError);
  }
}
