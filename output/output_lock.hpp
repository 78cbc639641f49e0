// One run per output folder: OutputLock creates the folder (ensure_output_directory) and takes
// an exclusive flock on <dir>/.meshfree.lock for the run's lifetime; the kernel drops it when
// the process ends, kill -9 included, so no stale lock survives. A second run into the same
// folder is refused (InputError naming --out and the holder's pid). Taking the lock also
// removes the temporary files (.tmp-*) that a killed run left behind: while it is held nobody
// else writes there.
#pragma once

#include <filesystem>

namespace meshfree {

class [[nodiscard]] OutputLock {
 public:
  explicit OutputLock(const std::filesystem::path& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace meshfree
