// HTML for furrow's static pages: escaping, and report.md's Markdown as HTML (html.h).
#include "furrow/io/html.h"

#include <sstream>
#include <vector>

namespace furrow::io {
namespace {

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

/// "[text](target)" starting at s[at] == '[': sets text and target and returns the index after
/// ')', or npos when it is not one.
size_t bracket_link(const std::string& s, size_t at, std::string& text, std::string& target) {
  const size_t close = s.find("](", at + 1);
  if (close == std::string::npos) return std::string::npos;
  const size_t end = s.find(')', close + 2);
  if (end == std::string::npos) return std::string::npos;
  text = s.substr(at + 1, close - at - 1);
  target = s.substr(close + 2, end - close - 2);
  return end + 1;
}

std::string inline_html(const std::string& s) {
  std::string out;
  size_t i = 0;
  while (i < s.size()) {
    std::string text, target;
    if (s[i] == '`') {
      const size_t end = s.find('`', i + 1);
      if (end != std::string::npos) {
        out += "<code>" + html_escape(s.substr(i + 1, end - i - 1)) + "</code>";
        i = end + 1;
        continue;
      }
    } else if (s.compare(i, 2, "**") == 0) {
      const size_t end = s.find("**", i + 2);
      if (end != std::string::npos && end > i + 2) {
        out += "<strong>" + inline_html(s.substr(i + 2, end - i - 2)) + "</strong>";
        i = end + 2;
        continue;
      }
    } else if (s.compare(i, 2, "![") == 0) {
      const size_t end = bracket_link(s, i + 1, text, target);
      if (end != std::string::npos && is_relative_link(target)) {
        out += "<img src=\"" + html_escape(target) + "\" alt=\"" + html_escape(text) + "\" loading=\"lazy\">";
        i = end;
        continue;
      }
    } else if (s[i] == '[') {
      const size_t end = bracket_link(s, i, text, target);
      if (end != std::string::npos && is_relative_link(target)) {
        out += "<a href=\"" + html_escape(target) + "\">" + inline_html(text) + "</a>";
        i = end;
        continue;
      }
    }
    out += html_escape(std::string(1, s[i]));
    ++i;
  }
  return out;
}

/// The cells of a pipe-table row "| a | b |".
std::vector<std::string> cells(const std::string& line) {
  std::string body = trim(line);
  if (starts_with(body, "|")) body.erase(0, 1);
  if (!body.empty() && body.back() == '|') body.pop_back();
  std::vector<std::string> out;
  std::stringstream ss(body);
  std::string cell;
  while (std::getline(ss, cell, '|')) out.push_back(trim(cell));
  return out;
}

bool is_rule_row(const std::string& line) {
  for (const std::string& c : cells(line)) {
    if (c.empty() || c.find_first_not_of("-:") != std::string::npos) return false;
  }
  return true;
}

}  // namespace

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string json_for_script(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '<') out += "\\u003c";
    else if (c == '>') out += "\\u003e";
    else if (c == '&') out += "\\u0026";
    else out += c;
  }
  return out;
}

bool is_relative_link(const std::string& url) {
  if (url.empty() || url.front() == '/' || url.find('\\') != std::string::npos ||
      url.find(':') != std::string::npos) {
    return false;
  }
  std::stringstream ss(url);
  std::string segment;
  while (std::getline(ss, segment, '/')) {
    if (segment == "..") return false;
    for (const char c : segment) {
      if (static_cast<unsigned char>(c) < 0x20 || c == '"' || c == '<' || c == '>') return false;
    }
  }
  return true;
}

std::string markdown_to_html(const std::string& markdown) {
  std::vector<std::string> lines;
  {
    std::stringstream ss(markdown);
    std::string line;
    while (std::getline(ss, line)) lines.push_back(line);
  }
  std::string out, paragraph;
  const auto end_paragraph = [&] {
    if (!paragraph.empty()) out += "<p>" + inline_html(paragraph) + "</p>\n";
    paragraph.clear();
  };
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string line = trim(lines[i]);
    int level = 0;
    while (level < 4 && level < static_cast<int>(line.size()) && line[size_t(level)] == '#') ++level;
    if (line.empty()) {
      end_paragraph();
    } else if (level > 0 && line.size() > size_t(level) && line[size_t(level)] == ' ') {
      end_paragraph();
      const std::string h = "h" + std::to_string(level);
      out += "<" + h + ">" + inline_html(line.substr(size_t(level) + 1)) + "</" + h + ">\n";
    } else if (starts_with(line, "- ")) {
      end_paragraph();
      out += "<ul>\n";
      for (; i < lines.size() && starts_with(trim(lines[i]), "- "); ++i) {
        out += "<li>" + inline_html(trim(lines[i]).substr(2)) + "</li>\n";
      }
      out += "</ul>\n";
      --i;
    } else if (starts_with(line, "|") && i + 1 < lines.size() && is_rule_row(lines[i + 1])) {
      end_paragraph();
      out += "<table>\n<thead><tr>";
      for (const std::string& c : cells(line)) out += "<th>" + inline_html(c) + "</th>";
      out += "</tr></thead>\n<tbody>\n";
      for (i += 2; i < lines.size() && starts_with(trim(lines[i]), "|"); ++i) {
        out += "<tr>";
        for (const std::string& c : cells(lines[i])) out += "<td>" + inline_html(c) + "</td>";
        out += "</tr>\n";
      }
      out += "</tbody>\n</table>\n";
      --i;
    } else {
      paragraph += (paragraph.empty() ? "" : " ") + line;
    }
  }
  end_paragraph();
  return out;
}

}  // namespace furrow::io
