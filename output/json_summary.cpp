#include "output/json_summary.hpp"

#include "output/atomic_file.hpp"

namespace meshfree {

void write_json(const std::filesystem::path& path, const Json& j) {
  write_text_atomically(path, j.dump(2) + "\n");
}

}  // namespace meshfree
