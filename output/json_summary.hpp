// The per-run summary.json of the output contract: the case, every effective
// parameter, the metrics and the timings, written atomically with nlohmann-json.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

namespace meshfree {

using Json = nlohmann::ordered_json;

void write_json(const std::filesystem::path& path, const Json& j);

}  // namespace meshfree
