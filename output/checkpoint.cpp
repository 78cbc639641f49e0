#include "output/checkpoint.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>

#include "core/common/errors.hpp"
#include "core/parallel/distributed_block.hpp"
#include "output/atomic_file.hpp"

namespace meshfree {

namespace {

Json matrix_to_json(const Eigen::MatrixXd& m) {
  std::vector<std::uint8_t> bytes(sizeof(double) * static_cast<std::size_t>(m.size()));
  if (!bytes.empty()) std::memcpy(bytes.data(), m.data(), bytes.size());
  return {{"rows", m.rows()}, {"cols", m.cols()}, {"data", Json::binary(std::move(bytes))}};
}

Eigen::MatrixXd matrix_from_json(const Json& j) {
  const Eigen::Index rows = j.at("rows").get<Eigen::Index>(),
                     cols = j.at("cols").get<Eigen::Index>();
  const auto& bytes = j.at("data").get_binary();
  if (rows < 0 || cols < 0 ||
      bytes.size() != sizeof(double) * static_cast<std::size_t>(rows * cols))
    throw InputError("invalid parameter --restart: an array of the checkpoint has the wrong size");
  Eigen::MatrixXd m(rows, cols);
  if (!bytes.empty()) std::memcpy(m.data(), bytes.data(), bytes.size());
  return m;
}

// Keys that say where the run writes or how long it runs, not what it computes.
const std::set<std::string>& ignored_keys() {
  static const std::set<std::string> keys{
      "out",      "output_times", "largest_step", "threads",  "vtk_interval", "checkpoint_interval",
      "max_time", "times",        "vtk",          "write_vtk"};
  return keys;
}

void collect_differences(const Json& a, const Json& b, const std::string& prefix,
                         std::vector<std::string>& out) {
  if (a.is_object() && b.is_object()) {
    std::set<std::string> keys;
    for (auto it = a.begin(); it != a.end(); ++it) keys.insert(it.key());
    for (auto it = b.begin(); it != b.end(); ++it) keys.insert(it.key());
    for (const std::string& k : keys) {
      if (ignored_keys().count(k)) continue;
      const std::string path = prefix.empty() ? k : prefix + "." + k;
      if (!a.contains(k) || !b.contains(k))
        out.push_back(path);
      else
        collect_differences(a[k], b[k], path, out);
    }
  } else if (a.is_number() && b.is_number() && (a.is_number_float() || b.is_number_float())) {
    // Floating values to 12 digits: a step chosen from a power iteration (stable_time_step)
    // differs in its last bits between process counts, whose sums run in another order.
    const double x = a.get<double>(), y = b.get<double>();
    if (!(std::abs(x - y) <= 1e-12 * std::max(std::abs(x), std::abs(y)))) out.push_back(prefix);
  } else if (a != b) {
    out.push_back(prefix);
  }
}

const Json* find_path(const Json& j, const std::string& path) {
  const Json* cur = &j;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string key =
        path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!cur->is_object() || !cur->contains(key)) return nullptr;
    cur = &(*cur)[key];
    if (dot == std::string::npos) return cur;
    start = dot + 1;
  }
}

}  // namespace

std::filesystem::path checkpoint_path(const std::filesystem::path& dir) {
  return dir / "checkpoint.cbor";
}

namespace {

Json checkpoint_json(const Checkpoint& cp) {
  Json j;
  j["format"] = "meshfree checkpoint 1";
  j["case"] = cp.case_name;
  j["time"] = cp.time;
  j["step"] = cp.step;
  j["parameters"] = cp.parameters;
  j["history"] = cp.history;
  Json arrays = Json::object();
  for (const auto& [name, m] : cp.arrays) arrays[name] = matrix_to_json(m);
  j["arrays"] = std::move(arrays);
  return j;
}

void write_cbor(const std::filesystem::path& dir, const Json& j) {
  const std::vector<std::uint8_t> bytes = Json::to_cbor(j);
  write_atomically(checkpoint_path(dir), [&](const std::filesystem::path& tmp) {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out)
      throw RunError("cannot write the checkpoint " + checkpoint_path(dir).string() + " (" +
                     (errno != 0 ? std::strerror(errno) : "write failed") + ")");
  });
}

// The node file the checkpoint in dir names ("" if none, or no readable checkpoint).
std::string named_node_file(const std::filesystem::path& dir) {
  std::ifstream in(checkpoint_path(dir), std::ios::binary);
  if (!in) return {};
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  const Json j = Json::from_cbor(bytes, true, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("node_file") || !j["node_file"].is_string())
    return {};
  return j["node_file"].get<std::string>();
}

}  // namespace

void write_checkpoint(const std::filesystem::path& dir, const Checkpoint& cp) {
  write_cbor(dir, checkpoint_json(cp));
}

void write_checkpoint(const ProcessGroup& group, const DistributedBlock& block,
                      const std::filesystem::path& dir, const Checkpoint& cp) {
  // The node file the present checkpoint does not name.
  int which = 0;
  group.on_root([&] { which = named_node_file(dir) == "checkpoint.nodes.0" ? 1 : 0; });
  MPI_Bcast(&which, 1, MPI_INT, 0, group.comm);
  const std::string name = "checkpoint.nodes." + std::to_string(which);
  const std::string other = "checkpoint.nodes." + std::to_string(1 - which);
  std::vector<std::pair<std::string, const Fields*>> arrays;
  for (const auto& [field, values] : cp.node_fields) arrays.emplace_back(field, &values);
  const std::vector<NodeArrayEntry> entries =
      write_node_arrays(group.comm, dir / name, block.owned, block.global_count, arrays);
  group.on_root([&] {
    Json j = checkpoint_json(cp);
    j["node_file"] = name;
    j["node_rows"] = block.global_count;
    Json fields = Json::object();
    for (const NodeArrayEntry& e : entries)
      fields[e.name] = {{"columns", e.columns}, {"offset", e.offset}};
    j["node_arrays"] = std::move(fields);
    write_cbor(dir, j);
    std::error_code ignored;  // the previous checkpoint's node file, now named by no checkpoint
    std::filesystem::remove(dir / other, ignored);
  });
}

Fields read_node_field(const ProcessGroup& group, const DistributedBlock& block,
                       const Checkpoint& cp, const std::string& name) {
  const auto it = cp.node_entries.find(name);
  if (it == cp.node_entries.end())
    throw InputError("invalid parameter --restart: the checkpoint holds no field " + name +
                     " (it was written by another version of meshfree)");
  if (cp.node_rows != block.global_count)
    throw InputError("invalid parameter --restart: the checkpoint is of " +
                     std::to_string(cp.node_rows) + " nodes, this run has " +
                     std::to_string(block.global_count));
  return read_node_array(group.comm, cp.node_file, it->second, block.owned, block.global_count);
}

Checkpoint read_checkpoint(const std::filesystem::path& dir, const std::string& case_name) {
  const std::filesystem::path path = checkpoint_path(dir);
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError("invalid parameter --restart = " + dir.string() + ": no checkpoint " +
                     path.string() +
                     " (a run writes one with --checkpoint-interval, or when it is interrupted)");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  Json j = Json::from_cbor(bytes, true, false);
  if (j.is_discarded() || !j.is_object() || j.value("format", "") != "meshfree checkpoint 1")
    throw InputError("invalid parameter --restart = " + dir.string() + ": " + path.string() +
                     " is not a meshfree checkpoint");
  Checkpoint cp;
  cp.case_name = j.at("case").get<std::string>();
  if (cp.case_name != case_name)
    throw InputError("invalid parameter --restart = " + dir.string() + ": the checkpoint is of " +
                     cp.case_name + ", not " + case_name);
  cp.time = j.at("time").get<double>();
  cp.step = j.at("step").get<long>();
  cp.parameters = j.at("parameters");
  cp.history = j.at("history");
  for (auto it = j.at("arrays").begin(); it != j.at("arrays").end(); ++it)
    cp.arrays[it.key()] = matrix_from_json(*it);
  if (j.contains("node_file")) {
    const std::string file = j.at("node_file").get<std::string>();
    if (file != "checkpoint.nodes.0" && file != "checkpoint.nodes.1")
      throw InputError("invalid parameter --restart = " + dir.string() + ": " + path.string() +
                       " names the node file " + file + ", not checkpoint.nodes.0 or .1");
    cp.node_file = dir / file;
    cp.node_rows = j.at("node_rows").get<Index>();
    for (auto it = j.at("node_arrays").begin(); it != j.at("node_arrays").end(); ++it)
      cp.node_entries[it.key()] = {it.key(), it->at("columns").get<int>(),
                                   it->at("offset").get<std::int64_t>()};
  }
  return cp;
}

void CheckpointParams::validate() const {
  require_param(interval >= 0.0 && std::isfinite(interval), "--checkpoint-interval", interval,
                ">= 0 and finite (0 = no checkpoints)");
}

std::optional<Checkpoint> read_restart(const CheckpointParams& p, const std::string& case_name) {
  if (p.restart.empty()) return std::nullopt;
  return read_checkpoint(p.restart, case_name);
}

std::vector<std::string> differing_parameters(const Json& a, const Json& b) {
  std::vector<std::string> out;
  collect_differences(a, b, "", out);
  return out;
}

void require_same_parameters(const Checkpoint& cp, const Json& now) {
  const std::vector<std::string> diff = differing_parameters(cp.parameters, now);
  if (diff.empty()) return;
  std::string text;
  for (const std::string& k : diff) {
    const Json* was = find_path(cp.parameters, k);
    const Json* is = find_path(now, k);
    text += (text.empty() ? "" : "; ") + k + " = " + (is ? is->dump() : "(absent)") +
            " (checkpoint: " + (was ? was->dump() : "absent") + ")";
  }
  throw InputError(
      "invalid parameter --restart: the run's parameters differ from the checkpoint's: " + text +
      "; restart with the checkpoint's parameters (its run.toml)");
}

std::vector<double> checkpoint_times(double interval, double start, double end) {
  require_param(interval >= 0.0 && std::isfinite(interval), "--checkpoint-interval", interval,
                ">= 0 and finite (0 = no checkpoints)");
  std::vector<double> times;
  if (interval == 0.0) return times;
  require_param((end - start) / interval <= 100000.0, "--checkpoint-interval", interval,
                "at least 1e-5 of the run's length (at most 100000 checkpoints)");
  for (long k = static_cast<long>(std::floor(start / interval)) + 1;; ++k) {
    const double t = k * interval;
    if (t >= end - 1e-12 * std::max(1.0, end)) break;
    if (t > start + 1e-12 * std::max(1.0, std::abs(start)))
      times.push_back(t);  // not the restart's own time
  }
  return times;
}

}  // namespace meshfree
