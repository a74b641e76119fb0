#include "rad/scenarios/html_report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rad::scenarios {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void Write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

TEST(HtmlReport, EscapesMarkupAndQuotes) {
  EXPECT_EQ(HtmlEscape("<a href=\"x\">Tom & 'Jerry'</a>"),
            "&lt;a href=&quot;x&quot;&gt;Tom &amp; &#39;Jerry&#39;&lt;/a&gt;");
}

TEST(HtmlReport, MarkdownTablesHeadingsListsAndInline) {
  const std::string html = MarkdownToHtml(
      "# Title\n\nSome **bold** and `code <x>` text\nwrapped.\n\n| A | B |\n|---|---|\n"
      "| pass | FAIL |\n| 1 \\| 2 | <script> |\n\n- one\n  more\n- two [link](b.md)\n\n"
      "![a plot](plots/x.png) ![no](http://e/x.png)\n");
  EXPECT_NE(html.find("<h1>Title</h1>"), std::string::npos) << html;
  EXPECT_NE(html.find("<p>Some <strong>bold</strong> and <code>code &lt;x&gt;</code> text "
                      "wrapped.</p>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<th>A</th><th>B</th>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td class=\"pass\">pass</td><td class=\"fail\">FAIL</td>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<td>1 | 2</td><td>&lt;script&gt;</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("<li>one more</li>"), std::string::npos) << html;
  EXPECT_NE(html.find("<a href=\"b.md\">link</a>"), std::string::npos) << html;
  EXPECT_NE(html.find("<img class=\"plot\" src=\"plots/x.png\" alt=\"a plot\">"), std::string::npos)
      << html;
  EXPECT_EQ(html.find("http://e/x.png\""), std::string::npos) << html;
  EXPECT_EQ(html.find("<script>"), std::string::npos);
}

TEST(HtmlReport, LinksOffTheMachineStayText) {
  const std::string html = MarkdownToHtml("[x](https://example.org) [y](javascript:alert(1))");
  EXPECT_EQ(html.find("<a "), std::string::npos) << html;
}

// A run folder as rad run writes it, with a hostile trial name, a malformed summary and a
// NaN in the time series: every page is written, escaped, and the run's index links each trial.
TEST(HtmlReport, WritesAnIndexAndAPagePerTrial) {
  const fs::path dir = fs::path(testing::TempDir()) / "html_report_run";
  fs::remove_all(dir);
  Write(dir / "tables.md", "# Tables\n\n| x | y |\n|---|---|\n| 1 | 2 |\n");
  Write(dir / "comparison.md", "# Comparison\n\n| Figure | Result |\n|---|---|\n| a | pass |\n");
  const fs::path good = dir / "set_a" / "t1";
  Write(good / "summary.json",
        R"({"outcome": "completed", "duration_s": 12.5, "snags": 2, "person_hand_peak_n": 9.5})");
  Write(good / "verification.json", R"({"holds": false})");
  Write(good / "timeseries.csv",
        "time_s,force_n,state,person_hand_force_n\n0.0,1.0,idle,0.5\n0.5,nan,idle,0\n"
        "1.0,40.0,dressing,30.0\n2.0,2.0,dressing,1.0\n");
  Write(good / "events.jsonl",
        "{\"time_s\":1.0,\"type\":\"snag_escalated\",\"text\":\"escalated\"}\n"
        "{\"time_s\":1.1,\"type\":\"chat\",\"speaker\":\"robot\",\"text\":\"<b>hi</b>\"}\n"
        "not json\n");
  Write(good / "events.log", "  1.000 s  escalated <here>\n");
  Write(good / "stills" / "still_001.png", "not really a png");
  const fs::path odd = dir / "set_a" / "t<2>";
  Write(odd / "summary.json", "{ malformed");

  const HtmlReportStats stats = WriteHtmlReport(dir);
  EXPECT_EQ(stats.trial_pages, 2);
  EXPECT_EQ(stats.images, 1);
  const std::string index = Read(dir / "index.html");
  EXPECT_NE(index.find("<a href=\"set_a/t1/index.html\">t1</a>"), std::string::npos) << index;
  EXPECT_NE(index.find("set_a/t%3C2%3E/index.html"), std::string::npos) << index;
  EXPECT_NE(index.find("t&lt;2&gt;"), std::string::npos);
  EXPECT_NE(index.find("<td class=\"fail\">FAIL</td>"), std::string::npos);  // t1's verdict
  EXPECT_NE(index.find("<td class=\"pass\">pass</td>"), std::string::npos);  // comparison
  EXPECT_NE(index.find("1 trial(s) violate a safety property"), std::string::npos) << index;
  const std::string page = Read(good / "index.html");
  EXPECT_NE(page.find("<polyline"), std::string::npos);
  EXPECT_NE(page.find("hazardous 35 N"), std::string::npos);
  EXPECT_NE(page.find("&lt;b&gt;hi&lt;/b&gt;"), std::string::npos);
  EXPECT_NE(page.find("escalated &lt;here&gt;"), std::string::npos);
  EXPECT_NE(page.find("src=\"stills/still_001.png\""), std::string::npos);
  EXPECT_EQ(page.find("nan"), std::string::npos);
  EXPECT_TRUE(fs::exists(odd / "index.html"));

  // The same results give the same bytes.
  WriteHtmlReport(dir);
  EXPECT_EQ(Read(dir / "index.html"), index);
  EXPECT_EQ(Read(good / "index.html"), page);
}

TEST(HtmlReport, AStudyGetsItsIndexOnly) {
  const fs::path dir = fs::path(testing::TempDir()) / "html_report_study";
  fs::remove_all(dir);
  Write(dir / "study.json", "{}");
  Write(dir / "report.md", "# Study\n\n## Findings\n\n- arm b beats arm a\n");
  Write(dir / "arm_a" / "t0000" / "summary.json", R"({"outcome": "completed"})");
  const HtmlReportStats stats = WriteHtmlReport(dir);
  EXPECT_EQ(stats.trial_pages, 0);
  const std::string index = Read(dir / "index.html");
  EXPECT_NE(index.find("<li>arm b beats arm a</li>"), std::string::npos) << index;
  EXPECT_FALSE(fs::exists(dir / "arm_a" / "t0000" / "index.html"));
  EXPECT_NE(index.find("<a href=\"arm_a/\">arm_a/</a>"), std::string::npos) << index;
}

TEST(HtmlReport, AMissingFolderIsAnError) {
  EXPECT_THROW(WriteHtmlReport(fs::path(testing::TempDir()) / "no_such_run"), std::runtime_error);
}

}  // namespace
}  // namespace rad::scenarios
