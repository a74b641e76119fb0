// The report to look at: DIR/index.html for a run, a paper replay or a study, and a page per
// trial (DIR/SET/TRIAL/index.html) with the force plot beside the event log, the conversation,
// the stills and the video. Built only from the files the run wrote (so `rad report DIR` can
// rebuild it), self-contained (inline CSS and SVG, a few lines of script, no network) and
// deterministic (no dates: a rerun with the same results writes the same bytes).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace rad::scenarios {

struct HtmlReportStats {
  int trial_pages = 0;  // SET/TRIAL/index.html written
  int images = 0;       // plots and stills shown
  int videos = 0;       // videos shown
};

// Writes the report of the run folder `dir`. A study (study.json in `dir`) gets its index only:
// its trials are too many for a page each. @throws std::runtime_error naming the file it cannot
// read or write.
HtmlReportStats WriteHtmlReport(const std::filesystem::path& dir);

// rad's Markdown (headings, tables, bullet lists, paragraphs, `code`, **bold**, [text](link))
// as HTML, escaped. Table cells that read "pass" or "FAIL" get the classes pass and fail.
std::string MarkdownToHtml(std::string_view markdown);

// `text` with &, <, >, " and ' escaped for HTML.
std::string HtmlEscape(std::string_view text);

}  // namespace rad::scenarios
