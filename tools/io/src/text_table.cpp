#include "obscal/io/text_table.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "obscal/io/input_error.h"

namespace obscal::io {
namespace {

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return {};
  return s.substr(begin, s.find_last_not_of(" \t\r\n") - begin + 1);
}

std::vector<std::string> split(const std::string& line, Separator separator) {
  std::vector<std::string> fields;
  if (separator == Separator::kComma) {
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, ',')) fields.push_back(trim(field));
    // getline yields no empty field after a final comma: "1,2,3," is three fields (a trailing comma
    // as spreadsheets write ends the line), "1,2,3,," four.
  } else {
    std::istringstream ss(line);
    std::string field;
    while (ss >> field) fields.push_back(field);
  }
  return fields;
}

}  // namespace

TextTable readTextTable(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw InputError(path, 0, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file (missing or unreadable)");
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path, 0, "read error");
  // A UTF-8 byte-order mark (as some editors write) is not part of the first line.
  if (content.compare(0, 3, "\xEF\xBB\xBF") == 0) content.erase(0, 3);
  TextTable table;
  bool separator_known = false;
  std::size_t number = 0;
  // Lines end in "\n", "\r\n" or a lone "\r" (old Mac files).
  for (std::size_t begin = 0; begin < content.size();) {
    std::size_t end = content.find_first_of("\r\n", begin);
    if (end == std::string::npos) end = content.size();
    const std::string line = trim(content.substr(begin, end - begin));
    ++number;
    begin = end + ((end + 1 < content.size() && content[end] == '\r' && content[end + 1] == '\n') ? 2 : 1);
    if (line.empty()) continue;
    if (line.front() == '#') {
      if (table.lines.empty()) table.header_comments.push_back(line);
      continue;
    }
    if (!separator_known) {
      table.separator = line.find(',') != std::string::npos ? Separator::kComma : Separator::kWhitespace;
      separator_known = true;
    }
    table.lines.push_back({number, split(line, table.separator)});
  }
  return table;
}

}  // namespace obscal::io
