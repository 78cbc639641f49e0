// The VTK series writer, read back with VTK's own XML reader: point count, coordinates, array
// names and values; the .pvd lists every frame with its time; no temporary files remain.
#include <vtkCharArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProbeFilter.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <Eigen/Geometry>
#include <array>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "core/nodes/node_generators.hpp"
#include "output/csv_writer.hpp"
#include "output/vtk_series_writer.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

namespace {

// Total length, area or volume of the cells (all of the given type; each must be positive).
double cell_measure(vtkUnstructuredGrid* grid, int type) {
  double total = 0.0;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
    REQUIRE(grid->GetCellType(c) == type);
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    grid->GetCellPoints(c, n, ids);
    double p[4][3];
    for (vtkIdType k = 0; k < n; ++k) grid->GetPoint(ids[k], p[k]);
    const Eigen::Vector3d a(p[0]), b(p[1]);
    double m = 0.0;
    if (type == VTK_LINE) m = (b - a).norm();
    if (type == VTK_TRIANGLE) m = 0.5 * (b - a).cross(Eigen::Vector3d(p[2]) - a).norm();
    if (type == VTK_TETRA)
      m = std::abs((b - a).dot((Eigen::Vector3d(p[2]) - a).cross(Eigen::Vector3d(p[3]) - a))) / 6.0;
    CHECK(m > 1e-12);
    total += m;
  }
  return total;
}

double written_measure(const NodeSet& nodes, const std::string& name, int type, Index* cells) {
  const fs::path dir = fs::path(MESHFREE_TEST_SCRATCH) / ("vtk_cells_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  VtkSeriesWriter writer(dir, name);
  PointFields f;
  f.scalars = {{"x", nodes.positions().row(0).transpose()}};
  writer.write(0.0, nodes, f);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((dir / (name + "_0000.vtu")).c_str());
  reader->Update();
  *cells = reader->GetOutput()->GetNumberOfCells();
  return cell_measure(reader->GetOutput(), type);
}

}  // namespace

TEST_CASE("VTK frames carry cells that tile the domain", "[output][vtk][quick]") {
  Index cells = 0;
  CHECK(written_measure(uniform_grid(1, 11), "line", VTK_LINE, &cells) ==
        Approx(1.0).epsilon(1e-12));
  CHECK(cells == 10);
  CHECK(written_measure(uniform_grid(2, 9), "square", VTK_TRIANGLE, &cells) ==
        Approx(1.0).epsilon(1e-12));
  CHECK(cells == 2 * 8 * 8);
  CHECK(written_measure(uniform_grid(3, 5), "cube", VTK_TETRA, &cells) ==
        Approx(1.0).epsilon(1e-12));
}

TEST_CASE("VTK series round-trips through VTK's reader", "[output][vtk][quick]") {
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
  // Delaunay tetrahedra that tile the unit cube: positive volumes summing to 1.
  REQUIRE(grid->GetNumberOfCells() > 0);
  CHECK(cell_measure(grid, VTK_TETRA) == Approx(1.0).epsilon(1e-12));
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
  for (auto it = std::sregex_iterator(s.begin(), s.end(), entry); it != std::sregex_iterator();
       ++it)
    found.emplace_back(std::stod((*it)[1]), (*it)[2]);
  REQUIRE(found.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(found[k].first == times[k]);
    CHECK(fs::exists(dir / found[k].second));
  }
  for (const auto& e : fs::directory_iterator(dir))
    CHECK(e.path().filename().string().rfind(".tmp-", 0) != 0);
}

namespace {

// A node set of the unit box in dim dimensions: the 2^dim corners and npoints random points.
NodeSet random_box_nodes(int dim, int npoints, unsigned seed) {
  NodeSet nodes(dim);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd x(dim);
  for (int c = 0; c < (1 << dim); ++c) {
    for (int a = 0; a < dim; ++a) x[a] = (c >> a) & 1;
    nodes.add(x, 0.1, 0.01);
  }
  for (int k = 0; k < npoints; ++k) {
    for (int a = 0; a < dim; ++a) x[a] = u(rng);
    nodes.add(x, 0.1, 0.01);
  }
  return nodes;
}

// Writes f = 1 + 2x - 3y (+ 0.5z) on random nodes, probes the file with vtkProbeFilter at random
// points of the box and returns the largest deviation from f (linear interpolation on the
// Delaunay cells reproduces a linear field exactly).
double probe_linear_field(int dim, unsigned seed) {
  const fs::path dir = fs::path(MESHFREE_TEST_SCRATCH) / ("vtk_probe_" + std::to_string(dim));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const NodeSet nodes = random_box_nodes(dim, dim == 2 ? 300 : 400, seed);
  auto linear = [dim](const double* p) {
    return 1.0 + 2.0 * p[0] - 3.0 * p[1] + (dim == 3 ? 0.5 * p[2] : 0.0);
  };
  Eigen::VectorXd f(nodes.size());
  for (Index i = 0; i < nodes.size(); ++i) f[i] = linear(nodes.point_data(i));
  VtkSeriesWriter writer(dir, "probe");
  PointFields fields;
  fields.scalars = {{"f", f}};
  writer.write(0.0, nodes, fields);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((dir / "probe_0000.vtu").c_str());
  reader->Update();

  vtkNew<vtkPoints> samples;
  samples->SetDataTypeToDouble();  // float points would round the sample positions to 1e-7
  std::mt19937 rng(seed + 1);
  std::uniform_real_distribution<double> u(0.02, 0.98);
  std::vector<std::array<double, 3>> at(200);
  for (auto& p : at) {
    p = {u(rng), u(rng), dim == 3 ? u(rng) : 0.0};
    samples->InsertNextPoint(p.data());
  }
  vtkNew<vtkPolyData> probe_points;
  probe_points->SetPoints(samples);
  vtkNew<vtkProbeFilter> probe;
  probe->SetInputData(probe_points);
  probe->SetSourceConnection(reader->GetOutputPort());
  probe->Update();
  vtkDataSet* out = probe->GetOutput();
  auto* valid = vtkArrayDownCast<vtkCharArray>(
      out->GetPointData()->GetArray(probe->GetValidPointMaskArrayName()));
  vtkDataArray* probed = out->GetPointData()->GetArray("f");
  REQUIRE(probed != nullptr);
  double worst = 0.0;
  for (std::size_t k = 0; k < at.size(); ++k) {
    if (valid)
      REQUIRE(valid->GetValue(static_cast<vtkIdType>(k)) == 1);  // every point inside a cell
    worst = std::max(worst,
                     std::abs(probed->GetTuple1(static_cast<vtkIdType>(k)) - linear(at[k].data())));
  }
  return worst;
}

}  // namespace

TEST_CASE("VTK's probe filter interpolates a linear field exactly on the written cells",
          "[output][vtk][quick]") {
  for (unsigned seed : {1u, 2u}) {
    CHECK(probe_linear_field(2, seed) < 1e-12);
    CHECK(probe_linear_field(3, seed) < 1e-12);
  }
}

TEST_CASE("VTK frames carry their time, integer fields and the boundary codes",
          "[output][vtk][quick]") {
  const fs::path dir = fs::path(MESHFREE_TEST_SCRATCH) / "vtk_field_data";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const NodeSet nodes = uniform_grid(2, 5);
  PointFields f;
  Eigen::VectorXi level(nodes.size());
  for (Index i = 0; i < nodes.size(); ++i) level[i] = i % 3;
  f.integers = {{"level", level}};
  for (VtkCells mode : {VtkCells::Delaunay, VtkCells::Vertex}) {
    VtkSeriesWriter writer(dir, "fd", mode);
    writer.write(0.75, nodes, f);
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName((dir / "fd_0000.vtu").c_str());
    reader->Update();
    vtkUnstructuredGrid* grid = reader->GetOutput();
    vtkDataArray* time = grid->GetFieldData()->GetArray("TimeValue");
    REQUIRE(time != nullptr);
    CHECK(time->GetTuple1(0) == 0.75);
    auto* codes =
        vtkStringArray::SafeDownCast(grid->GetFieldData()->GetAbstractArray("boundary_kind_codes"));
    REQUIRE(codes != nullptr);
    REQUIRE(codes->GetNumberOfValues() == 3);
    CHECK(codes->GetValue(1) == "1 Dirichlet");
    auto* lv = vtkIntArray::SafeDownCast(grid->GetPointData()->GetArray("level"));
    REQUIRE(lv != nullptr);
    CHECK(lv->GetValue(7) == 1);
    if (mode == VtkCells::Vertex) {
      CHECK(grid->GetNumberOfCells() == nodes.size());
      CHECK(grid->GetCellType(0) == VTK_VERTEX);
    } else {
      CHECK(grid->GetCellType(0) == VTK_TRIANGLE);
    }
  }
}

TEST_CASE("CSV tables have a header and refuse ragged rows", "[output][csv][quick]") {
  CsvTable t({"a", "b"}, {"source: test"});
  t.add_row({1.5, std::string("x")});
  t.add_row({static_cast<long long>(3), 1e-20});
  CHECK(t.str() == "# source: test\na,b\n1.5,x\n3,1e-20\n");
  CHECK_THROWS(t.add_row({1.0}));
}
