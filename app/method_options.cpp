#include "app/method_options.hpp"

#include <omp.h>

#include <fstream>
#include <sstream>

#include "core/common/errors.hpp"

namespace meshfree::cli {

void MethodOptions::init_from(const MethodParams& defaults) {
  params = defaults;
  defaults_ = defaults;
  kernel = Kernel(defaults.gsph.kernel).name();
  form = defaults.gsph.form == GsphForm::Joint ? "joint" : "sequential";
  grad_h = defaults.gsph.grad_h == GradHMode::Auto ? "auto"
           : defaults.gsph.grad_h == GradHMode::On ? "on"
                                                   : "off";
  shape = kernel_shape_name(defaults.gsph.shape);
  laplacian = gsph_laplacian_name(defaults.gsph.laplacian);
}

void MethodOptions::add_to(CLI::App& app, bool with_method) {
  with_method_ = with_method;
  if (with_method) {
    app.add_option("--method", params.method, "Derivative estimator: gsph | sph | rbf | rbf-fd")
        ->capture_default_str();
    app.add_option("--kernel", kernel, "GSPH/SPH kernel: W3 | W4 | W5")->capture_default_str();
    app.add_option("--rbf-support", params.mq.support_factor,
                   "MQ-RBF stencil radius in units of dx (paper: 2 or 3)")
        ->capture_default_str();
  }
  app.add_option("--kappa", params.gsph.kappa,
                 "GSPH/SPH smoothing length h = kappa*dx; 0 = stable default (1D: W3 1.1, W4 1.25, "
                 "W5 1.0; 2D: W3 1.1, W4 1.08, W5 0.9; 3D: W3 1.05, W4 1.05, W5 0.95)")
      ->capture_default_str();
  app.add_option("--gsph-form", form,
                 "GSPH system: joint (gradient+Hessian) | sequential (paper eqs 2-3)")
      ->capture_default_str();
  app.add_option("--gsph-order", params.gsph.order,
                 "GSPH gradient's Taylor order at interior nodes: 2 (the paper's, exact on "
                 "quadratics) | 3 (cubic terms "
                 "with third kernel derivatives as test functions: exact on cubics; the Hessian "
                 "and Laplacian stay order 2, see "
                 "--gsph-laplacian quartic)")
      ->capture_default_str();
  app.add_option("--grad-h", grad_h,
                 "GSPH/SPH grad-h term of paper eq 11: auto (on when h varies) | on | off")
      ->capture_default_str();
  app.add_option("--kernel-shape", shape,
                 "GSPH kernel shape: axes (stretched to the node's cell along each axis; isotropic "
                 "on square cells) | isotropic")
      ->capture_default_str();
  app.add_option("--gsph-laplacian", laplacian,
                 "GSPH Laplacian: auto (taylor on tensor grids and in 1D, positive on scattered "
                 "and adapted 2D/3D nodes and for W4 in 2D) | "
                 "taylor (trace of the GSPH Hessian, paper eqs 1-3) | positive (kernel pair sum "
                 "tilted to be exact on "
                 "quadratics with positive weights: stable on any node set) | quartic (the "
                 "positive one, made exact on quartics "
                 "at nodes whose stencil is point-symmetric: order 4 there; with --gsph-order 3 on "
                 "the fronts)")
      ->capture_default_str();
  app.add_option("--rbf-q", params.mq.q, "MQ exponent q in (r^2+c^2)^q")->capture_default_str();
  app.add_option("--rbf-c", params.mq.c_factor, "MQ shape parameter c in units of dx")
      ->capture_default_str();
  app.add_option("--rbf-fd-power", params.rbf_fd.phs_power, "RBF-FD polyharmonic power k (odd)")
      ->capture_default_str();
  app.add_option("--rbf-fd-degree", params.rbf_fd.poly_degree, "RBF-FD polynomial degree m")
      ->capture_default_str();
  app.add_option("--rbf-fd-support", params.rbf_fd.support_factor,
                 "RBF-FD stencil radius in units of dx")
      ->capture_default_str();
  app.add_option("--rbf-fd-min-size", params.rbf_fd.min_size_factor,
                 "RBF-FD minimum stencil size in multiples of the monomial count")
      ->capture_default_str();
  app.add_option(
         "--rbf-fd-max-size", params.rbf_fd.max_size_factor,
         "RBF-FD maximum stencil size in multiples of the monomial count (the nearest are kept)")
      ->capture_default_str();
}

namespace {

// The options of the methods other than p.method, refused when set away from their defaults d.
void refuse_other_methods_options(const MethodParams& p, const MethodParams& d) {
  const std::string& m = p.method;
  const std::string a = " (this run: --method " + m + ")";
  const bool kernel = m == "gsph" || m == "sph", gsph = m == "gsph";
  const std::string k = "applies only with --method gsph or sph" + a;
  refuse_unused(!kernel && p.gsph.kernel != d.gsph.kernel, "--kernel", Kernel(p.gsph.kernel).name(),
                k);
  refuse_unused(!kernel && p.gsph.kappa != d.gsph.kappa, "--kappa", p.gsph.kappa, k);
  refuse_unused(!kernel && p.gsph.grad_h != d.gsph.grad_h, "--grad-h",
                p.gsph.grad_h == GradHMode::On ? "on" : "off", k);
  const std::string g = "applies only with --method gsph" + a;
  refuse_unused(!gsph && p.gsph.form != d.gsph.form, "--gsph-form",
                p.gsph.form == GsphForm::Joint ? "joint" : "sequential", g);
  refuse_unused(!gsph && p.gsph.order != d.gsph.order, "--gsph-order", p.gsph.order, g);
  refuse_unused(!gsph && p.gsph.shape != d.gsph.shape, "--kernel-shape",
                kernel_shape_name(p.gsph.shape), g);
  refuse_unused(!gsph && p.gsph.laplacian != d.gsph.laplacian, "--gsph-laplacian",
                gsph_laplacian_name(p.gsph.laplacian), g);
  const std::string r = "applies only with --method rbf" + a;
  refuse_unused(m != "rbf" && p.mq.q != d.mq.q, "--rbf-q", p.mq.q, r);
  refuse_unused(m != "rbf" && p.mq.c_factor != d.mq.c_factor, "--rbf-c", p.mq.c_factor, r);
  refuse_unused(m != "rbf" && p.mq.support_factor != d.mq.support_factor, "--rbf-support",
                p.mq.support_factor, r);
  const std::string f = "applies only with --method rbf-fd" + a;
  const bool fd = m == "rbf-fd";
  refuse_unused(!fd && p.rbf_fd.phs_power != d.rbf_fd.phs_power, "--rbf-fd-power",
                p.rbf_fd.phs_power, f);
  refuse_unused(!fd && p.rbf_fd.poly_degree != d.rbf_fd.poly_degree, "--rbf-fd-degree",
                p.rbf_fd.poly_degree, f);
  refuse_unused(!fd && p.rbf_fd.support_factor != d.rbf_fd.support_factor, "--rbf-fd-support",
                p.rbf_fd.support_factor, f);
  refuse_unused(!fd && p.rbf_fd.min_size_factor != d.rbf_fd.min_size_factor, "--rbf-fd-min-size",
                p.rbf_fd.min_size_factor, f);
  refuse_unused(!fd && p.rbf_fd.max_size_factor != d.rbf_fd.max_size_factor, "--rbf-fd-max-size",
                p.rbf_fd.max_size_factor, f);
}

}  // namespace

MethodParams MethodOptions::resolve() const {
  MethodParams p = params;
  p.gsph.kernel = Kernel::from_name(kernel).type();
  if (form == "joint")
    p.gsph.form = GsphForm::Joint;
  else if (form == "sequential")
    p.gsph.form = GsphForm::Sequential;
  else
    throw InputError("invalid parameter --gsph-form = " + form + ": must be joint or sequential");
  if (grad_h == "auto")
    p.gsph.grad_h = GradHMode::Auto;
  else if (grad_h == "on")
    p.gsph.grad_h = GradHMode::On;
  else if (grad_h == "off")
    p.gsph.grad_h = GradHMode::Off;
  else
    throw InputError("invalid parameter --grad-h = " + grad_h + ": must be auto, on or off");
  p.gsph.shape = kernel_shape_from_name(shape);
  p.gsph.laplacian = gsph_laplacian_from_name(laplacian);
  p.validate();
  if (with_method_) refuse_other_methods_options(p, defaults_);
  return p;
}

void add_common_options(CLI::App& app, std::filesystem::path& out, CommonOptions& common) {
  app.add_option("--out", out, "Output directory (created if needed)")->capture_default_str();
  app.add_option("--threads", common.threads,
                 "OpenMP threads; 0 = OpenMP default (OMP_NUM_THREADS or all cores)")
      ->capture_default_str();
  app.add_option("--vtk-cells", common.vtk_cells,
                 "VTK cells: delaunay (the nodes' Delaunay triangulation, for ParaView's filters) "
                 "| vertex (points only)")
      ->capture_default_str();
}

void add_config_option(CLI::App& app) {
  // CLI11 reads config files on the main app only; a [<case>] section sets that case's options.
  // fallthrough lets --config follow the case's name on the command line.
  app.set_config("--config", "",
                 "Read options from a TOML file: a [<case>] section with key = value per option "
                 "(e.g. the run.toml a "
                 "run writes beside summary.json); the command line wins over the file");
  app.allow_config_extras(CLI::config_extras_mode::error);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    sub->footer(
        "Also: --config FILE reads these options from a TOML file (a [" + sub->get_name() +
        "] section, e.g. the run.toml a run writes); PETSc options follow with one dash "
        "(-snes_monitor). "
        "Exit codes: 0 ok, 2 bad input, 3 the run failed, 130/143 interrupted by SIGINT/SIGTERM, "
        "1 MPI could not start (Open MPI's message says why).");
    sub->fallthrough();
    sub->allow_config_extras(CLI::config_extras_mode::error);
  }
}

std::string effective_config(const CLI::App& sub) {
  // Without --restart: the file repeats the whole run (which a restart reproduces).
  std::istringstream options(sub.config_to_str(true, false));
  std::string text, line;
  while (std::getline(options, line))
    if (line.rfind("restart=", 0) != 0) text += line + "\n";
  return "# meshfree " + sub.get_name() +
         ": the effective options of this run; repeat it with\n#   meshfree " + sub.get_name() +
         " --config run.toml\n[" + sub.get_name() + "]\n" + text;
}

void require_config_sections(const CLI::App& app) {
  const CLI::Option* config = app.get_config_ptr();
  if (config == nullptr || config->count() == 0) return;
  std::string run;
  for (const CLI::App* sub : app.get_subcommands()) run = sub->get_name();
  const std::string file = config->as<std::string>();
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t a = line.find_first_not_of(" \t");
    if (a == std::string::npos || line[a] != '[') continue;
    const std::size_t b = line.find(']', a);
    const std::string section =
        line.substr(a + 1, b == std::string::npos ? std::string::npos : b - a - 1);
    if (section != run)
      throw InputError("invalid parameter --config = " + file + ": its section [" + section +
                       "] holds options of another case; this run is " + run + " (use a [" + run +
                       "] section)");
  }
}

void add_checkpoint_options(CLI::App& app, CheckpointParams& p) {
  app.add_option("--checkpoint-interval", p.interval,
                 "Write <out>/checkpoint.cbor every this much of the case's time (0 = only when "
                 "interrupted)")
      ->capture_default_str();
  app.add_option("--restart", p.restart,
                 "Continue from DIR/checkpoint.cbor (same parameters; frames of DIR's series up to "
                 "it are kept when "
                 "--out is DIR)");
}

void apply_threads(int threads) {
  require_param(threads >= 0 && threads <= 1024, "--threads", threads, "an integer in [0, 1024]");
  if (threads > 0) omp_set_num_threads(threads);
}

}  // namespace meshfree::cli
