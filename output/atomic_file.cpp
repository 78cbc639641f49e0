#include "output/atomic_file.hpp"

#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "core/common/errors.hpp"

namespace meshfree {

namespace fs = std::filesystem;

fs::path temporary_sibling(const fs::path& target) {
  return target.parent_path() /
         (".tmp-" + std::to_string(::getpid()) + "-" + target.filename().string());
}

void write_atomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
  const fs::path tmp = temporary_sibling(target);
  try {
    write(tmp);
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) throw RunError("cannot write " + target.string() + ": " + ec.message());
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

void write_text_atomically(const fs::path& target, const std::string& text) {
  write_atomically(target, [&](const fs::path& tmp) {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out)
      throw RunError("cannot write " + target.string() + " (" +
                     (errno != 0 ? std::strerror(errno) : "write failed") + ")");
  });
}

void ensure_output_directory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError("invalid parameter --out = " + dir.string() +
                     ": must be a directory that can be created and written (" + ec.message() +
                     ")");
  // A directory that exists may still refuse files (/proc/self, read-only mounts): probe it.
  const fs::path probe = temporary_sibling(dir / "write-probe");
  {
    std::ofstream out(probe, std::ios::binary);
    out << 'x';
    out.close();
    const bool ok = static_cast<bool>(out);
    fs::remove(probe, ec);
    if (!ok)
      throw InputError(
          "invalid parameter --out = " + dir.string() +
          ": must be a directory that can be created and written (a file cannot be written there)");
  }
}

}  // namespace meshfree
