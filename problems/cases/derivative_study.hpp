// Derivative accuracy study (paper Figure 1, SPEC §6.1): u = sin(x) cos(y^2) on [0,1]^2 with
// uniform n x n nodes; the error of du/dx (and of the Laplacian) for each method against the
// exact derivatives, max and RMS over all and over interior nodes, and the observed order.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/weights/engine_registry.hpp"
#include "output/json_summary.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/common/run_output.hpp"

namespace meshfree {

struct DerivativeStudyParams : RunOutput {
  std::vector<int> n = {11, 21, 41, 81};
  std::vector<std::string> methods = {"gsph-W3", "gsph-W4", "gsph-W5",
                                      "rbf-2dx", "rbf-3dx", "rbf-fd"};
  MethodParams base;  // parameters not fixed by a method label
  DerivativeStudyParams() : RunOutput("runs/derivative-study") {}
  void validate() const;
};

// The exact field and derivatives of SPEC §6.1.
struct DerivativeStudyField {
  static double u(double x, double y);
  static double dudx(double x, double y);
  static double laplacian(double x, double y);
  // u, du/dx and lap u at every node of a 2D node set.
  struct Samples {
    Eigen::VectorXd u, dudx, laplacian;
  };
  static Samples sample(const NodeSet& nodes);
};

struct DerivativeStudyRow {
  std::string method, op;
  int n = 0;
  double h = 0.0;
  double max_all = 0.0, rms_all = 0.0, max_interior = 0.0, rms_interior = 0.0;
  double build_seconds = 0.0;
  double mean_stencil = 0.0;
};

struct DerivativeStudyResult {
  std::vector<DerivativeStudyRow> rows;
  Json summary;
};

// Runs the study, writes errors.csv, summary.json and the VTK series into params.out.
DerivativeStudyResult run_derivative_study(const DerivativeStudyParams& params);

}  // namespace meshfree
