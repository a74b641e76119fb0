#include "rad/scenarios/html_report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "rad/scenarios/writers.h"

namespace rad::scenarios {
namespace {

namespace fs = std::filesystem;

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// A link target relative to the page, with the characters a URL path cannot carry escaped.
std::string Href(const std::string& relative) {
  std::string out;
  for (const unsigned char c : relative) {
    if (std::isalnum(c) != 0 ||
        std::string_view("-._~/").find(static_cast<char>(c)) != std::string_view::npos) {
      out += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", static_cast<unsigned>(c));
      out += hex;
    }
  }
  return out;
}

// Inline Markdown: `code`, **bold**, [text](link); everything else escaped.
std::string Inline(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] == '`') {
      const std::size_t end = text.find('`', i + 1);
      if (end != std::string_view::npos) {
        out += "<code>" + HtmlEscape(text.substr(i + 1, end - i - 1)) + "</code>";
        i = end + 1;
        continue;
      }
    }
    if (text.substr(i, 2) == "**") {
      const std::size_t end = text.find("**", i + 2);
      if (end != std::string_view::npos) {
        out += "<strong>" + Inline(text.substr(i + 2, end - i - 2)) + "</strong>";
        i = end + 2;
        continue;
      }
    }
    // [label](target) and ![alt](src): relative targets only, a report never points off the
    // machine.
    const bool image = text.substr(i, 2) == "![";
    if (image || text[i] == '[') {
      const std::size_t open = i + (image ? 2 : 1);
      const std::size_t close = text.find("](", i);
      const std::size_t end = close == std::string_view::npos ? close : text.find(')', close);
      if (end != std::string_view::npos) {
        const std::string_view label = text.substr(open, close - open);
        const std::string_view target = text.substr(close + 2, end - close - 2);
        if (target.find(':') == std::string_view::npos) {
          out += image ? "<img class=\"plot\" src=\"" + HtmlEscape(target) + "\" alt=\"" +
                             HtmlEscape(label) + "\">"
                       : "<a href=\"" + HtmlEscape(target) + "\">" + Inline(label) + "</a>";
          i = end + 1;
          continue;
        }
      }
    }
    out += HtmlEscape(text.substr(i, 1));
    ++i;
  }
  return out;
}

std::vector<std::string> SplitRow(std::string_view line) {
  std::vector<std::string> cells;
  std::string_view s = line;
  if (!s.empty() && s.front() == '|') s.remove_prefix(1);
  if (!s.empty() && s.back() == '|') s.remove_suffix(1);
  std::string cell;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (s[i] == '|') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += s[i];
    }
  }
  cells.push_back(cell);
  for (std::string& c : cells) {
    const auto b = c.find_first_not_of(' ');
    c = b == std::string::npos ? "" : c.substr(b, c.find_last_not_of(' ') - b + 1);
  }
  return cells;
}

bool IsSeparatorRow(std::string_view line) {
  return line.size() > 2 && line.front() == '|' &&
         line.find_first_not_of("|-: ") == std::string_view::npos;
}

std::string Cell(const char* tag, const std::string& text) {
  const char* cls = text == "pass" ? " class=\"pass\"" : text == "FAIL" ? " class=\"fail\"" : "";
  return std::string("<") + tag + cls + ">" + Inline(text) + "</" + tag + ">";
}

// Every regular file under `dir` (not the report's own pages), sorted, as paths relative to it.
std::vector<std::string> FilesUnder(const fs::path& dir, bool recursive) {
  std::vector<std::string> out;
  const auto add = [&](const fs::directory_entry& e) {
    if (!e.is_regular_file()) return;
    const std::string rel = fs::relative(e.path(), dir).generic_string();
    if (e.path().filename() == "index.html") return;
    out.push_back(rel);
  };
  if (recursive) {
    for (const auto& e : fs::recursive_directory_iterator(dir)) add(e);
  } else {
    for (const auto& e : fs::directory_iterator(dir)) add(e);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The page around `body`. The script marks the body once everything loaded, for a headless
// browser to read back (data-images-ok, data-videos, data-tables); it logs nothing.
std::string Page(const std::string& title, const std::string& up, const std::string& body) {
  std::string out = R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>)" + HtmlEscape(title) +
                    R"(</title>
<style>
body{font:15px/1.45 system-ui,sans-serif;margin:0 auto;max-width:1200px;padding:0 1.2em 3em;color:#1d2430}
h1{font-size:1.6em;margin:.8em 0 .3em}h2{font-size:1.25em;margin:1.6em 0 .4em;border-bottom:1px solid #d8dde6}
h3{font-size:1.05em}a{color:#1f5fbf}code{background:#f1f3f7;padding:0 .25em;border-radius:3px}
table{border-collapse:collapse;margin:.6em 0;font-size:.92em}th,td{border:1px solid #d8dde6;padding:.25em .55em;text-align:left}
th{background:#f1f3f7}td.pass{background:#dff3e4;color:#14532d}td.fail{background:#fbe0e0;color:#7f1d1d;font-weight:600}
td.completed{background:#dff3e4}td.aborted,td.time_limit{background:#fff1d6}td.emergency_stop,td.error{background:#fbe0e0}
.tally{font-size:1.1em;font-weight:600}.nav{margin:.8em 0;font-size:.9em}
.grid{display:grid;grid-template-columns:minmax(0,3fr) minmax(0,2fr);gap:1em;align-items:start}
pre.log{max-height:430px;overflow:auto;background:#f7f8fa;border:1px solid #d8dde6;padding:.5em;font-size:.8em;margin:0}
.gallery{display:flex;flex-wrap:wrap;gap:.6em}.gallery figure{margin:0;width:300px}.gallery img{width:100%;border:1px solid #d8dde6}
figcaption{font-size:.8em;color:#536071}img.plot{max-width:100%;border:1px solid #d8dde6}
video{max-width:100%;border:1px solid #d8dde6}svg{background:#fff;border:1px solid #d8dde6;width:100%;height:auto}
ul.files{columns:3;font-size:.85em;overflow-wrap:anywhere}table.kv{width:100%}table.kv td{overflow-wrap:anywhere}table.kv th{width:16em}.chat p{margin:.15em 0}.robot{color:#0b5e75}.person{color:#7a4b00}
</style></head><body>
)";
  if (!up.empty()) out += "<div class=\"nav\"><a href=\"" + up + "\">&larr; the run</a></div>\n";
  out += body;
  out += R"(
<script>
// Once the images and the videos' metadata are in, the body says what rendered.
window.addEventListener('load', function () {
  var b = document.body;
  var vids = Array.prototype.slice.call(document.querySelectorAll('video'));
  var pending = vids.length;
  function done() {
    var imgs = Array.prototype.slice.call(document.images);
    b.dataset.images = imgs.length;
    b.dataset.imagesOk = imgs.filter(function (i) { return i.complete && i.naturalWidth > 0; }).length;
    b.dataset.videos = vids.length;
    b.dataset.videosOk = vids.filter(function (v) { return v.readyState >= 1 && v.videoWidth > 0; }).length;
    b.dataset.tables = document.querySelectorAll('table').length;
    b.dataset.scrollWidth = document.documentElement.scrollWidth;
    b.dataset.loadMs = Math.round(performance.now());
    b.dataset.loaded = 'yes';
  }
  if (pending === 0) { done(); return; }
  vids.forEach(function (v) {
    var settled = false;
    function settle() { if (!settled) { settled = true; if (--pending === 0) done(); } }
    if (v.readyState >= 1 || v.error) { settle(); return; }
    v.addEventListener('loadedmetadata', settle);
    v.addEventListener('error', settle);
  });
});
</script>
</body></html>
)";
  return out;
}

// The trial's force plot: the force the controller read and the force on the person against
// time, the bands' edges, and a mark at each event worth one; an SVG, downsampled to a few
// thousand points by keeping each bucket's extremes, so peaks stay.
struct Series {
  std::vector<double> t, force, person;
};

Series ReadSeries(const fs::path& csv) {
  std::ifstream in(csv);
  Series s;
  std::string line;
  if (!std::getline(in, line)) return s;
  std::vector<std::string> names;
  {
    std::string cell;
    std::istringstream h(line);
    while (std::getline(h, cell, ',')) names.push_back(cell);
  }
  int time_col = -1, force_col = -1;
  std::vector<int> person_cols;
  for (int i = 0; i < static_cast<int>(names.size()); ++i) {
    const std::string& n = names[i];
    if (n == "time_s") time_col = i;
    if (n == "force_n") force_col = i;
    if (n.rfind("person_", 0) == 0 && n.ends_with("_force_n")) person_cols.push_back(i);
  }
  if (time_col < 0 || force_col < 0) return s;
  std::vector<std::string> cells;
  while (std::getline(in, line)) {
    cells.clear();
    std::string cell;
    std::istringstream r(line);
    while (std::getline(r, cell, ',')) cells.push_back(cell);
    if (static_cast<int>(cells.size()) != static_cast<int>(names.size())) continue;
    const double t = std::strtod(cells[time_col].c_str(), nullptr);
    const double f = std::strtod(cells[force_col].c_str(), nullptr);
    double p = 0.0;
    for (int c : person_cols) p += std::strtod(cells[c].c_str(), nullptr);
    if (!std::isfinite(t) || !std::isfinite(f) || !std::isfinite(p)) continue;
    s.t.push_back(t);
    s.force.push_back(f);
    s.person.push_back(p);
  }
  return s;
}

struct Mark {
  double time_s;
  std::string label;
};

std::string ForcePlot(const Series& s, double potential_n, double hazardous_n,
                      const std::vector<Mark>& marks) {
  if (s.t.size() < 2) return "<p>No time series to plot.</p>";
  constexpr double kW = 760, kH = 300, kL = 48, kR = 12, kT = 14, kB = 34;  // [px]
  const double t0 = s.t.front(), t1 = std::max(s.t.back(), t0 + 1e-6);
  double fmax = hazardous_n * 1.2;
  for (std::size_t i = 0; i < s.t.size(); ++i) fmax = std::max({fmax, s.force[i], s.person[i]});
  fmax = std::ceil(fmax / 10.0) * 10.0;
  const auto x = [&](double t) { return kL + (t - t0) / (t1 - t0) * (kW - kL - kR); };
  const auto y = [&](double f) { return kT + (1.0 - f / fmax) * (kH - kT - kB); };
  const auto line = [&](const std::vector<double>& v, const char* colour) {
    std::string pts;
    const std::size_t n = v.size();
    const std::size_t buckets = 1500;
    const std::size_t per = std::max<std::size_t>(1, n / buckets);
    for (std::size_t b = 0; b < n; b += per) {
      const std::size_t e = std::min(n, b + per);
      std::size_t lo = b, hi = b;
      for (std::size_t i = b; i < e; ++i) {
        if (v[i] < v[lo]) lo = i;
        if (v[i] > v[hi]) hi = i;
      }
      for (const std::size_t i : {std::min(lo, hi), std::max(lo, hi)}) {
        pts += Fmt("%.1f", x(s.t[i])) + "," + Fmt("%.1f", y(v[i])) + " ";
        if (lo == hi) break;
      }
    }
    return std::string("<polyline fill=\"none\" stroke=\"") + colour +
           "\" stroke-width=\"1.3\" points=\"" + pts + "\"/>\n";
  };
  std::string svg = "<svg viewBox=\"0 0 " + Fmt("%.0f", kW) + " " + Fmt("%.0f", kH) +
                    "\" xmlns=\"http://www.w3.org/2000/svg\" role=\"img\" "
                    "aria-label=\"force against time\">\n";
  // Grid and axes: every 10 N, and about eight time ticks.
  for (double f = 0; f <= fmax + 1e-9; f += 10) {
    svg += "<line x1=\"" + Fmt("%.1f", kL) + "\" x2=\"" + Fmt("%.1f", kW - kR) + "\" y1=\"" +
           Fmt("%.1f", y(f)) + "\" y2=\"" + Fmt("%.1f", y(f)) + "\" stroke=\"#eef0f4\"/>";
    svg += "<text x=\"" + Fmt("%.1f", kL - 6) + "\" y=\"" + Fmt("%.1f", y(f) + 4) +
           "\" font-size=\"11\" text-anchor=\"end\" fill=\"#536071\">" + Fmt("%.0f", f) +
           "</text>\n";
  }
  // Time ticks at 1, 2 or 5 times a power of ten, about eight of them.
  const double raw = (t1 - t0) / 8.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double ratio = raw / magnitude;
  const double step = magnitude * (ratio > 5 ? 10 : ratio > 2 ? 5 : ratio > 1 ? 2 : 1);
  for (double t = std::ceil(t0 / step) * step; t <= t1 + 1e-9; t += step) {
    svg += "<text x=\"" + Fmt("%.1f", x(t)) + "\" y=\"" + Fmt("%.1f", kH - kB + 16) +
           "\" font-size=\"11\" text-anchor=\"middle\" fill=\"#536071\">" + Fmt("%.0f", t) +
           "</text>";
  }
  svg += "<text x=\"" + Fmt("%.1f", (kL + kW) / 2) + "\" y=\"" + Fmt("%.1f", kH - 4) +
         "\" font-size=\"11\" text-anchor=\"middle\" fill=\"#536071\">time [s]</text>";
  svg += "<text x=\"12\" y=\"" + Fmt("%.1f", kH / 2) +
         "\" font-size=\"11\" fill=\"#536071\" transform=\"rotate(-90 12 " + Fmt("%.1f", kH / 2) +
         ")\" text-anchor=\"middle\">force [N]</text>\n";
  for (const auto& [f, colour, label] : {std::tuple{potential_n, "#d08a00", "potential snag"},
                                         std::tuple{hazardous_n, "#c62828", "hazardous"}}) {
    svg += "<line x1=\"" + Fmt("%.1f", kL) + "\" x2=\"" + Fmt("%.1f", kW - kR) + "\" y1=\"" +
           Fmt("%.1f", y(f)) + "\" y2=\"" + Fmt("%.1f", y(f)) + "\" stroke=\"" + colour +
           "\" stroke-dasharray=\"5 4\"/><text x=\"" + Fmt("%.1f", kW - kR - 4) + "\" y=\"" +
           Fmt("%.1f", y(f) - 4) + "\" font-size=\"11\" text-anchor=\"end\" fill=\"" + colour +
           "\">" + label + " " + Fmt("%.0f", f) + " N</text>\n";
  }
  for (const Mark& m : marks) {
    if (m.time_s < t0 || m.time_s > t1) continue;
    svg += "<line x1=\"" + Fmt("%.1f", x(m.time_s)) + "\" x2=\"" + Fmt("%.1f", x(m.time_s)) +
           "\" y1=\"" + Fmt("%.1f", kT) + "\" y2=\"" + Fmt("%.1f", kH - kB) +
           "\" stroke=\"#8a94a6\" stroke-width=\"0.8\"><title>" + HtmlEscape(m.label) +
           "</title></line>\n";
  }
  svg += line(s.person, "#7a4bc4");
  svg += line(s.force, "#1f5fbf");
  svg += "<text x=\"" + Fmt("%.1f", kL + 8) + "\" y=\"" + Fmt("%.1f", kT + 12) +
         "\" font-size=\"11\" fill=\"#1f5fbf\">force read by the controller</text>";
  svg += "<text x=\"" + Fmt("%.1f", kL + 8) + "\" y=\"" + Fmt("%.1f", kT + 26) +
         "\" font-size=\"11\" fill=\"#7a4bc4\">force on the person (all regions)</text>\n";
  svg += "</svg>\n";
  return svg;
}

// Events worth a mark on the plot (the rest are in the log beside it).
bool Marked(const std::string& type) {
  static const char* const kTypes[] = {
      "snag_started",  "snag_escalated", "snag_resolved", "recovery_attempt",  "recovery_timeout",
      "abort_started", "robot_stopped",  "speed_changed", "property_violated", "sensor_fault"};
  return std::find(std::begin(kTypes), std::end(kTypes), type) != std::end(kTypes);
}

std::string JsonScalar(const nlohmann::json& v) {
  if (v.is_number_float()) return Fmt("%.4g", v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "-";
  return v.dump();
}

std::string FilesList(const std::vector<std::string>& files) {
  std::string out = "<ul class=\"files\">\n";
  for (const std::string& f : files) {
    out += "<li><a href=\"" + Href(f) + "\">" + HtmlEscape(f) + "</a></li>\n";
  }
  return out + "</ul>\n";
}

struct TrialRow {
  std::string set, id, outcome, page;
  nlohmann::json summary = nlohmann::json::object();
  bool verified = true;
  bool has_verdict = false;
};

// One trial's page; returns its row for the run's index.
TrialRow WriteTrialPage(const fs::path& trial_dir, HtmlReportStats* stats) {
  TrialRow row;
  row.set = trial_dir.parent_path().filename().string();
  row.id = trial_dir.filename().string();
  row.page = row.set + "/" + row.id + "/index.html";
  row.summary = nlohmann::json::parse(ReadFileText(trial_dir / "summary.json"), nullptr, false);
  if (row.summary.is_discarded() || !row.summary.is_object())
    row.summary = nlohmann::json::object();
  row.outcome = row.summary.value("outcome", std::string("unknown"));
  if (fs::exists(trial_dir / "verification.json")) {
    const auto v =
        nlohmann::json::parse(ReadFileText(trial_dir / "verification.json"), nullptr, false);
    if (v.is_object() && v.contains("holds")) {
      row.has_verdict = true;
      row.verified = v["holds"].is_boolean() && v["holds"].get<bool>();
    }
  }
  // The thresholds the trial ran with, from its resolved scenario when it says.
  double potential_n = 15.0, hazardous_n = 35.0;
  if (fs::exists(trial_dir / "scenario.resolved.yaml")) {
    const std::string yaml = ReadFileText(trial_dir / "scenario.resolved.yaml");
    for (const auto& [key, value] :
         {std::pair{"potential_snag_n:", &potential_n}, std::pair{"hazardous_n:", &hazardous_n}}) {
      const auto at = yaml.find(key);
      if (at != std::string::npos) {
        const double v = std::strtod(yaml.c_str() + at + std::strlen(key), nullptr);
        if (std::isfinite(v) && v > 0.0) *value = v;
      }
    }
  }
  std::vector<Mark> marks;
  std::string chat;
  if (fs::exists(trial_dir / "events.jsonl")) {
    std::istringstream lines(ReadFileText(trial_dir / "events.jsonl"));
    std::string line;
    while (std::getline(lines, line)) {
      const auto e = nlohmann::json::parse(line, nullptr, false);
      if (!e.is_object()) continue;
      const std::string type = e.value("type", std::string());
      const double t = e.value("time_s", 0.0);
      if (type == "chat") {
        const std::string who = e.value("speaker", std::string());
        chat += "<p class=\"" + std::string(who == "robot" ? "robot" : "person") + "\">[" +
                Fmt("%.1f", t) + " s] <b>" + HtmlEscape(who) + ":</b> " +
                HtmlEscape(e.value("text", std::string())) + "</p>\n";
      } else if (Marked(type)) {
        marks.push_back({t, Fmt("%.2f s: ", t) + e.value("text", type)});
      }
    }
  }
  std::string body = "<h1>" + HtmlEscape(row.set) + " / " + HtmlEscape(row.id) + "</h1>\n";
  body += "<p>Outcome <b>" + HtmlEscape(row.outcome) + "</b>";
  if (row.summary.contains("duration_s"))
    body += " after " + JsonScalar(row.summary["duration_s"]) + " s";
  if (row.has_verdict) {
    body += row.verified
                ? "; every safety property holds"
                : "; <b class=\"fail\">a safety property is violated</b> (verification.json)";
  }
  body += ".</p>\n<h2>Force and events</h2>\n<div class=\"grid\"><div>";
  body += ForcePlot(ReadSeries(trial_dir / "timeseries.csv"), potential_n, hazardous_n, marks);
  body += "</div><pre class=\"log\">" +
          (fs::exists(trial_dir / "events.log") ? HtmlEscape(ReadFileText(trial_dir / "events.log"))
                                                : std::string("(no events.log)")) +
          "</pre></div>\n";
  if (!chat.empty()) body += "<h2>Conversation</h2>\n<div class=\"chat\">" + chat + "</div>\n";
  const std::vector<std::string> files = FilesUnder(trial_dir, true);
  std::string videos, stills;
  for (const std::string& f : files) {
    if (f.ends_with(".mp4") || f.ends_with(".webm")) {
      videos += "<video controls preload=\"metadata\" src=\"" + Href(f) + "\"></video>\n";
      ++stats->videos;
    } else if (f.ends_with(".png") && f.rfind("stills/", 0) == 0) {
      stills += "<figure><img loading=\"lazy\" src=\"" + Href(f) + "\" alt=\"" + HtmlEscape(f) +
                "\"><figcaption>" + HtmlEscape(f.substr(7)) + "</figcaption></figure>\n";
      ++stats->images;
    }
  }
  if (!videos.empty()) body += "<h2>Video</h2>\n" + videos;
  if (!stills.empty()) body += "<h2>Stills</h2>\n<div class=\"gallery\">" + stills + "</div>\n";
  body += "<h2>Summary</h2>\n<table class=\"kv\">\n";
  for (const auto& [key, value] : row.summary.items()) {
    body += "<tr><th>" + HtmlEscape(key) + "</th><td>";
    if (value.is_array()) {
      std::string joined;
      for (const auto& v : value) joined += (joined.empty() ? "" : ", ") + JsonScalar(v);
      body += HtmlEscape(joined);
    } else {
      body += HtmlEscape(JsonScalar(value));
    }
    body += "</td></tr>\n";
  }
  body += "</table>\n<h2>Files</h2>\n" + FilesList(files);
  WriteFileAtomic(trial_dir / "index.html",
                  Page(row.set + "/" + row.id + " - rad", "../../index.html", body));
  ++stats->trial_pages;
  return row;
}

// A Markdown file of the run as a section: its title one level down.
std::string Section(const fs::path& dir, const char* file, const char* fallback_title) {
  if (!fs::exists(dir / file)) return "";
  std::string html = MarkdownToHtml(ReadFileText(dir / file));
  if (html.rfind("<h1>", 0) == 0) {
    const std::size_t end = html.find("</h1>");
    html = "<h2>" + html.substr(4, end - 4) + "</h2>" + html.substr(end + 5);
  } else {
    html = "<h2>" + std::string(fallback_title) + "</h2>\n" + html;
  }
  return html + "<p><a href=\"" + Href(file) + "\">" + file + "</a></p>\n";
}

}  // namespace

std::string HtmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string MarkdownToHtml(std::string_view markdown) {
  std::vector<std::string_view> lines;
  for (std::size_t b = 0; b <= markdown.size();) {
    std::size_t e = markdown.find('\n', b);
    if (e == std::string_view::npos) e = markdown.size();
    std::string_view l = markdown.substr(b, e - b);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    lines.push_back(l);
    b = e + 1;
  }
  std::string out;
  std::string paragraph;
  const auto flush = [&] {
    if (!paragraph.empty()) out += "<p>" + Inline(paragraph) + "</p>\n";
    paragraph.clear();
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view l = lines[i];
    if (l.empty()) {
      flush();
      continue;
    }
    if (l[0] == '#') {
      flush();
      const std::size_t level = std::min<std::size_t>(l.find_first_not_of('#'), 6);
      const std::string tag = "h" + std::to_string(level == std::string_view::npos ? 1 : level);
      std::string_view text = l.substr(std::min(l.size(), level));
      while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
      out += "<" + tag + ">";
      out += Inline(text);
      out += "</" + tag + ">\n";
      continue;
    }
    if (l[0] == '|' && i + 1 < lines.size() && IsSeparatorRow(lines[i + 1])) {
      flush();
      out += "<table>\n<thead><tr>";
      for (const std::string& c : SplitRow(l)) out += Cell("th", c);
      out += "</tr></thead>\n<tbody>\n";
      for (i += 2; i < lines.size() && !lines[i].empty() && lines[i][0] == '|'; ++i) {
        out += "<tr>";
        for (const std::string& c : SplitRow(lines[i])) out += Cell("td", c);
        out += "</tr>\n";
      }
      out += "</tbody></table>\n";
      --i;
      continue;
    }
    if (l.size() > 1 && (l[0] == '-' || l[0] == '*') && l[1] == ' ') {
      flush();
      out += "<ul>\n";
      for (; i < lines.size() && lines[i].size() > 1 &&
             (lines[i][0] == '-' || lines[i][0] == '*') && lines[i][1] == ' ';
           ++i) {
        std::string item(lines[i].substr(2));
        // Continuation lines, indented, belong to the item.
        while (i + 1 < lines.size() && lines[i + 1].size() > 2 && lines[i + 1][0] == ' ') {
          std::string_view more = lines[++i];
          while (!more.empty() && more.front() == ' ') more.remove_prefix(1);
          item += " " + std::string(more);
        }
        out += "<li>" + Inline(item) + "</li>\n";
      }
      out += "</ul>\n";
      --i;
      continue;
    }
    if (!paragraph.empty()) paragraph += ' ';
    paragraph += l;
  }
  flush();
  return out;
}

HtmlReportStats WriteHtmlReport(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw std::runtime_error(dir.string() + ": not a folder");
  HtmlReportStats stats;
  const bool study = fs::exists(dir / "study.json");
  // Titled by what it holds, not by the folder: the same results give the same bytes anywhere.
  std::string body;
  // The trials (not a study's: too many): SET/TRIAL folders with a summary, in order.
  std::string trials_html;
  if (!study) {
    std::vector<fs::path> trials;
    for (const auto& set : fs::directory_iterator(dir)) {
      if (!set.is_directory()) continue;
      for (const auto& trial : fs::directory_iterator(set.path())) {
        if (trial.is_directory() && fs::exists(trial.path() / "summary.json")) {
          trials.push_back(trial.path());
        }
      }
    }
    std::sort(trials.begin(), trials.end());
    std::map<std::string, std::vector<TrialRow>> by_set;
    std::vector<std::string> set_order;
    std::map<std::string, int> outcomes;
    int violating = 0;
    for (const fs::path& t : trials) {
      TrialRow row = WriteTrialPage(t, &stats);
      ++outcomes[row.outcome];
      violating += row.has_verdict && !row.verified ? 1 : 0;
      if (by_set.find(row.set) == by_set.end()) set_order.push_back(row.set);
      by_set[row.set].push_back(std::move(row));
    }
    std::string names;
    for (const std::string& set : set_order) names += (names.empty() ? "" : ", ") + set;
    body += "<h1>rad run: " + HtmlEscape(names.empty() ? "no trials" : names) + "</h1>\n";
    if (!trials.empty()) {
      std::string glance = std::to_string(trials.size()) + " trial(s) in " +
                           std::to_string(set_order.size()) + " set(s): ";
      bool first = true;
      for (const auto& [outcome, n] : outcomes) {
        glance += (first ? "" : ", ") + std::to_string(n) + " " + outcome;
        first = false;
      }
      glance += violating == 0 ? "; every safety property holds in every trial."
                               : "; " + std::to_string(violating) +
                                     " trial(s) violate a safety property (Verification).";
      body += "<p class=\"tally\">" + HtmlEscape(glance) + "</p>\n";
      trials_html += "<h2>Trials</h2>\n";
    }
    for (const std::string& set : set_order) {
      trials_html += "<h3>" + HtmlEscape(set) +
                     "</h3>\n<table>\n<thead><tr><th>Trial</th><th>Outcome</th><th>Duration (s)"
                     "</th><th>Snags</th><th>Escalated</th><th>Person peak (N)</th><th>Safety "
                     "properties</th></tr></thead>\n<tbody>\n";
      for (const TrialRow& r : by_set[set]) {
        const auto get = [&](const char* key) {
          return r.summary.contains(key) ? HtmlEscape(JsonScalar(r.summary[key]))
                                         : std::string("-");
        };
        double peak = -1.0;
        for (const auto& [key, value] : r.summary.items()) {
          if (key.rfind("person_", 0) == 0 && key.ends_with("_peak_n") && value.is_number()) {
            peak = std::max(peak, value.get<double>());
          }
        }
        const char* verdict = !r.has_verdict ? "<td>-</td>"
                              : r.verified   ? "<td class=\"pass\">pass</td>"
                                             : "<td class=\"fail\">FAIL</td>";
        trials_html += "<tr><td><a href=\"" + Href(r.page) + "\">" + HtmlEscape(r.id) +
                       "</a></td><td class=\"" + HtmlEscape(r.outcome) + "\">" +
                       HtmlEscape(r.outcome) + "</td><td>" + get("duration_s") + "</td><td>" +
                       get("snags") + "</td><td>" + get("escalated_snags") + "</td><td>" +
                       (peak >= 0 ? Fmt("%.1f", peak) : "-") + "</td>" + verdict + "</tr>\n";
      }
      trials_html += "</tbody></table>\n";
    }
  }

  // Plots: a paper replay's representative trials, a study's figures (not a trial's stills).
  std::string plots;
  for (const std::string& f : FilesUnder(dir, true)) {
    if (!f.ends_with(".png") || std::count(f.begin(), f.end(), '/') > 1) continue;
    plots += "<figure><img class=\"plot\" src=\"" + Href(f) + "\" alt=\"" + HtmlEscape(f) +
             "\"><figcaption>" + HtmlEscape(f) + "</figcaption></figure>\n";
    ++stats.images;
  }
  if (study) {
    const auto spec = nlohmann::json::parse(ReadFileText(dir / "study.json"), nullptr, false);
    const std::string name = spec.is_object() && spec.contains("study") && spec["study"].is_string()
                                 ? spec["study"].get<std::string>()
                                 : std::string("study");
    body += "<h1>rad study: " + HtmlEscape(name) + "</h1>\n";
    const std::string report = Section(dir, "report.md", "Report");
    body += report;
    // The report shows its own figures; other plots get a section.
    if (!plots.empty() && report.find("<img") == std::string::npos) {
      body += "<h2>Plots</h2>\n" + plots;
    }
    // Each arm's folder of trials (a trial's own files, no page).
    std::vector<std::string> arms;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.is_directory() && e.path().filename() != "plots") {
        arms.push_back(e.path().filename().string() + "/");
      }
    }
    std::sort(arms.begin(), arms.end());
    if (!arms.empty()) body += "<h2>Arms</h2>\n" + FilesList(arms);
  } else {
    body += trials_html;
    body += Section(dir, "comparison.md", "Comparison with the paper");
    if (!plots.empty()) body += "<h2>Plots</h2>\n" + plots;
    body += Section(dir, "tables.md", "Tables");
    body += Section(dir, "verification.md", "Verification");
  }
  body += "<h2>Files</h2>\n" + FilesList(FilesUnder(dir, false));
  WriteFileAtomic(dir / "index.html", Page(study ? "rad study" : "rad run", "", body));
  return stats;
}

}  // namespace rad::scenarios
