// The reference-table reader on inputs the fuzzer (validation/fuzz_inputs.py) found: a comment
// line of '#' alone threw std::out_of_range (a failed run instead of a table or bad input).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "core/common/errors.hpp"
#include "problems/common/reference_table.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

TEST_CASE("a reference table's bare comment lines are comments", "[problems][quick]") {
  const fs::path p = fs::path(MESHFREE_TEST_SCRATCH) / "reference_bare_comment.csv";
  fs::create_directories(p.parent_path());
  std::ofstream(p) << "#\n# \n# Ghia et al. 1982\ny,u,x,v\n1.0,1.0,1.0,0.0\n0.5,-0.2,0.5,0.1\n";
  const CenterlineTable t = read_centerline_table(p);
  CHECK(t.source == "Ghia et al. 1982");
  REQUIRE(t.u.size() == 2);
  CHECK(t.u[1] == -0.2);
  std::ofstream(p) << "#\ny,u,x,v\n";
  CHECK_THROWS_AS(read_centerline_table(p), InputError);  // no rows: the user's table at fault
}
