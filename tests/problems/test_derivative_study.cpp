// End to end: the derivative study (paper Figure 1) at small sizes, through the same function
// the CLI runs: files of the output contract, errors against the exact derivative, orders.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "problems/cases/derivative_study.hpp"
#include "problems/common/error_norms.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

TEST_CASE("derivative study writes the output contract and converges",
          "[problems][derivative-study][quick]") {
  DerivativeStudyParams p;
  p.n = {11, 21, 41};
  p.out = fs::path(MESHFREE_TEST_SCRATCH) / "derivative_study";
  fs::remove_all(p.out);
  const DerivativeStudyResult r = run_derivative_study(p);
  REQUIRE(r.rows.size() == 6 * 3 * 2);
  for (const char* f :
       {"errors.csv", "summary.json", "derivative-study.pvd", "derivative-study_0002.vtu"})
    CHECK(fs::exists(p.out / f));

  std::ifstream js(p.out / "summary.json");
  const auto s = nlohmann::json::parse(js);
  CHECK(s["case"] == "derivative-study");
  CHECK(s["parameters"]["methods"]["gsph-W4"]["kappa"] == 1.08);  // W4's 2D default
  CHECK(s["parameters"]["methods"]["rbf-3dx"]["q"] == 1.03);
  for (const char* t : {"setup", "operator_build", "solve", "total"}) CHECK(s["timings"][t] >= 0.0);

  auto errors = [&](const std::string& method, const std::string& op) {
    std::vector<double> h, e;
    for (const auto& row : r.rows)
      if (row.method == method && row.op == op) {
        h.push_back(row.h);
        e.push_back(row.max_all);
      }
    return std::pair{h, e};
  };
  for (const char* m : {"gsph-W3", "gsph-W4", "gsph-W5"}) {
    const auto [h, e] = errors(m, "dx");
    INFO(m);
    CHECK(observed_order(h, e) > 1.8);  // exact for quadratics: second-order gradient
    CHECK(e.back() < 1.5e-3);
  }
  const auto [h, e] = errors("rbf-fd", "dx");
  CHECK(observed_order(h, e) > 2.6);
  // The paper's Figure 1 ranking at these sizes: rbf-fd < GSPH < MQ-RBF (saturated) at n = 41.
  CHECK(errors("rbf-fd", "dx").second.back() < errors("gsph-W4", "dx").second.back());
  CHECK(errors("gsph-W4", "dx").second.back() < errors("rbf-3dx", "dx").second.back());
  // The csv has a header and one line per row.
  std::ifstream csv(p.out / "errors.csv");
  std::string line;
  int lines = 0;
  bool header = false;
  while (std::getline(csv, line)) {
    if (line.rfind("method,n,h,operator", 0) == 0) header = true;
    if (!line.empty() && line[0] != '#') ++lines;
  }
  CHECK(header);
  CHECK(lines == 1 + 36);
}
