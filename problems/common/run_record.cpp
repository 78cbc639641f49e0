#include "problems/common/run_record.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <cstdio>
#include <sstream>

#include "core/common/interrupt.hpp"
#include "core/time/imex_integrator.hpp"
#include "core/weights/kernels.hpp"
#include "output/atomic_file.hpp"

namespace meshfree {

RunRecord::RunRecord(std::string case_name, std::filesystem::path out, bool writes)
    : out_(std::move(out)), writes_(writes), start_(clock::now()), last_(start_) {
  summary_["case"] = case_name;
  summary_["status"] = "running";
  summary_["threads"] = omp_get_max_threads();
  summary_["parameters"] = Json::object();
  summary_["metrics"] = Json::object();
  summary_["timings"] = {{"setup", 0.0}, {"operator_build", 0.0}, {"solve", 0.0}, {"total", 0.0}};
}

void RunRecord::lap(const std::string& name) {
  const auto now = clock::now();
  const double dt = std::chrono::duration<double>(now - last_).count();
  last_ = now;
  double prev = summary_["timings"].contains(name) ? summary_["timings"][name].get<double>() : 0.0;
  summary_["timings"][name] = prev + dt;
}

void RunRecord::write() {
  summary_["timings"]["total"] = std::chrono::duration<double>(clock::now() - start_).count();
  if (const double peak = peak_memory_mb(); peak > 0.0) summary_["peak_memory_mb"] = peak;
  if (writes_) write_json(out_ / "summary.json", summary_);
}

double peak_memory_mb() {
  struct rusage usage {};
  return getrusage(RUSAGE_SELF, &usage) == 0 ? static_cast<double>(usage.ru_maxrss) / 1024.0 : 0.0;
}

Json processes_json(const ProcessGroup& group, const DistributedBlock& block) {
  Json p = {{"count", group.size},
            {"owned_nodes", block.owned_counts},
            {"halo_nodes", block.ghost_counts},
            {"partitioner", block.partitioner}};
  if (group.size > 1) p["peak_memory_mb"] = process_peaks_mb(group);
  return p;
}

std::vector<double> process_peaks_mb(const ProcessGroup& group) {
  std::vector<double> peaks(static_cast<std::size_t>(group.size), 0.0);
  peaks[static_cast<std::size_t>(group.rank)] = peak_memory_mb();
  group.sum_in_place(peaks);
  return peaks;
}

void RunRecord::fail(const RunError& error) {
  summary_["status"] = dynamic_cast<const Interrupted*>(&error) ? "interrupted" : "failed";
  const std::string message = error.what();
  summary_["error"] = message;
  // The failure that stopped the run is the one to report: a summary.json that cannot be written
  // (a full disk) is said beside it, not instead of it.
  try {
    write();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "meshfree: also: %s\n", e.what());
  }
}

void RunRecord::end_with(const std::exception& error) {
  if (summary_["status"] != "running") return;
  if (const auto* run_error = dynamic_cast<const RunError*>(&error))
    fail(*run_error);
  else
    fail(RunError(error.what()));
}

namespace {

// The key = value lines of run.toml's section as strings (quotes dropped).
Json options_json(const std::string& run_config) {
  Json options = Json::object();
  std::istringstream lines(run_config);
  std::string line;
  while (std::getline(lines, line)) {
    const std::size_t eq = line.find('=');
    if (line.empty() || line[0] == '#' || line[0] == '[' || eq == std::string::npos) continue;
    std::string value = line.substr(eq + 1);
    if (value.size() >= 2 && value.front() == '"' && value.back() == '"')
      value = value.substr(1, value.size() - 2);
    options[line.substr(0, eq)] = value;
  }
  return options;
}

}  // namespace

void RunRecord::begin(const std::string& run_config) {
  // The options as given, from the start: a run that fails before it records its parameters
  // still says what it was asked to do.
  summary_["options"] = options_json(run_config);
  write();
  if (writes_ && !run_config.empty()) write_text_atomically(out_ / "run.toml", run_config);
}

void RunRecord::finish() {
  summary_["status"] = "ok";
  write();
}

Json method_json(const MethodParams& p, const WeightEngine& engine) {
  Json j;
  j["engine"] = engine.name();
  j["method"] = p.method;
  if (p.method == "gsph" || p.method == "sph") {
    j["kernel"] = Kernel(p.gsph.kernel).name();
    j["kappa"] = engine.radius_parameter_value();
    j["support_radius_dx"] = Kernel(p.gsph.kernel).support() * engine.radius_parameter_value();
    j["gsph_form"] = p.gsph.form == GsphForm::Joint ? "joint" : "sequential";
    j["grad_h"] = p.gsph.grad_h == GradHMode::Auto ? "auto"
                  : p.gsph.grad_h == GradHMode::On ? "on"
                                                   : "off";
    if (p.method == "gsph") {
      j["gsph_order"] = p.gsph.order;
      j["kernel_shape"] = kernel_shape_name(p.gsph.shape);
      j["gsph_laplacian"] = gsph_laplacian_name(p.gsph.laplacian);
    }
  } else if (p.method == "rbf") {
    j["q"] = p.mq.q;
    j["c_dx"] = p.mq.c_factor;
    j["support_radius_dx"] = p.mq.support_factor;
    j["polynomial"] = "constant";
  } else if (p.method == "rbf-fd") {
    j["phs_power"] = p.rbf_fd.phs_power;
    j["poly_degree"] = p.rbf_fd.poly_degree;
    j["support_radius_dx"] = p.rbf_fd.support_factor;
    j["min_stencil_factor"] = p.rbf_fd.min_size_factor;
    j["max_stencil_factor"] = p.rbf_fd.max_size_factor;
  }
  return j;
}

Json time_json(const TimeLoopParams& p, double dt) {
  return {{"scheme", time_scheme_name(p.scheme)},
          {"dt", dt},
          {"dt_given", p.dt > 0.0},
          {"safety", p.safety},
          {"bound", p.bound},
          {"output_times", p.output_times}};
}

void print_restart(const std::string& case_name, const CheckpointParams& p, const Checkpoint& cp,
                   long nodes) {
  std::printf("%s: restarted from %s at t = %.6g (step %ld, %ld nodes)\n", case_name.c_str(),
              checkpoint_path(p.restart).c_str(), cp.time, cp.step, nodes);
  std::fflush(stdout);
}

std::optional<double> restart_time(const std::optional<Checkpoint>& restart) {
  if (!restart) return std::nullopt;
  return restart->time;
}

Json checkpoint_json(const CheckpointParams& p, const std::optional<Checkpoint>& restart) {
  Json j = {{"interval", p.interval}, {"file", "checkpoint.cbor"}};
  if (restart)
    j["restarted_from"] = {{"file", checkpoint_path(p.restart).string()},
                           {"time", restart->time},
                           {"step", restart->step}};
  return j;
}

void record_largest_step(Json& time, const TimeLoopParams& p, double largest_step) {
  time["largest_step"] = largest_step;
  if (p.dt > 0.0 && largest_step > 0.0 && largest_step < 0.999 * p.dt)
    std::fprintf(stderr,
                 "meshfree: note: --dt = %g was never taken: the output/adaptation stops are "
                 "closer than that, and "
                 "the longest step was %g (summary.json: parameters.time.largest_step)\n",
                 p.dt, largest_step);
}

Json stepper_json(const TimeStepper& stepper) {
  Json j = {{"rhs_evaluations", stepper.evaluations()}};
  if (const auto* imex = dynamic_cast<const ImexIntegrator*>(&stepper)) {
    j["stage_solver"] = imex->solver_description();
    j["matrices_built"] = imex->factorisations();
    j["linear_solves"] = imex->linear_solves();
    j["linear_iterations"] = imex->linear_iterations();
  }
  return j;
}

void StepperTally::retire(std::unique_ptr<TimeStepper>& stepper) {
  if (!stepper) return;
  rhs_evaluations += stepper->evaluations();
  if (const auto* imex = dynamic_cast<const ImexIntegrator*>(stepper.get()))
    stage_solves += imex->linear_solves();
  stepper.reset();
}

}  // namespace meshfree
