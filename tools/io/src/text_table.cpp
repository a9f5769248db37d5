#include "obscal/io/text_table.h"

#include <fstream>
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
    if (!line.empty() && line.back() == ',') fields.emplace_back();
  } else {
    std::istringstream ss(line);
    std::string field;
    while (ss >> field) fields.push_back(field);
  }
  return fields;
}

}  // namespace

TextTable readTextTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open file (missing or unreadable)");
  TextTable table;
  bool separator_known = false;
  std::string raw;
  for (std::size_t number = 1; std::getline(in, raw); ++number) {
    const std::string line = trim(raw);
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
  if (in.bad()) throw InputError(path, 0, "read error");
  return table;
}

}  // namespace obscal::io
