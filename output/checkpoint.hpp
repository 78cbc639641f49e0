// Checkpoints for restart: a run's complete state at one time (fields, node set, time, step,
// the case's parameters and the history its tables and summary need), written atomically as
// CBOR to <out>/checkpoint.cbor (nlohmann-json's binary form: every double stored as its 64
// bits, so a restart continues bit for bit). The fields of a case that runs on several processes
// go beside it, to <out>/checkpoint.nodes.0 or .1 (output/node_array_file): every process writes
// its own rows there and reads its rows back, so no process gathers a whole field, and the
// CBOR names the file. Invariant: the files on disk are always one complete checkpoint, the
// newest (a checkpoint's node file is the one its predecessor does not name, and the CBOR that
// names it replaces the old one only once it is written).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/operators/fields.hpp"
#include "output/json_summary.hpp"
#include "output/node_array_file.hpp"

namespace meshfree {

// --checkpoint-interval and --restart of a time-dependent case.
struct CheckpointParams {
  double interval = 0.0;          // checkpoint every interval of the case's time; 0: none
  std::filesystem::path restart;  // continue from restart/checkpoint.cbor; empty: from the start
  void validate() const;
};

struct Checkpoint {
  Checkpoint() = default;
  Checkpoint(std::string case_name_, double time_, long step_, Json parameters_)
      : case_name(std::move(case_name_)),
        time(time_),
        step(step_),
        parameters(std::move(parameters_)) {}
  std::string case_name;
  double time = 0.0;
  long step = 0;
  Json parameters;  // what the run computes with; a restart must give the same
  Json history;     // the case's records so far (error tables, profiles, node counts)
  std::map<std::string, Eigen::MatrixXd> arrays;  // fields and node data, exactly
  // Fields of a distributed case: this process's rows, those of its block's owned nodes, in
  // that order (written by write_checkpoint with the block; a restart reads them with
  // read_node_field).
  std::map<std::string, Fields> node_fields;
  // As read back: the node file, its node count and where each field lies in it.
  std::filesystem::path node_file;
  Index node_rows = 0;
  std::map<std::string, NodeArrayEntry> node_entries;
};

struct ProcessGroup;
struct DistributedBlock;

std::filesystem::path checkpoint_path(const std::filesystem::path& dir);  // dir/checkpoint.cbor
// On one process (the first's files, for cases that gather nothing: cp.node_fields unused).
void write_checkpoint(const std::filesystem::path& dir, const Checkpoint& cp);
// With every process of the group: cp.node_fields (the block's owned rows) into the node file,
// then the CBOR on the first process. Collective; a failure anywhere is a RunError everywhere.
void write_checkpoint(const ProcessGroup& group, const DistributedBlock& block,
                      const std::filesystem::path& dir, const Checkpoint& cp);
// This process's rows (the block's owned nodes) of a field the checkpoint's node file holds.
// Collective; InputError naming --restart when the checkpoint has no such field or the file is
// missing or short, or when the checkpoint's node set is not the block's.
Fields read_node_field(const ProcessGroup& group, const DistributedBlock& block,
                       const Checkpoint& cp, const std::string& name);
// InputError naming --restart when dir has no readable checkpoint, or one of another case.
Checkpoint read_checkpoint(const std::filesystem::path& dir, const std::string& case_name);

// The keys (dotted paths) where two parameter records differ, ignoring those that only say
// where the run writes or how long it runs (out, output_times, largest_step, threads, checkpoint
// and output intervals); floating values count as equal to 12 significant digits.
std::vector<std::string> differing_parameters(const Json& a, const Json& b);
// InputError naming the differing parameters with both values when the restart's parameters
// are not the checkpoint's.
void require_same_parameters(const Checkpoint& cp, const Json& now);

// The checkpoint a restart continues from (nullopt without --restart); InputError naming
// --restart when it is missing, unreadable or of another case.
std::optional<Checkpoint> read_restart(const CheckpointParams& p, const std::string& case_name);

// Checkpoint times: every interval up to end (none for interval 0); InputError naming
// --checkpoint-interval when negative, not finite, or giving more than 100000 checkpoints.
std::vector<double> checkpoint_times(double interval, double start, double end);

// The checkpoint times of a run, consumed as the run passes them (cases that stop only at their
// own times checkpoint at the first stop on or after each).
class CheckpointSchedule {
 public:
  CheckpointSchedule(double interval, double start, double end)
      : times_(checkpoint_times(interval, start, end)) {}
  // True once when t has reached the next checkpoint time (several passed at once count once).
  bool due(double t) {
    if (next_ >= times_.size() || t < times_[next_] - 1e-12) return false;
    while (next_ < times_.size() && times_[next_] <= t + 1e-12) ++next_;
    return true;
  }

 private:
  std::vector<double> times_;
  std::size_t next_ = 0;
};

}  // namespace meshfree
