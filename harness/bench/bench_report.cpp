/// kinsim bench all: runs the suites, writes bench.json, report.html (one file: tables and the
/// SVG plots inline) and report.md (the same tables; the plots are the SVG files beside it).

#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/stopwatch.hpp"
#include "harness/bench/bench_suite.hpp"
#include "harness/pictures/svg_plot.hpp"
#include "harness/usage.hpp"
#include "common/atomic_file.hpp"

namespace kinsim::harness {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string md_cell(std::string s) {
  for (std::size_t p = 0; (p = s.find('|', p)) != std::string::npos; p += 2) s.replace(p, 1, "\\|");
  return s;
}

std::string text_of(const json& v) {
  return v.is_string() ? v.get<std::string>() : v.dump();
}

ReportTable machine_table(const json& m) {
  ReportTable t{"Machine", {"", ""}, {}};
  for (auto it = m.begin(); it != m.end(); ++it) t.rows.push_back({it.key(), text_of(it.value())});
  return t;
}

void html_table(std::ostringstream& o, const ReportTable& t) {
  o << "<h3>" << xml_escape(t.title) << "</h3>\n<table>\n<tr>";
  for (const std::string& h : t.header) o << "<th>" << xml_escape(h) << "</th>";
  o << "</tr>\n";
  for (const auto& row : t.rows) {
    o << "<tr>";
    for (const std::string& c : row) o << "<td>" << xml_escape(c) << "</td>";
    o << "</tr>\n";
  }
  o << "</table>\n";
}

void md_table(std::ostringstream& o, const ReportTable& t) {
  o << "### " << t.title << "\n\n|";
  for (const std::string& h : t.header) o << " " << md_cell(h) << " |";
  o << "\n|";
  for (std::size_t k = 0; k < t.header.size(); ++k) o << "---|";
  o << "\n";
  for (const auto& row : t.rows) {
    o << "|";
    for (const std::string& c : row) o << " " << md_cell(c) << " |";
    o << "\n";
  }
  o << "\n";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

void write_bench_report(const fs::path& dir, const json& bench) {
  std::ostringstream html, md;
  const json& machine = bench["machine"];
  const std::string title = "kinsim " + text_of(machine["kinsim_version"]) + " benchmark report";
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << xml_escape(title)
       << "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto}"
          "table{border-collapse:collapse;margin-bottom:1em}td,th{border:1px solid #ccc;"
          "padding:3px 8px;text-align:right}td:first-child,th:first-child{text-align:left}"
          "</style></head><body>\n<h1>"
       << xml_escape(title) << "</h1>\n<p>" << xml_escape(text_of(machine["date"]))
       << (bench["quick"].get<bool>() ? ", quick run (fewer frames, radii and repeats)" : "")
       << ". Times are medians; ratios are PCL's time over kinsim's, measured in the same run."
       << "</p>\n";
  md << "# " << title << "\n\n"
     << text_of(machine["date"])
     << (bench["quick"].get<bool>() ? ", quick run (fewer frames, radii and repeats)" : "")
     << ". Times are medians; ratios are PCL's time over kinsim's, measured in the same run. "
        "All figures are in bench.json.\n\n";
  for (const BenchSuite& s : bench_suites()) {
    if (!bench.contains(s.name)) continue;
    const json& r = bench[s.name];
    html << "<h2>" << xml_escape(s.name) << ": " << xml_escape(s.what) << "</h2>\n";
    md << "## " << s.name << ": " << s.what << "\n\n";
    if (s.tables) {
      for (const ReportTable& t : s.tables(r)) html_table(html, t), md_table(md, t);
    } else {
      html << "<pre>" << xml_escape(r.dump(2)) << "</pre>\n";
      md << "```json\n" << r.dump(2) << "\n```\n\n";
    }
    if (s.plots)
      for (const std::string& file : s.plots(r)) {
        const std::string svg = slurp(dir / file);
        if (svg.empty()) continue;
        html << "<div>" << svg << "</div>\n";
        md << "![" << file << "](" << file << ")\n\n";
      }
  }
  const ReportTable m = machine_table(machine);
  html_table(html, m);
  md_table(md, m);
  html << "</body></html>\n";
  write_file_atomic(dir / "report.md", md.str());
  write_file_atomic(dir / "report.html", html.str());
}

json bench_all(const BenchAllOptions& o) {
  if (o.threads < 0) throw UsageError("--threads must be >= 0");
  fs::create_directories(o.out);
  json bench;
  bench["quick"] = o.quick;
  bench["machine"] = machine_record(o.threads);
  for (const BenchSuite& s : bench_suites()) {
    std::printf("== bench %s: %s\n", s.name.c_str(), s.what.c_str());
    std::fflush(stdout);
    Stopwatch sw;
    bench[s.name] = s.run(o);
    std::printf("== bench %s: %.1f s\n", s.name.c_str(), sw.seconds());
  }
  write_file_atomic(o.out / "bench.json", bench.dump(2) + "\n");
  write_bench_report(o.out, bench);
  std::printf("wrote %s/bench.json, report.html, report.md\n", o.out.string().c_str());
  return bench;
}

}  // namespace kinsim::harness
