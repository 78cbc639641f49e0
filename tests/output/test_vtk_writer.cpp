// The VTK series writer, read back with VTK's own XML reader: point count, coordinates, array
// names and values; the .pvd lists every frame with its time; no temporary files remain.
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/node_generators.hpp"
#include "output/csv_writer.hpp"
#include "output/vtk_series_writer.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

TEST_CASE("VTK series round-trips through VTK's reader", "[output][vtk]") {
  const fs::path dir = fs::path(MESHFREE_TEST_SCRATCH) / "vtk_roundtrip";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const NodeSet nodes = uniform_grid(3, 4);
  VtkSeriesWriter writer(dir, "demo");
  const double times[] = {0.0, 0.25, 1.5};
  for (double t : times) {
    PointFields f;
    Eigen::VectorXd u(nodes.size());
    Eigen::MatrixXd v(3, nodes.size());
    for (Index i = 0; i < nodes.size(); ++i) {
      u[i] = t + nodes.coord(i, 0);
      v.col(i) << nodes.coord(i, 0), t, -nodes.coord(i, 2);
    }
    f.scalars = {{"u", u}, {"u_exact", 2 * u}};
    f.vectors = {{"velocity", v}};
    writer.write(t, nodes, f);
  }
  REQUIRE(writer.frames() == 3);

  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((dir / "demo_0002.vtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  REQUIRE(grid->GetNumberOfPoints() == nodes.size());
  REQUIRE(grid->GetNumberOfCells() == nodes.size());
  auto* pd = grid->GetPointData();
  REQUIRE(pd->GetArray("u") != nullptr);
  REQUIRE(pd->GetArray("u_exact") != nullptr);
  REQUIRE(pd->GetArray("velocity") != nullptr);
  REQUIRE(pd->GetArray("dx") != nullptr);
  CHECK(pd->GetArray("velocity")->GetNumberOfComponents() == 3);
  for (Index i = 0; i < nodes.size(); i += 7) {
    double p[3];
    grid->GetPoint(i, p);
    CHECK(p[0] == nodes.coord(i, 0));
    CHECK(p[2] == nodes.coord(i, 2));
    CHECK(pd->GetArray("u")->GetTuple1(i) == Approx(1.5 + nodes.coord(i, 0)));
    CHECK(pd->GetArray("velocity")->GetComponent(i, 1) == 1.5);
    CHECK(pd->GetArray("velocity")->GetComponent(i, 2) == -nodes.coord(i, 2));
  }

  std::ifstream pvd(dir / "demo.pvd");
  std::stringstream text;
  text << pvd.rdbuf();
  const std::string s = text.str();
  const std::regex entry("timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  std::vector<std::pair<double, std::string>> found;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), entry); it != std::sregex_iterator(); ++it)
    found.emplace_back(std::stod((*it)[1]), (*it)[2]);
  REQUIRE(found.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(found[k].first == times[k]);
    CHECK(fs::exists(dir / found[k].second));
  }
  for (const auto& e : fs::directory_iterator(dir))
    CHECK(e.path().filename().string().rfind(".tmp-", 0) != 0);
}

TEST_CASE("CSV tables have a header and refuse ragged rows", "[output][csv]") {
  CsvTable t({"a", "b"}, {"source: test"});
  t.add_row({1.5, std::string("x")});
  t.add_row({static_cast<long long>(3), 1e-20});
  CHECK(t.str() == "# source: test\na,b\n1.5,x\n3,1e-20\n");
  CHECK_THROWS(t.add_row({1.0}));
}
