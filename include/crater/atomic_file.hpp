// SPDX-License-Identifier: MIT
// Files that are either complete or absent: write to NAME.tmp.<pid>, fsync, rename over NAME.
#pragma once
#include <filesystem>
#include <string>

namespace crater {

// Writes `content` to `path` atomically; throws std::runtime_error with the path and errno text.
void writeFileAtomic(const std::filesystem::path& path, const std::string& content);

// A temporary sibling name for `path` (same folder, so rename is atomic).
std::filesystem::path temporarySibling(const std::filesystem::path& path);

// fsync + rename(from, to); throws on failure.
void commitFile(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace crater
