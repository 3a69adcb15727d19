#include "base/xml_scan.h"

#include <cctype>
#include <vector>

namespace sx3d {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// An XML name as tags use it (ASCII letters, digits, _ : - ., and any non-ASCII byte).
bool is_xml_name(std::string_view s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-' || s[0] == '.')
    return false;
  for (char ch : s) {
    auto u = static_cast<unsigned char>(ch);
    if (!(std::isalnum(u) || ch == '_' || ch == ':' || ch == '-' || ch == '.' || u >= 0x80))
      return false;
  }
  return true;
}

std::string line_col(std::string_view src, size_t off) {
  size_t line = 1, start = 0;
  for (size_t k = 0; k < off && k < src.size(); ++k)
    if (src[k] == '\n') ++line, start = k + 1;
  return "line " + std::to_string(line) + ", column " + std::to_string(off - start + 1);
}

}  // namespace

std::optional<XmlProblem> scan_xml(std::string_view src,
                                   const std::function<bool(const XmlTag&)>& on_tag) {
  size_t i = 0, n = src.size();
  while (i < n) {
    size_t lt = src.find('<', i);
    if (lt == std::string_view::npos) break;
    std::string_view rest = src.substr(lt);
    auto skip_to = [&](std::string_view end, const char* what) -> std::optional<XmlProblem> {
      size_t k = src.find(end, lt);
      if (k == std::string_view::npos)
        return XmlProblem{lt, std::string(what) + " not closed by '" + std::string(end) + "'"};
      i = k + end.size();
      return std::nullopt;
    };
    std::optional<XmlProblem> p;
    if (rest.rfind("<!--", 0) == 0) {
      p = skip_to("-->", "a comment (<!--)");
    } else if (rest.rfind("<![CDATA[", 0) == 0) {
      p = skip_to("]]>", "a CDATA section");
    } else if (rest.rfind("<?", 0) == 0) {
      p = skip_to("?>", "a processing instruction (<?)");
    } else if (rest.rfind("<!", 0) == 0) {
      // A declaration; a DOCTYPE's internal subset in brackets may hold '>' and quotes.
      int brackets = 0;
      char quote = 0;
      size_t k = lt + 2;
      for (; k < n; ++k) {
        char c = src[k];
        if (quote) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '[') {
          ++brackets;
        } else if (c == ']') {
          --brackets;
        } else if (c == '>' && brackets <= 0) {
          break;
        }
      }
      if (k >= n) return XmlProblem{lt, "a declaration (<!) not closed by '>'"};
      i = k + 1;
    } else {
      // An XML name after the '<' (or '</'), or it is a '<' in text ("if (a<b)").
      bool end_tag = lt + 1 < n && src[lt + 1] == '/';
      size_t name_begin = lt + (end_tag ? 2 : 1), name_end = name_begin;
      while (name_end < n && !is_space(src[name_end]) && src[name_end] != '>' &&
             src[name_end] != '/')
        ++name_end;
      std::string_view name = src.substr(name_begin, name_end - name_begin);
      if (!is_xml_name(name))
        return XmlProblem{lt,
                          "a '<' that starts no tag (in text write &lt;, or put code in "
                          "CDATA)"};
      std::string tag = std::string("the tag <") + (end_tag ? "/" : "") + std::string(name);
      char quote = 0;
      size_t k = name_end;
      for (; k < n && (quote || src[k] != '>'); ++k) {
        if (!quote && src[k] == '<') return XmlProblem{lt, tag + " is not closed by '>'"};
        if (quote ? src[k] == quote : (src[k] == '"' || src[k] == '\'')) quote = quote ? 0 : src[k];
      }
      if (k >= n)
        return XmlProblem{lt, tag + (quote ? " has a quoted value not closed by its quote"
                                           : " is not closed by '>'")};
      i = k + 1;
      XmlTag::Kind kind = end_tag             ? XmlTag::kEnd
                          : src[k - 1] == '/' ? XmlTag::kEmpty
                                              : XmlTag::kStart;
      if (!on_tag(XmlTag{kind, name, lt, i})) return std::nullopt;
    }
    if (p) return p;
  }
  return std::nullopt;
}

std::optional<XmlProblem> find_xml_problem(std::string_view src) {
  struct Open {
    std::string_view name;
    size_t at;
  };
  std::vector<Open> open;
  std::optional<XmlProblem> nesting;
  std::optional<XmlProblem> markup = scan_xml(src, [&](const XmlTag& t) {
    if (t.kind == XmlTag::kStart) {
      open.push_back({t.name, t.begin});
    } else if (t.kind == XmlTag::kEnd) {
      if (open.empty()) {
        nesting = XmlProblem{t.begin, "</" + std::string(t.name) + "> closes no open element"};
      } else if (open.back().name != t.name) {
        nesting = XmlProblem{t.begin, "</" + std::string(t.name) + "> where </" +
                                          std::string(open.back().name) + "> was expected (<" +
                                          std::string(open.back().name) + "> opened at " +
                                          line_col(src, open.back().at) + ")"};
      } else {
        open.pop_back();
      }
    }
    return !nesting;
  });
  if (markup) return markup;
  if (nesting) return nesting;
  if (!open.empty())
    return XmlProblem{src.size(), "the text ends inside <" + std::string(open.back().name) +
                                      "> (opened at " + line_col(src, open.back().at) +
                                      "): the file is cut short, or an end tag is missing"};
  return std::nullopt;
}

}  // namespace sx3d
