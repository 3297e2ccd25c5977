#pragma once
/// \file html.h
/// HTML for the static pages furrow writes (results/<suite>/index.html). Every string that
/// reaches a page goes through these functions, because task, method and suite names and an
/// external method's words come from files that may be hostile.

#include <string>

namespace furrow::io {

/// `text` with & < > " ' as character references: safe as element text and as a quoted
/// attribute value.
std::string html_escape(const std::string& text);

/// JSON text made safe inside <script type="application/json">: every < > & as \u003c \u003e
/// \u0026 (still the same JSON, but no "</script>" or "<!--" can appear).
std::string json_for_script(const std::string& json);

/// Whether `url` may be a link or image source in a page opened from disk: a relative path of
/// plain segments (no scheme such as "javascript:", no leading '/', no "..", no backslash).
bool is_relative_link(const std::string& url);

/// The Markdown furrow's report.md is written in, as HTML: ATX headings (#..####), paragraphs,
/// "- " lists, pipe tables (a header row, a |---| row, body rows), and inline **bold**, `code`,
/// [text](link) and ![alt](image). Everything else is text. Every text is escaped; a link or
/// image whose target is not is_relative_link stays text.
std::string markdown_to_html(const std::string& markdown);

}  // namespace furrow::io
