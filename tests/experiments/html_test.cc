// io/html.h: what reaches index.html from hostile names and from report.md.
#include "furrow/io/html.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace furrow::io {
namespace {

TEST(Html, EscapesEveryMarkupCharacter) {
  EXPECT_EQ(html_escape("<a href=\"x\" onclick='y'>&</a>"),
            "&lt;a href=&quot;x&quot; onclick=&#39;y&#39;&gt;&amp;&lt;/a&gt;");
  EXPECT_EQ(html_escape("plain text 1.5 ± 0.2"), "plain text 1.5 ± 0.2");
}

TEST(Html, JsonInAScriptCannotCloseItAndStaysTheSameJson) {
  const nlohmann::json j = {{"method", "</script><script>alert(1)</script><!--"}, {"a&b", 1}};
  const std::string safe = json_for_script(j.dump());
  EXPECT_EQ(safe.find('<'), std::string::npos);
  EXPECT_EQ(safe.find('>'), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(safe), j);
}

TEST(Html, OnlyPlainRelativePathsAreLinks) {
  for (const char* ok : {"plots/fig9.png", "renders/index.md", "renders/seeding/proposed-2/0/contact_sheet.png"}) {
    EXPECT_TRUE(is_relative_link(ok)) << ok;
  }
  for (const char* bad : {"", "javascript:alert(1)", "JAVASCRIPT:x", "/etc/passwd", "//evil.example/x.png",
                          "../../secret.png", "a/../../b", "http://x", "a\\b", "a\"onerror=\"x", "data:image/png;base64,AA"}) {
    EXPECT_FALSE(is_relative_link(bad)) << bad;
  }
}

TEST(Html, ReportMarkdownBecomesHeadingsTablesListsAndImages) {
  const std::string html = markdown_to_html(
      "# furrow report: suite `quick`\n\nSome **bold** text and `code`.\nSame paragraph.\n\n"
      "| task | SR |\n|---|---|\n| digging | 67 † |\n\n- one\n- [two](renders/index.md)\n\n"
      "![Fig. 9](plots/fig9_indices.png)\n");
  EXPECT_EQ(html,
            "<h1>furrow report: suite <code>quick</code></h1>\n"
            "<p>Some <strong>bold</strong> text and <code>code</code>. Same paragraph.</p>\n"
            "<table>\n<thead><tr><th>task</th><th>SR</th></tr></thead>\n<tbody>\n"
            "<tr><td>digging</td><td>67 †</td></tr>\n</tbody>\n</table>\n"
            "<ul>\n<li>one</li>\n<li><a href=\"renders/index.md\">two</a></li>\n</ul>\n"
            "<p><img src=\"plots/fig9_indices.png\" alt=\"Fig. 9\" loading=\"lazy\"></p>\n");
}

TEST(Html, AHostileNameInTheReportIsTextAndItsLinkIsNoLink) {
  const std::string html = markdown_to_html(
      "| method |\n|---|\n| <img src=x onerror=alert(1)> |\n\n[click](javascript:alert(1)) "
      "![x](/etc/passwd) **<b>**\n");
  EXPECT_EQ(html.find("<img src=x"), std::string::npos) << html;
  EXPECT_NE(html.find("&lt;img src=x onerror=alert(1)&gt;"), std::string::npos) << html;
  EXPECT_EQ(html.find("href"), std::string::npos) << html;
  EXPECT_EQ(html.find("<img"), std::string::npos) << html;
  EXPECT_NE(html.find("<strong>&lt;b&gt;</strong>"), std::string::npos) << html;
}

}  // namespace
}  // namespace furrow::io
