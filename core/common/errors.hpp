// Error types shared by every layer: InputError for bad parameters (exit code 2), RunError for
// a run that fails after it started (exit code 3). Messages name the parameter, the value and
// the valid range, or the node/time where a run failed.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace meshfree {

class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws InputError "parameter = value: must be <range>" unless ok.
template <class T>
void require_param(bool ok, const std::string& name, const T& value, const std::string& range) {
  if (ok) return;
  std::ostringstream msg;
  msg << "invalid parameter " << name << " = " << value << ": must be " << range;
  throw InputError(msg.str());
}

// Throws InputError "parameter = value: <where it applies>" when an option the run does not use
// was set (away from its default): an option is refused rather than silently dropped.
template <class T>
void refuse_unused(bool set, const std::string& name, const T& value, const std::string& applies) {
  if (!set) return;
  std::ostringstream msg;
  msg << "invalid parameter " << name << " = " << value << ": " << applies;
  throw InputError(msg.str());
}

}  // namespace meshfree
