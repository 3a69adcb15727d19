// GCC 12 reports a false -Wrestrict inside std::string concatenation (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include "slc/front/lexer.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <map>
#include <memory>
#include <set>
#include <unordered_map>

#include "base/error.h"
#include "slc/limits.h"

namespace sx3d::slc::front {
namespace {

[[noreturn]] void fail(ir::Loc loc, const std::string& message) {
  throw ParseError(SourceLocation{"", loc.line, loc.column}, message);
}

struct RawTok {
  Token tok;
  bool line_start = false;  // first token of a source line (directives)
  bool space_before = false;
  std::shared_ptr<const std::set<std::string>> hide;  // macros this token came out of
};

// Splits the whole text into tokens; comments become trivia, newlines are marked.
std::vector<RawTok> tokenize(std::string_view s, int depth_line_offset = 0) {
  std::vector<RawTok> out;
  // About one token per 2.8 characters in shader code: no regrowth (and its copy) for text.
  out.reserve(s.size() / 2 + 4);
  size_t i = 0;
  int line = 1 + depth_line_offset, col = 1;
  bool line_start = true, space = false;
  std::string comment;
  auto advance = [&](size_t n) {
    for (size_t k = 0; k < n && i < s.size(); ++k, ++i) {
      if (s[i] == '\n') {
        ++line, col = 1;
      } else {
        ++col;
      }
    }
  };
  while (i < s.size()) {
    char c = s[i];
    if (c == '\\' && i + 1 < s.size() && (s[i + 1] == '\n' || s[i + 1] == '\r')) {
      advance(s[i + 1] == '\r' && i + 2 < s.size() && s[i + 2] == '\n' ? 3 : 2);
      space = true;
      continue;
    }
    if (c == '\n') {
      advance(1);
      line_start = true;
      space = true;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      advance(1);
      space = true;
      continue;
    }
    if (c == '/' && i + 1 < s.size() && s[i + 1] == '/') {
      size_t e = i;
      while (e < s.size() && s[e] != '\n') {
        if (s[e] == '\\' && e + 1 < s.size() && s[e + 1] == '\n') ++e;
        ++e;
      }
      std::string text(s.substr(i, e - i));
      while (!text.empty() && (text.back() == '\r' || text.back() == ' ')) text.pop_back();
      comment += text + "\n";
      advance(e - i);
      space = true;
      continue;
    }
    if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
      size_t e = s.find("*/", i + 2);
      if (e == std::string_view::npos) fail({line, col}, "unterminated /* comment");
      comment += std::string(s.substr(i, e + 2 - i)) + "\n";
      advance(e + 2 - i);
      space = true;
      continue;
    }
    RawTok rt;
    rt.tok.loc = {line, col};
    rt.line_start = line_start;
    rt.space_before = space;
    line_start = false;
    space = false;
    size_t start = i;
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      while (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_')) ++i;
      rt.tok.kind = TokKind::kIdent;
    } else if (std::isdigit(static_cast<unsigned char>(c)) ||
               (c == '.' && i + 1 < s.size() &&
                std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      bool is_float = false;
      if (c == '0' && i + 1 < s.size() && (s[i + 1] == 'x' || s[i + 1] == 'X')) {
        i += 2;
        while (i < s.size() && std::isxdigit(static_cast<unsigned char>(s[i]))) ++i;
      } else {
        while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
        // HLSL swizzles a float literal: 1.xxx, 0.xxxx (the number is 1., then .xxx).
        size_t w = i + 1;
        while (w < s.size() && w - i <= 4 && s[w] != 0 && std::strchr("xyzwrgba", s[w]) != nullptr)
          ++w;
        bool swizzled =
            i < s.size() && s[i] == '.' && w > i + 1 && w - i <= 5 &&
            (w >= s.size() || !(std::isalnum(static_cast<unsigned char>(s[w])) || s[w] == '_'));
        if (swizzled) {
          is_float = true;
        } else if (i < s.size() && s[i] == '.') {
          is_float = true;
          ++i;
          while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
          // 1.#INF, 1.#QNAN, 1.#IND, 1.#SNAN (as Microsoft's C library prints them, which DX9
          // shaders carry), digits after them too (1.#INF00).
          for (const char* special : {"#INF", "#QNAN", "#IND", "#SNAN"}) {
            if (s.substr(i, std::strlen(special)) == special) {
              i += std::strlen(special);
              while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
              break;
            }
          }
        }
        if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
          size_t k = i + 1;
          if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
          if (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) {
            is_float = true;
            i = k;
            while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
          }
        }
      }
      // Suffixes: f/F/h/H (half, Cg)/l/L/lf for floats, u/U for unsigned.
      while (i < s.size() && std::strchr("fFhHlLuU", s[i]) != nullptr) {
        if (s[i] == 'f' || s[i] == 'F' || s[i] == 'h' || s[i] == 'H') is_float = true;
        ++i;
      }
      rt.tok.kind = is_float ? TokKind::kFloat : TokKind::kInt;
    } else if (c == '"') {
      ++i;
      while (i < s.size() && s[i] != '"' && s[i] != '\n') ++i;
      if (i >= s.size() || s[i] != '"') fail(rt.tok.loc, "unterminated string");
      ++i;
      rt.tok.kind = TokKind::kString;
    } else {
      static const char* const kPuncts[] = {"<<=", ">>=", "...", "##", "++", "--", "+=", "-=",
                                            "*=",  "/=",  "%=",  "&=", "|=", "^=", "<<", ">>",
                                            "<=",  ">=",  "==",  "!=", "&&", "||", "::", "->"};
      size_t len = 1;
      for (const char* p : kPuncts) {
        if (p[0] != c) continue;  // most punctuation is one character: skip the compares
        size_t n = std::strlen(p);
        if (s.substr(i, n) == p) {
          len = n;
          break;
        }
      }
      if (len == 1 && std::strchr("{}[]()<>;,.:?+-*/%=!~&|^#@'\\$`", c) == nullptr) {
        fail(rt.tok.loc, std::string("unexpected character '") + c + "'");
      }
      i += len;
      rt.tok.kind = TokKind::kPunct;
    }
    rt.tok.text = std::string(s.substr(start, i - start));
    col += static_cast<int>(i - start);
    rt.tok.comment = std::move(comment);
    comment.clear();
    out.push_back(std::move(rt));
  }
  RawTok end;
  end.tok.kind = TokKind::kEnd;
  end.tok.loc = {line, col};
  end.tok.comment = std::move(comment);
  end.line_start = true;
  out.push_back(std::move(end));
  return out;
}

struct Macro {
  bool function_like = false;
  bool variadic = false;
  std::vector<std::string> params;
  std::vector<RawTok> body;
};

class Preprocessor {
 public:
  Preprocessor(const PreprocessOptions& options) : options_(options) {}

  Preprocessed run(std::string_view source) {
    if (options_.glsl) define_simple("GL_ES_SLC", "1");
    for (const std::string& d : options_.defines) {
      size_t eq = d.find('=');
      define_simple(d.substr(0, eq), eq == std::string::npos ? "1" : d.substr(eq + 1));
    }
    input_bytes_ = source.size();
    std::vector<RawTok> raw = tokenize(source);
    source_tokens_ = raw.size();
    out_.tokens.reserve(raw.size() + 1);  // exact unless macros expand
    process(std::move(raw), 0);
    if (!conds_.empty()) fail(conds_.back().loc, "#if without #endif");
    RawTok end;
    end.tok.kind = TokKind::kEnd;
    end.tok.loc = last_loc_;
    end.tok.comment = pending_comment_;
    out_.tokens.push_back(end.tok);
    return std::move(out_);
  }

 private:
  struct Cond {
    bool active;  // this branch is being emitted
    bool taken;   // some branch of this #if was taken
    bool parent;  // enclosing context active
    ir::Loc loc;
  };

  void define_simple(const std::string& name, const std::string& value) {
    Macro m;
    std::vector<RawTok> toks = tokenize(value);
    toks.pop_back();
    m.body = std::move(toks);
    macros_[name] = std::move(m);
  }

  bool active() const { return conds_.empty() || conds_.back().active; }

  void process(std::vector<RawTok> toks, int depth) {
    size_t i = 0;
    size_t run = 0;  // start of the active text since the last directive
    bool in_run = false;
    auto flush = [&](size_t end) {
      if (in_run && end > run) expand(toks, run, end, emit_);
      in_run = false;
    };
    while (i < toks.size() && toks[i].tok.kind != TokKind::kEnd) {
      if (toks[i].line_start && toks[i].tok.text == "#" && toks[i].tok.kind == TokKind::kPunct) {
        flush(i);
        size_t e = i + 1;
        while (!toks[e].line_start) ++e;
        // The directive's tokens are not read again: move them rather than copy.
        std::vector<RawTok> line(std::make_move_iterator(toks.begin() + static_cast<long>(i) + 1),
                                 std::make_move_iterator(toks.begin() + static_cast<long>(e)));
        if (active() && !toks[i].tok.comment.empty()) pending_comment_ += toks[i].tok.comment;
        directive(toks[i].tok.loc, line, depth);
        i = e;
        continue;
      }
      if (active() && !in_run) {
        run = i;
        in_run = true;
      } else if (!active() && in_run) {
        flush(i);
      }
      ++i;
    }
    flush(i);
    if (active() && !toks[i].tok.comment.empty()) pending_comment_ += toks[i].tok.comment;
    last_loc_ = toks[i].tok.loc;
  }

  // Appends expanded tokens of [b, e) to the output.
  std::function<void(RawTok&&)> emit_ = [this](RawTok&& t) {
    // Macros may multiply the text, within bounds (each token costs about a hundred bytes
    // from here on): see expansion_bound().
    if (out_.tokens.size() >= expansion_bound(4)) {
      fail(t.tok.loc, "macro expansion too large: more than " + std::to_string(expansion_bound(4)) +
                          " tokens");
    }
    if (!pending_comment_.empty()) {
      t.tok.comment = pending_comment_ + t.tok.comment;
      pending_comment_.clear();
    }
    out_.tokens.push_back(std::move(t.tok));
  };

  static bool hidden(const RawTok& t, const std::string& name) {
    return t.hide && t.hide->count(name) != 0;
  }

  // Macro expansion of toks[b, e) into sink, rescanning results (a work list, so that long
  // runs of macros do not recurse).
  void expand(std::vector<RawTok>& toks, size_t b, size_t e,
              const std::function<void(RawTok&&)>& sink, int depth = 0) {
    if (depth > 64) fail(toks[b].tok.loc, "macro expansion too deep");
    // Most text names no macro: pass it straight through.
    bool any_macro = false;
    for (size_t k = b; k < e && !any_macro; ++k) {
      any_macro = toks[k].tok.kind == TokKind::kIdent &&
                  (macros_.count(toks[k].tok.text) != 0 || predefined(toks[k].tok.text));
    }
    if (!any_macro) {
      for (size_t k = b; k < e; ++k) sink(std::move(toks[k]));
      return;
    }
    std::deque<RawTok> work;
    for (size_t k = b; k < e; ++k) work.push_back(std::move(toks[k]));
    while (!work.empty()) {
      // One budget for the whole input, nested argument expansions included: a call nested
      // 20,000 deep in its own arguments (F(F(F(...)))) rescans all of them at each of the
      // 64 levels allowed.
      if (++steps_ > kMaxSteps) fail(work.front().tok.loc, "macro expansion too large");
      RawTok t = std::move(work.front());
      work.pop_front();
      if (t.tok.kind == TokKind::kIdent && in_condition_ && t.tok.text == "defined") {
        // defined X that a macro's expansion brought into an #if (#define HAS_X defined(X)):
        // X is looked at, not expanded.
        bool paren = !work.empty() && work.front().tok.text == "(";
        if (paren) work.pop_front();
        if (work.empty() || work.front().tok.kind != TokKind::kIdent)
          fail(t.tok.loc, "defined needs a macro name");
        std::string name = work.front().tok.text;
        work.pop_front();
        if (paren) {
          if (work.empty() || work.front().tok.text != ")") fail(t.tok.loc, "malformed defined()");
          work.pop_front();
        }
        t.tok.kind = TokKind::kInt;
        t.tok.text = macros_.count(name) || predefined(name) ? "1" : "0";
        sink(std::move(t));
        continue;
      }
      if (t.tok.kind == TokKind::kIdent && !macros_.count(t.tok.text) && predefined(t.tok.text)) {
        // __LINE__ (the line of the token, or of the macro call it came from), __FILE__ (GLSL:
        // the source string, 0; HLSL/Cg: a string), __VERSION__ (GLSL).
        if (t.tok.text == "__FILE__" && !options_.glsl) {
          t.tok.kind = TokKind::kString;
          t.tok.text = "\"\"";
        } else {
          t.tok.kind = TokKind::kInt;
          t.tok.text = t.tok.text == "__LINE__" ? std::to_string(t.tok.loc.line)
                       : t.tok.text == "__FILE__"
                           ? "0"
                           : std::to_string(out_.version ? out_.version : 110);
        }
        sink(std::move(t));
        continue;
      }
      auto it = t.tok.kind == TokKind::kIdent ? macros_.find(t.tok.text) : macros_.end();
      if (it == macros_.end() || hidden(t, t.tok.text)) {
        sink(std::move(t));
        continue;
      }
      const Macro& m = it->second;
      std::string name = t.tok.text;
      std::vector<std::vector<RawTok>> args;
      if (m.function_like) {
        if (work.empty() || work.front().tok.text != "(") {
          sink(std::move(t));
          continue;
        }
        int level = 0;
        size_t k = 0;
        args.emplace_back();
        for (; k < work.size(); ++k) {
          const std::string& x = work[k].tok.text;
          if (work[k].tok.kind == TokKind::kPunct) {
            if (x == "(") {
              if (level++ == 0) continue;
            } else if (x == ")") {
              if (--level == 0) break;
            } else if (x == "," && level == 1 && !(m.variadic && args.size() == m.params.size())) {
              args.emplace_back();
              continue;
            }
          }
          args.back().push_back(std::move(work[k]));  // erased from work just below
        }
        if (k >= work.size()) fail(t.tok.loc, "unterminated call of macro '" + name + "'");
        work.erase(work.begin(), work.begin() + static_cast<long>(k) + 1);
        if (args.size() == 1 && args[0].empty() && m.params.empty()) args.clear();
        if (args.size() != m.params.size() && !(m.variadic && args.size() + 1 == m.params.size())) {
          fail(t.tok.loc, "macro '" + name + "' takes " + std::to_string(m.params.size()) +
                              " arguments, given " + std::to_string(args.size()));
        }
        while (args.size() < m.params.size()) args.emplace_back();
      }
      auto hide = std::make_shared<std::set<std::string>>();
      if (t.hide) *hide = *t.hide;
      hide->insert(name);
      std::vector<RawTok> result;
      for (size_t k = 0; k < m.body.size(); ++k) {
        const RawTok& bt = m.body[k];
        int p = param_index(m, bt.tok.text);
        if (m.function_like && bt.tok.text == "#" && k + 1 < m.body.size() &&
            param_index(m, m.body[k + 1].tok.text) >= 0) {
          std::string str = "\"";
          for (auto& a : args[static_cast<size_t>(param_index(m, m.body[k + 1].tok.text))]) {
            str += (str.size() > 1 && a.space_before ? " " : "") + a.tok.text;
          }
          RawTok s = bt;
          s.tok.kind = TokKind::kString;
          s.tok.text = str + "\"";
          result.push_back(s);
          ++k;
          continue;
        }
        if (bt.tok.text == "##") continue;
        bool paste_after = k > 0 && m.body[k - 1].tok.text == "##";
        bool pasted = (k + 1 < m.body.size() && m.body[k + 1].tok.text == "##") || paste_after;
        size_t before = result.size();
        if (p >= 0) {
          const std::vector<RawTok>& param_arg = args[static_cast<size_t>(p)];
          if (pasted) {
            result.insert(result.end(), param_arg.begin(), param_arg.end());
          } else {
            copied_ += param_arg.size();
            if (copied_ > expansion_bound(8)) fail(t.tok.loc, "macro expansion too large");
            std::vector<RawTok> arg = param_arg;  // expand consumes its input
            expand(
                arg, 0, arg.size(), [&](RawTok&& x) { result.push_back(std::move(x)); }, depth + 1);
          }
        } else {
          result.push_back(bt);
        }
        if (paste_after && before > 0 && result.size() > before) {
          RawTok& prev = result[before - 1];
          prev.tok.text += result[before].tok.text;
          std::vector<RawTok> re = tokenize(prev.tok.text);
          re.pop_back();  // the end
          result.erase(result.begin() + static_cast<long>(before));
          if (re.size() == 1) {
            result[before - 1].tok.kind = re[0].tok.kind;
          } else if (re.size() > 1) {
            // Not one token (s##.xy makes uv.): the pieces, as the Microsoft and Cg
            // preprocessors leave them.
            RawTok model = result[before - 1];
            result.erase(result.begin() + static_cast<long>(before) - 1);
            for (size_t j = 0; j < re.size(); ++j) {
              RawTok piece = model;
              piece.tok.kind = re[j].tok.kind;
              piece.tok.text = re[j].tok.text;
              piece.space_before = j == 0 ? model.space_before : false;
              result.insert(result.begin() + static_cast<long>(before - 1 + j), std::move(piece));
            }
          }
        }
      }
      for (auto& r : result) {
        r.tok.loc = t.tok.loc;
        // Share one hide set among the results unless a token brings names of its own:
        // a fresh set per token was most of the preprocessor's allocations.
        if (r.hide && r.hide != hide &&
            !std::includes(hide->begin(), hide->end(), r.hide->begin(), r.hide->end())) {
          auto h = std::make_shared<std::set<std::string>>(*hide);
          h->insert(r.hide->begin(), r.hide->end());
          r.hide = std::move(h);
        } else {
          r.hide = hide;
        }
        r.line_start = false;
      }
      if (!result.empty()) {
        result[0].tok.comment = t.tok.comment + result[0].tok.comment;
        result[0].space_before = t.space_before;
      } else if (!t.tok.comment.empty()) {
        pending_comment_ += t.tok.comment;
      }
      if (work.size() + result.size() > 1000000) fail(t.tok.loc, "macro expansion too large");
      for (size_t k = result.size(); k-- > 0;) work.push_front(std::move(result[k]));
    }
  }

  bool predefined(const std::string& name) const {
    return name == "__LINE__" || name == "__FILE__" || (options_.glsl && name == "__VERSION__");
  }

  static int param_index(const Macro& m, const std::string& name) {
    for (size_t k = 0; k < m.params.size(); ++k) {
      if (m.params[k] == name) return static_cast<int>(k);
    }
    if (m.variadic && name == "__VA_ARGS__") return static_cast<int>(m.params.size()) - 1;
    return -1;
  }

  void directive(ir::Loc loc, std::vector<RawTok>& line, int depth) {
    if (line.empty()) return;  // null directive
    const std::string& d = line[0].tok.text;
    ir::Loc dloc = line[0].tok.loc;
    if (d == "if" || d == "ifdef" || d == "ifndef") {
      bool parent = active();
      bool value = false;
      if (parent) {
        if (d == "if") {
          value = eval_condition(line, dloc) != 0;
        } else {
          if (line.size() < 2 || line[1].tok.kind != TokKind::kIdent) {
            fail(dloc, "#" + d + " needs a macro name");
          }
          value = macros_.count(line[1].tok.text) != 0;
          if (d == "ifndef") value = !value;
        }
      }
      if (conds_.size() >= static_cast<size_t>(kMaxNesting))
        fail(dloc, too_deep_message("#if groups", ""));
      conds_.push_back({parent && value, value, parent, loc});
      return;
    }
    if (d == "elif") {
      if (conds_.empty()) fail(dloc, "#elif without #if");
      Cond& c = conds_.back();
      if (c.taken || !c.parent) {
        c.active = false;
      } else {
        bool value = eval_condition(line, dloc) != 0;
        c.active = value;
        c.taken = value;
      }
      return;
    }
    if (d == "else") {
      if (conds_.empty()) fail(dloc, "#else without #if");
      Cond& c = conds_.back();
      c.active = c.parent && !c.taken;
      c.taken = true;
      return;
    }
    if (d == "endif") {
      if (conds_.empty()) fail(dloc, "#endif without #if");
      conds_.pop_back();
      return;
    }
    if (!active()) return;
    if (d == "define") {
      if (line.size() < 2 || line[1].tok.kind != TokKind::kIdent) {
        fail(dloc, "#define needs a macro name");
      }
      Macro m;
      size_t k = 2;
      if (k < line.size() && line[k].tok.text == "(" && !line[k].space_before) {
        m.function_like = true;
        ++k;
        while (k < line.size() && line[k].tok.text != ")") {
          if (line[k].tok.text == "...") {
            m.variadic = true;
            m.params.push_back("__VA_ARGS__");
          } else if (line[k].tok.kind == TokKind::kIdent) {
            m.params.push_back(line[k].tok.text);
          } else if (line[k].tok.text != ",") {
            fail(line[k].tok.loc, "bad macro parameter '" + line[k].tok.text + "'");
          }
          ++k;
        }
        if (k >= line.size()) fail(dloc, "missing ')' in macro parameter list");
        ++k;
      }
      m.body.assign(line.begin() + static_cast<long>(k), line.end());
      macros_[line[1].tok.text] = std::move(m);
      return;
    }
    if (d == "undef") {
      if (line.size() >= 2) macros_.erase(line[1].tok.text);
      return;
    }
    if (d == "version") {
      if (line.size() < 2 || line[1].tok.kind != TokKind::kInt)
        fail(dloc, "#version needs a number");
      out_.version = std::atoi(line[1].tok.text.c_str());
      out_.es = (line.size() >= 3 && line[2].tok.text == "es") || out_.version == 100;
      if (out_.es) define_simple("GL_ES", "1");
      return;
    }
    if (d == "extension") {
      std::string text;
      for (size_t k = 1; k < line.size(); ++k) text += (k > 1 ? " " : "") + line[k].tok.text;
      out_.extensions.push_back(text);
      return;
    }
    if (d == "pragma" || d == "line") {
      std::string text = "#" + d;
      for (size_t k = 1; k < line.size(); ++k) text += " " + line[k].tok.text;
      out_.notes.push_back({dloc, text});
      return;
    }
    if (d == "error") {
      std::string text;
      for (size_t k = 1; k < line.size(); ++k) text += (k > 1 ? " " : "") + line[k].tok.text;
      fail(dloc, "#error " + text);
    }
    if (d == "include") {
      if (line.size() < 2) fail(dloc, "#include needs a file name");
      std::string name;
      if (line[1].tok.kind == TokKind::kString) {
        name = line[1].tok.text.substr(1, line[1].tok.text.size() - 2);
      } else {
        for (size_t k = 1; k < line.size(); ++k) name += line[k].tok.text;
        if (name.size() >= 2 && name.front() == '<') name = name.substr(1, name.size() - 2);
      }
      if (!options_.include_resolver) {
        fail(dloc, "#include \"" + name + "\" is not supported without an include resolver");
      }
      if (depth > 20) fail(dloc, "#include nested too deeply");
      std::optional<std::string> text = options_.include_resolver(name);
      if (!text) fail(dloc, "cannot include \"" + name + "\"");
      input_bytes_ += text->size();
      if (input_bytes_ > kMaxInputBytes) {
        fail(dloc, "#include \"" + name + "\" makes the input " + std::to_string(input_bytes_) +
                       " bytes, over the SLC's limit of " + std::to_string(kMaxInputBytes));
      }
      std::vector<RawTok> inc = tokenize(*text);
      source_tokens_ += inc.size();
      for (auto& t : inc) t.tok.loc = dloc;  // positions inside includes report the #include
      process(std::move(inc), depth + 1);
      return;
    }
    fail(dloc, "unknown preprocessor directive #" + d);
  }

  long long eval_condition(std::vector<RawTok>& line, ir::Loc loc) {
    // Replace defined X / defined(X) first, then expand macros, then evaluate.
    std::vector<RawTok> pre;
    for (size_t k = 1; k < line.size(); ++k) {
      if (line[k].tok.text == "defined") {
        std::string name;
        if (k + 1 < line.size() && line[k + 1].tok.text == "(") {
          if (k + 3 >= line.size() + 0 || line[k + 3].tok.text != ")") {
            fail(line[k].tok.loc, "malformed defined()");
          }
          name = line[k + 2].tok.text;
          k += 3;
        } else if (k + 1 < line.size()) {
          name = line[k + 1].tok.text;
          k += 1;
        } else {
          fail(line[k].tok.loc, "defined needs a macro name");
        }
        RawTok r = line[k];
        r.tok.kind = TokKind::kInt;
        r.tok.text = macros_.count(name) ? "1" : "0";
        pre.push_back(r);
      } else {
        pre.push_back(line[k]);
      }
    }
    std::vector<Token> toks;
    in_condition_ = true;
    expand(pre, 0, pre.size(), [&](RawTok&& t) { toks.push_back(std::move(t.tok)); });
    in_condition_ = false;
    if (toks.empty()) fail(loc, "#if needs an expression");
    size_t pos = 0;
    eval_depth_ = 0;
    long long v = eval_expr(toks, pos, 0, loc);
    if (pos != toks.size()) fail(toks[pos].loc, "unexpected '" + toks[pos].text + "' in #if");
    return v;
  }

  static int precedence(const std::string& op) {
    static const std::map<std::string, int> kPrec = {
        {"||", 1}, {"&&", 2}, {"|", 3}, {"^", 4},  {"&", 5},  {"==", 6},
        {"!=", 6}, {"<", 7},  {">", 7}, {"<=", 7}, {">=", 7}, {"<<", 8},
        {">>", 8}, {"+", 9},  {"-", 9}, {"*", 10}, {"/", 10}, {"%", 10}};
    auto it = kPrec.find(op);
    return it == kPrec.end() ? -1 : it->second;
  }

  // Counts the recursion of eval_primary (a guard while one runs), which every level of
  // parentheses and unary operators goes through, and of ?: branches.
  struct EvalNest {
    EvalNest(Preprocessor* p, ir::Loc loc) : p_(p) {
      if (++p_->eval_depth_ > kMaxNesting) fail(loc, too_deep_message("#if expression", ""));
    }
    ~EvalNest() { --p_->eval_depth_; }
    EvalNest(const EvalNest&) = delete;
    EvalNest& operator=(const EvalNest&) = delete;
    Preprocessor* p_;
  };

  // The #if arithmetic in 64 bits with wrap-around, as a C preprocessor's (no signed
  // overflow: -LLONG_MIN, LLONG_MAX + 1, LLONG_MIN / -1).
  static long long wrap(unsigned long long v) {
    long long r;
    std::memcpy(&r, &v, sizeof r);
    return r;
  }
  static unsigned long long bits(long long v) {
    unsigned long long r;
    std::memcpy(&r, &v, sizeof r);
    return r;
  }

  long long eval_primary(std::vector<Token>& t, size_t& pos, ir::Loc loc) {
    if (pos >= t.size()) fail(loc, "incomplete #if expression");
    EvalNest nest(this, t[pos].loc);
    Token& x = t[pos++];
    if (x.text == "(") {
      long long v = eval_expr(t, pos, 0, loc);
      if (pos >= t.size() || t[pos].text != ")") fail(x.loc, "missing ')' in #if");
      ++pos;
      return v;
    }
    if (x.text == "!") return !eval_primary(t, pos, loc);
    if (x.text == "-") return wrap(0ull - bits(eval_primary(t, pos, loc)));
    if (x.text == "+") return eval_primary(t, pos, loc);
    if (x.text == "~") return ~eval_primary(t, pos, loc);
    if (x.kind == TokKind::kInt) return wrap(std::strtoull(x.text.c_str(), nullptr, 0));
    if (x.kind == TokKind::kIdent) return 0;  // undefined macros are 0
    fail(x.loc, "unexpected '" + x.text + "' in #if");
  }

  long long eval_expr(std::vector<Token>& t, size_t& pos, int min_prec, ir::Loc loc) {
    long long lhs = eval_primary(t, pos, loc);
    while (pos < t.size()) {
      if (t[pos].text == "?" && min_prec == 0) {
        EvalNest nest(this, t[pos].loc);
        ++pos;
        long long a = eval_expr(t, pos, 0, loc);
        if (pos >= t.size() || t[pos].text != ":") fail(loc, "missing ':' in #if");
        ++pos;
        long long b = eval_expr(t, pos, 0, loc);
        lhs = lhs ? a : b;
        continue;
      }
      int p = precedence(t[pos].text);
      if (p < 0 || p < min_prec) break;
      std::string op = t[pos++].text;
      long long rhs = eval_expr(t, pos, p + 1, loc);
      if (op == "||")
        lhs = lhs || rhs;
      else if (op == "&&")
        lhs = lhs && rhs;
      else if (op == "|")
        lhs |= rhs;
      else if (op == "^")
        lhs ^= rhs;
      else if (op == "&")
        lhs &= rhs;
      else if (op == "==")
        lhs = lhs == rhs;
      else if (op == "!=")
        lhs = lhs != rhs;
      else if (op == "<")
        lhs = lhs < rhs;
      else if (op == ">")
        lhs = lhs > rhs;
      else if (op == "<=")
        lhs = lhs <= rhs;
      else if (op == ">=")
        lhs = lhs >= rhs;
      else if (op == "<<")
        lhs = rhs >= 0 && rhs < 63 ? wrap(bits(lhs) << rhs) : 0;
      else if (op == ">>")
        lhs = rhs >= 0 && rhs < 63 ? lhs >> rhs : 0;
      else if (op == "+")
        lhs = wrap(bits(lhs) + bits(rhs));
      else if (op == "-")
        lhs = wrap(bits(lhs) - bits(rhs));
      else if (op == "*")
        lhs = wrap(bits(lhs) * bits(rhs));
      else if (op == "/" || op == "%") {
        if (rhs == 0) fail(loc, "division by zero in #if");
        if (rhs == -1)  // LLONG_MIN / -1 overflows (and traps on x86)
          lhs = op == "/" ? wrap(0ull - bits(lhs)) : 0;
        else
          lhs = op == "/" ? lhs / rhs : lhs % rhs;
      }
    }
    return lhs;
  }

  const PreprocessOptions& options_;
  std::unordered_map<std::string, Macro> macros_;  // looked up for every identifier
  std::vector<Cond> conds_;
  Preprocessed out_;
  std::string pending_comment_;
  ir::Loc last_loc_;
  // Tokens that macro expansion may look at in one input: eight times the most that the
  // largest input holds.
  static constexpr size_t kMaxSteps = 8 * (kMaxInputBytes / 2);
  // What macro expansion may make of the input's tokens (its #includes' too): `times` as many,
  // and 65536 more, for the output (4) and for the argument copies that expansions nested in
  // arguments keep while they run (8). A macro bomb stops in a few milliseconds.
  size_t expansion_bound(size_t times) const { return 65536 + times * source_tokens_; }
  size_t source_tokens_ = 0;
  size_t steps_ = 0, copied_ = 0;
  int eval_depth_ = 0;         // EvalNest
  bool in_condition_ = false;  // expanding an #if / #elif line (defined stays an operator)
  size_t input_bytes_ = 0;     // the source and what it #includes
};

}  // namespace

Preprocessed preprocess(std::string_view source, const PreprocessOptions& options) {
  Preprocessor p(options);
  return p.run(source);
}

}  // namespace sx3d::slc::front
