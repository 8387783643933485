// The report as one self-contained HTML page (issue #15): inline CSS, every figure's SVG inlined (no <img src>), no
// script and no external resource, so the file opens in any browser on its own and can be mailed as it is.
#include <algorithm>
#include <iterator>
#include <sstream>
#include <string_view>

#include "dtes/report.hpp"

namespace dtes::report {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// The inline Markdown the modules write in paragraphs: `code`, **bold**, *emphasis*. Everything else is text.
std::string inline_markup(const std::string& text) {
  const std::string s = escape(text);
  std::string out;
  bool code = false, bold = false, em = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '`') { out += code ? "</code>" : "<code>"; code = !code; continue; }
    if (!code && s.compare(i, 2, "**") == 0) { out += bold ? "</strong>" : "<strong>"; bold = !bold; ++i; continue; }
    // A lone '*' opens emphasis only before a non-space (so "2 * 3" stays text) and closes after one.
    if (!code && s[i] == '*' && ((!em && i + 1 < s.size() && s[i + 1] != ' ') || (em && i > 0 && s[i - 1] != ' '))) {
      out += em ? "</em>" : "<em>";
      em = !em;
      continue;
    }
    out += s[i];
  }
  if (code) out += "</code>";
  if (bold) out += "</strong>";
  if (em) out += "</em>";
  return out;
}

// A paragraph block: lines starting "- " become a list, blank lines separate paragraphs.
void paragraph(std::ostringstream& o, const std::string& text, const char* cls = nullptr) {
  std::istringstream in(text);
  std::string line, para;
  bool in_list = false;
  auto flush = [&] {
    if (!para.empty()) o << "<p" << (cls ? std::string(" class=\"") + cls + "\"" : "") << ">" << inline_markup(para) << "</p>\n";
    para.clear();
  };
  while (std::getline(in, line)) {
    if (line.rfind("- ", 0) == 0) {
      flush();
      if (!in_list) { o << "<ul>\n"; in_list = true; }
      o << "<li>" << inline_markup(line.substr(2)) << "</li>\n";
      continue;
    }
    if (in_list) { o << "</ul>\n"; in_list = false; }
    if (line.empty()) flush();
    else para += (para.empty() ? "" : " ") + line;
  }
  flush();
  if (in_list) o << "</ul>\n";
}

// An SVG file's text without its XML declaration and DOCTYPE, which may not appear inside HTML, its ids prefixed
// with `prefix` (each figure's own): an id is the whole page's, and PLplot names every figure's clip paths alike
// ("text-clipping0", the page's box), so every later figure's text was clipped by the first figure's box, a wider
// figure's legend cut off mid-word ("noise: |ρ| < 0.098 (indepen") in the HTML though whole in the SVG file.
std::string inline_svg(const std::string& svg, const std::string& prefix) {
  const auto start = svg.find("<svg");
  const std::string body = start == std::string::npos ? svg : svg.substr(start);
  std::string out;
  out.reserve(body.size() + body.size() / 50);
  static constexpr std::string_view kRefs[] = {" id=\"", "\nid=\"", "url(#", "href=\"#"};
  for (std::size_t i = 0; i < body.size();) {
    const auto ref = std::find_if(std::begin(kRefs), std::end(kRefs),
                                  [&](std::string_view r) { return body.compare(i, r.size(), r) == 0; });
    if (ref == std::end(kRefs)) {
      out += body[i++];
      continue;
    }
    out.append(*ref).append(prefix);
    i += ref->size();
  }
  return out;
}

constexpr const char* kStyle = R"(body{font-family:"DejaVu Sans",Arial,sans-serif;max-width:1150px;margin:2em auto;
padding:0 1em;color:#222;line-height:1.45}
h1{font-size:1.6em;border-bottom:2px solid #444}h2{font-size:1.3em;border-bottom:1px solid #bbb;margin-top:2em}
table{border-collapse:collapse;margin:0.5em 0 1.5em;font-size:0.9em}th,td{border:1px solid #bbb;padding:3px 7px;
text-align:left;vertical-align:top}th{background:#eee}caption{caption-side:top;text-align:left;font-style:italic;
padding-bottom:4px}
figure{margin:1em 0 2em}figure svg{width:100%;height:auto;border:1px solid #ddd}figcaption{font-style:italic}
.note{background:#f6f6f0;border-left:4px solid #bba;padding:4px 10px}
.warnings{background:#fff3e0;border:1px solid #e0a050;padding:4px 14px}
code{background:#f0f0f0;padding:0 3px}
td.pass{background:#e3f2e1;font-weight:bold}td.fail{background:#fbe3e1;font-weight:bold}
td.marginal{background:#fff3d6;font-weight:bold})";

// A cell that is a verdict alone (PASS, FAIL; a deployment's nominal, marginal, fails…) is shaded, so that a
// compliance matrix reads at a glance; the word stays, for print and for readers who do not see the colour.
std::string verdict_cell(const std::string& c) {
  if (c == "PASS" || c == "nominal") return "<td class=\"pass\">";
  if (c == "FAIL" || c.rfind("fails", 0) == 0) return "<td class=\"fail\">";
  if (c == "marginal" || c.rfind("marginal:", 0) == 0) return "<td class=\"marginal\">";
  return "<td>";
}

}  // namespace

std::string to_html(const Document& doc, const std::function<std::string(const Figure&)>& figure_svg) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << escape(doc.title)
    << "</title>\n<style>\n" << kStyle << "\n</style>\n</head>\n<body>\n<h1>" << escape(doc.title) << "</h1>\n";
  for (const auto& p : doc.preamble) paragraph(o, p);
  if (!doc.warnings.empty()) {
    o << "<section class=\"warnings\" id=\"warnings\">\n<h2>Warnings</h2>\n<ul>\n";
    for (const auto& w : doc.warnings)
      o << "<li><strong>" << escape(w.code) << "</strong> (<code>" << escape(w.path) << "</code>): "
        << escape(w.message) << "</li>\n";
    o << "</ul>\n</section>\n";
  }
  for (const auto& s : doc.sections) {
    o << "<section>\n<h2>" << escape(s.title) << "</h2>\n";
    for (const auto& b : s.blocks) {
      if (auto* p = std::get_if<Paragraph>(&b)) paragraph(o, p->text);
      else if (auto* n = std::get_if<Note>(&b)) paragraph(o, "**Assumption.** " + n->text, "note");
      else if (auto* t = std::get_if<Table>(&b)) {
        o << "<table>\n";
        if (!t->caption.empty()) o << "<caption>" << inline_markup(t->caption) << "</caption>\n";
        o << "<tr>";
        for (const auto& h : t->header) o << "<th>" << inline_markup(h) << "</th>";
        o << "</tr>\n";
        for (const auto& r : t->rows) {
          o << "<tr>";
          for (const auto& c : r) o << verdict_cell(c) << inline_markup(c) << "</td>";
          o << "</tr>\n";
        }
        o << "</table>\n";
      } else if (auto* f = std::get_if<Figure>(&b)) {
        o << "<figure id=\"fig-" << escape(f->id) << "\">\n"
          << inline_svg(figure_svg(*f), "fig-" + escape(f->id) + "-") << "\n";
        if (!f->caption.empty()) o << "<figcaption>" << inline_markup(f->caption) << "</figcaption>\n";
        o << "</figure>\n";
      }
    }
    o << "</section>\n";
  }
  o << "</body>\n</html>\n";
  return o.str();
}

}  // namespace dtes::report
