// Line-by-line access to a delimited text file, shared by the file readers.
//
// Splits each data line (not blank, not starting with '#') into fields on commas or, for
// whitespace tables, on runs of blanks, and remembers the header comment lines for format
// detection. Accepts a UTF-8 byte-order mark, and "\n", "\r\n" or "\r" line endings; a single
// trailing comma ends a line without adding an empty field. Throws InputError if the file cannot be
// opened or is a directory (saying so).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace obscal::io {

enum class Separator { kComma, kWhitespace };

struct TextLine {
  std::size_t number = 0;  // from 1
  std::vector<std::string> fields;
};

struct TextTable {
  std::vector<std::string> header_comments;  // '#' lines before the first data line
  std::vector<TextLine> lines;
  Separator separator = Separator::kWhitespace;
};

// Separator detected from the first data line: comma if it contains one, whitespace otherwise.
TextTable readTextTable(const std::string& path);

}  // namespace obscal::io
