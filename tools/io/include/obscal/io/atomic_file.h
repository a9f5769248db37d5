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

namespace obscal {
namespace io {

void writeFileAtomically(const std::string& path, const std::function<void(const std::string& temporary_path)>& write);

// Writes text to path atomically. Throws obscal::Error if the file cannot be written.
void writeTextFileAtomically(const std::string& path, const std::string& text);

}  // namespace io
}  // namespace obscal
