// Checks on rendered report HTML shared by the report tests: UTF-8 validity, the <svg> plots with
// their published boxes, and every coordinate they draw.
#pragma once

#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

namespace obscal::test {

// True when `s` is valid UTF-8 (no overlong forms, surrogates or code points above U+10FFFF).
inline bool isValidUtf8(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    std::size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (n == 0 || i + n > s.size()) return false;
    unsigned long cp = n == 1 ? c : n == 2 ? (c & 0x1F) : n == 3 ? (c & 0x0F) : (c & 0x07);
    for (std::size_t k = 1; k < n; ++k) {
      const unsigned char d = static_cast<unsigned char>(s[i + k]);
      if ((d >> 6) != 2) return false;
      cp = (cp << 6) | (d & 0x3F);
    }
    const unsigned long min = n == 1 ? 0 : n == 2 ? 0x80 : n == 3 ? 0x800 : 0x10000;
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += n;
  }
  return true;
}

struct PlotBox {
  std::string id;
  double left = 0, top = 0, right = 0, bottom = 0;
  std::string body;  // the <svg> element's text
};

// Every <svg ... id="..." ... data-box="l t r b"> element of `html`.
inline std::vector<PlotBox> plots(const std::string& html) {
  std::vector<PlotBox> out;
  const std::regex open(R"re(<svg[^>]*\bid="([^"]+)"[^>]*\bdata-box="([-0-9.]+) ([-0-9.]+) ([-0-9.]+) ([-0-9.]+)"[^>]*>)re");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), open); it != std::sregex_iterator(); ++it) {
    PlotBox box;
    box.id = (*it)[1];
    box.left = std::atof((*it)[2].str().c_str());
    box.top = std::atof((*it)[3].str().c_str());
    box.right = std::atof((*it)[4].str().c_str());
    box.bottom = std::atof((*it)[5].str().c_str());
    const std::size_t start = static_cast<std::size_t>(it->position());
    const std::size_t end = html.find("</svg>", start);
    box.body = html.substr(start, end == std::string::npos ? std::string::npos : end - start);
    out.push_back(box);
  }
  return out;
}

struct Point {
  double x, y;
};

// The points of the data-carrying elements of a plot: every series / reference <path> (its "M x y
// L x y" data), every marker <circle> centre and every band <rect> corner.
inline std::vector<Point> drawnPoints(const PlotBox& plot) {
  std::vector<Point> out;
  const std::regex path(R"re(<path class="(series|reference)" d="([^"]*)")re");
  const std::regex pair(R"(([-0-9.]+) ([-0-9.]+))");
  for (auto it = std::sregex_iterator(plot.body.begin(), plot.body.end(), path); it != std::sregex_iterator(); ++it) {
    const std::string d = (*it)[2];
    for (auto p = std::sregex_iterator(d.begin(), d.end(), pair); p != std::sregex_iterator(); ++p) {
      out.push_back({std::atof((*p)[1].str().c_str()), std::atof((*p)[2].str().c_str())});
    }
  }
  const std::regex circle(R"re(<circle class="marker" cx="([-0-9.]+)" cy="([-0-9.]+)")re");
  for (auto it = std::sregex_iterator(plot.body.begin(), plot.body.end(), circle); it != std::sregex_iterator(); ++it) {
    out.push_back({std::atof((*it)[1].str().c_str()), std::atof((*it)[2].str().c_str())});
  }
  const std::regex band(R"re(<rect class="band" x="([-0-9.]+)" y="([-0-9.]+)" width="([-0-9.]+)" height="([-0-9.]+)")re");
  for (auto it = std::sregex_iterator(plot.body.begin(), plot.body.end(), band); it != std::sregex_iterator(); ++it) {
    const double x = std::atof((*it)[1].str().c_str()), y = std::atof((*it)[2].str().c_str());
    out.push_back({x, y});
    out.push_back({x + std::atof((*it)[3].str().c_str()), y + std::atof((*it)[4].str().c_str())});
  }
  return out;
}

inline std::size_t count(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t p = haystack.find(needle); p != std::string::npos; p = haystack.find(needle, p + 1)) ++n;
  return n;
}

}  // namespace obscal::test
