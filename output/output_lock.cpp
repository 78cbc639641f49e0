#include "output/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/common/errors.hpp"
#include "output/atomic_file.hpp"

namespace meshfree {

namespace fs = std::filesystem;

OutputLock::OutputLock(const fs::path& dir) {
  ensure_output_directory(dir);
  const fs::path path = dir / ".meshfree.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw InputError("invalid parameter --out = " + dir.string() + ": cannot open its lock file (" +
                     std::strerror(errno) + ")");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char holder[64] = {0};
    const ssize_t n = ::pread(fd_, holder, sizeof holder - 1, 0);
    std::string who =
        n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : std::string("another process");
    while (!who.empty() && (who.back() == '\n' || who.back() == ' ')) who.pop_back();
    ::close(fd_);
    fd_ = -1;
    throw InputError("invalid parameter --out = " + dir.string() + ": another meshfree run (" +
                     who + ") is writing there; wait for it or choose another folder");
  }
  // The holder's note for a refused second run (the lock holds without it).
  const std::string me = "pid " + std::to_string(::getpid()) + "\n";
  [[maybe_unused]] const bool noted =
      ::ftruncate(fd_, 0) == 0 &&
      ::pwrite(fd_, me.data(), me.size(), 0) == static_cast<ssize_t>(me.size());
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().filename().string().rfind(".tmp-", 0) == 0) fs::remove(entry.path(), ec);
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

}  // namespace meshfree
