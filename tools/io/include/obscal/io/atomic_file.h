// Atomic file output: a file appears complete under its final name or not at all.
//
// Contract
//   writeFileAtomically(path, write) calls write(temporary_path) with a fresh path in the same
//   directory as path (so the final rename stays on one file system and is atomic on POSIX), then
//   renames it over path. If write throws, or the rename fails, the temporary file is removed and
//   the error propagates (an I/O failure as obscal::Error naming the path); an existing file at path
//   is then left untouched.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace obscal {
namespace io {

void writeFileAtomically(const std::string& path, const std::function<void(const std::string& temporary_path)>& write);

// Writes text to path atomically. Throws obscal::Error if the file cannot be written.
void writeTextFileAtomically(const std::string& path, const std::string& text);

// Writes several files, all or none: every text goes to a temporary file first; only when all were
// written are they renamed into place. If any write fails, every temporary is removed, no final
// file is touched, and obscal::Error naming the path propagates.
void writeTextFilesAtomically(const std::vector<std::pair<std::string, std::string>>& path_and_text);

}  // namespace io
}  // namespace obscal
