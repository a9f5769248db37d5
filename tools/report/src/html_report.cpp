#include "obscal/report/html_report.h"

#include <cmath>

#include "format.h"
#include "obscal/io/atomic_file.h"
#include "obscal/report/html_escape.h"
#include "plot_sections.h"

namespace obscal::report {
namespace {

using detail::number;

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 1.2em 2em; color: #202020; max-width: 1500px; }
h1 { font-size: 1.5em; margin: 0 0 0.2em 0; }
h2 { font-size: 1.2em; border-bottom: 1px solid #ccc; margin-top: 1.6em; }
h3 { font-size: 1.0em; margin: 1em 0 0.3em 0; }
.meta { color: #555; margin: 0.2em 0; }
.verdict { padding: 0.6em 1em; border-radius: 4px; margin: 0.8em 0; }
.verdict.ok { background: #e3f4e1; border: 1px solid #6cb86a; }
.verdict.bad { background: #fde8e6; border: 1px solid #d9534f; }
.verdict ul { margin: 0.3em 0; }
.reason { display: block; }
.advice { display: block; color: #20558a; }
table { border-collapse: collapse; margin: 0.5em 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 3px 7px; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
td.good, .trusted { color: #1d7a1a; font-weight: bold; }
td.bad, .untrusted { color: #b52b27; font-weight: bold; }
.unavailable p { color: #777; font-style: italic; }
.plots { display: flex; flex-wrap: wrap; gap: 10px; }
.note { color: #444; margin: 0.3em 0; }
nav a { margin-right: 1em; }
)";

std::string section(const std::string& id, const std::string& heading, const std::string& body) {
  return "<section id=\"" + id + "\">\n<h2>" + heading + "</h2>\n" + body + "</section>\n";
}

std::string unavailable(const std::string& id, const std::string& heading, const std::string& reason) {
  return "<section id=\"" + id + "\" class=\"unavailable\">\n<h2>" + heading + "</h2>\n<p>Not available: " +
         escapeHtml(reason.empty() ? "this tool has no such data" : reason) + "</p>\n</section>\n";
}

std::string directionList(const std::vector<Eigen::Vector3d>& directions) {
  std::string out;
  for (const Eigen::Vector3d& d : directions) {
    out += (out.empty() ? "" : "; ") + detail::vector({d.x(), d.y(), d.z()}, 3);
  }
  return out;
}

std::string verdictBox(const ReportData& data) {
  std::string out;
  if (!data.valid) {
    out = "<div id=\"verdict\" class=\"verdict bad\"><strong>No estimate could be formed.</strong> " +
          escapeHtml(data.status) + "</div>\n";
    return out;
  }
  std::string untrusted;
  for (const ParameterRow& p : data.parameters) {
    if (p.trusted || p.verdict == "not_applicable") continue;
    untrusted += "<li><strong>" + escapeHtml(p.name) + "</strong>: " + escapeHtml(p.verdict) + ", not trusted" +
                 "<span class=\"reason\">" + escapeHtml(p.reason) + "</span>";
    if (!p.unobservable_directions.empty()) {
      untrusted += "<span class=\"reason\">held at its prior along " + directionList(p.unobservable_directions) +
                   " (body frame)</span>";
    }
    if (!p.advice.empty()) untrusted += "<span class=\"advice\">&rarr; " + escapeHtml(p.advice) + "</span>";
    untrusted += "</li>\n";
  }
  if (untrusted.empty()) {
    return "<div id=\"verdict\" class=\"verdict ok\"><strong>Every parameter is trusted.</strong></div>\n";
  }
  return "<div id=\"verdict\" class=\"verdict bad\"><strong>Not every parameter is trusted.</strong>\n<ul>\n" +
         untrusted + "</ul></div>\n";
}

std::string parameterTable(const ReportData& data) {
  std::string out =
      "<table id=\"parameter-table\"><tr><th>parameter</th><th>value</th><th>std</th><th>tolerance</th>"
      "<th>verdict</th><th>trusted</th><th>unobservable directions (body)</th><th>reason</th><th>advice</th></tr>\n";
  for (const ParameterRow& p : data.parameters) {
    const std::string unit = " " + escapeHtml(p.unit);
    out += "<tr><td>" + escapeHtml(p.name) + "</td><td>" + (p.value.empty() ? "-" : detail::vector(p.value) + unit) +
           "</td><td>" + (p.stddev.empty() ? "-" : detail::vector(p.stddev, 3) + unit) + "</td><td>" +
           number(p.tolerance, 3) + unit + "</td><td>" + escapeHtml(p.verdict) + "</td><td class=\"" +
           (p.trusted ? "good\">yes" : "bad\">no") + "</td><td>" + directionList(p.unobservable_directions) +
           "</td><td>" + escapeHtml(p.reason) + "</td><td>" + escapeHtml(p.advice) + "</td></tr>\n";
  }
  return out + "</table>\n";
}

std::string factTable(const std::vector<std::pair<std::string, std::string>>& facts) {
  std::string out = "<table>";
  for (const auto& [label, value] : facts) {
    out += "<tr><th>" + escapeHtml(label) + "</th><td>" + escapeHtml(value) + "</td></tr>\n";
  }
  return out + "</table>\n";
}

std::string inputSection(const InputSummary& input) {
  std::string out;
  for (const InputStreamSummary& s : input.streams) {
    out += "<h3>" + escapeHtml(s.role) + ": " + escapeHtml(s.source) + "</h3>\n" + factTable(s.facts);
  }
  if (!input.counts.empty()) out += "<h3>calibrator counts</h3>\n" + factTable(input.counts);
  return out;
}

template <class T, class Render>
std::string optionalSection(const std::optional<T>& value, const std::string& missing, const std::string& id,
                            const std::string& heading, Render render) {
  return value ? section(id, heading, render(*value)) : unavailable(id, heading, missing);
}

}  // namespace

std::string renderHtmlReport(const ReportData& data) {
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<title>" + escapeHtml(data.title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  html += "<header id=\"summary\">\n<h1>" + escapeHtml(data.title) + "</h1>\n";
  html += "<p class=\"meta\">" + escapeHtml(data.tool) + " " + escapeHtml(data.version) + " &middot; status: " +
          escapeHtml(data.status) + "</p>\n";
  html += verdictBox(data) + "</header>\n";
  html += "<nav><a href=\"#parameters\">parameters</a><a href=\"#trajectories\">trajectories</a>"
          "<a href=\"#residuals\">residuals</a><a href=\"#time-offset\">time offset</a>"
          "<a href=\"#observability\">observability</a><a href=\"#consistency\">consistency</a>"
          "<a href=\"#input\">input</a></nav>\n";
  html += section("parameters", "Parameters", parameterTable(data));
  html += optionalSection(data.trajectories, data.trajectories_unavailable, "trajectories", "Aligned trajectories",
                          detail::trajectoriesSection);
  html += optionalSection(data.residuals, data.residuals_unavailable, "residuals", "Residuals over time",
                          detail::residualsSection);
  html += optionalSection(data.time_offset, data.time_offset_unavailable, "time-offset", "Time-offset search",
                          detail::timeOffsetSection);
  html += optionalSection(data.observability, data.observability_unavailable, "observability",
                          "Observability over the recording", detail::observabilitySection);
  html += optionalSection(data.consistency, data.consistency_unavailable, "consistency",
                          "Consistency check (split halves)", detail::consistencySection);
  html += optionalSection(data.input, data.input_unavailable, "input", "Input summary", inputSection);
  html += "<footer class=\"meta\"><p>Self-contained report: no script, nothing loaded from elsewhere.</p></footer>\n";
  html += "</body>\n</html>\n";
  return html;
}

std::string obscalVersion() { return OBSCAL_VERSION_STRING; }

void writeHtmlReport(const std::string& path, const ReportData& data) {
  io::writeTextFileAtomically(path, renderHtmlReport(data));
}

}  // namespace obscal::report
