// SPDX-License-Identifier: MIT
// Files that are either complete or absent: write to NAME.tmp.<pid>, fsync, rename over NAME.
#pragma once
#include <filesystem>
#include <string>

namespace crater {

// Writes `content` to `path` atomically; throws OutputError (a std::runtime_error) naming the path
// and the errno text (e.g. "No space left on device"); the temporary file is removed on failure.
void writeFileAtomic(const std::filesystem::path& path, const std::string& content);

// A temporary sibling name for `path` (same folder, so rename is atomic).
std::filesystem::path temporarySibling(const std::filesystem::path& path);

// fsync + rename(from, to); throws on failure.
void commitFile(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace crater
