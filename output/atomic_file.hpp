// Atomic file output: every file a run writes goes to a temporary sibling first and is renamed
// into place, so a run that stops (or crashes) never leaves a half-written file behind.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace meshfree {

// A temporary name next to target (same directory, so rename is atomic).
std::filesystem::path temporary_sibling(const std::filesystem::path& target);

// Calls write(tmp) and renames tmp onto target; removes tmp and rethrows if write throws.
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path&)>& write);

// Writes text to target atomically.
void write_text_atomically(const std::filesystem::path& target, const std::string& text);

// Creates dir (and parents); throws InputError naming --out if it cannot.
void ensure_output_directory(const std::filesystem::path& dir);

}  // namespace meshfree
