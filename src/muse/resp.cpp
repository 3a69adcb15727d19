#include "muse/resp.h"

#include <charconv>

namespace sx3d::muse {
namespace {

struct Parser {
  std::string_view data;
  const RespLimits& limits;
  size_t pos = 0;
  size_t need = 0;
  std::string error;

  // The line at pos (without its CRLF); false when it has not all come (or is bad).
  bool line(std::string_view& out) {
    size_t end = data.find("\r\n", pos);
    if (end == std::string_view::npos) {
      // A line of a reply is a type byte and a number or a short status: more than 64 KiB
      // without its end is not RESP.
      if (data.size() - pos > 65536) error = "a RESP line longer than 64 KiB";
      need = data.size() + 1;
      return false;
    }
    out = data.substr(pos, end - pos);
    pos = end + 2;
    return true;
  }

  bool number(std::string_view text, int64_t& n) {
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
    if (ec != std::errc() || end != text.data() + text.size() || text.empty()) {
      // Built piece by piece: GCC 12 warns wrongly on operator+ and on assigning a literal
      // here (-Wrestrict).
      std::string what(text.substr(0, 32));
      what.insert(what.begin(), '\'');
      what.append("' is not a RESP number");
      error = std::move(what);
      return false;
    }
    return true;
  }

  // false: more needed (error empty) or bad (error set).
  bool value(RespValue& out, size_t depth) {
    const size_t start = pos;
    std::string_view head;
    if (!line(head)) return false;
    if (head.empty()) {
      error = "an empty RESP line at byte " + std::to_string(start);
      return false;
    }
    const char type = head[0];
    head.remove_prefix(1);
    switch (type) {
      case '+':
        out.kind = RespValue::Kind::simple;
        out.text = head;
        return true;
      case '-':
        out.kind = RespValue::Kind::error;
        out.text = head;
        return true;
      case ':':
        out.kind = RespValue::Kind::integer;
        return number(head, out.integer);
      case '$': {
        int64_t n = 0;
        if (!number(head, n)) return false;
        if (n == -1) {
          out.kind = RespValue::Kind::nil;
          return true;
        }
        if (n < 0 || uint64_t(n) > limits.max_bulk_bytes) {
          error = "a RESP bulk string of " + std::to_string(n) + " bytes at byte " +
                  std::to_string(start) + " (at most " + std::to_string(limits.max_bulk_bytes) +
                  ")";
          return false;
        }
        if (data.size() - pos < size_t(n) + 2) {
          need = pos + size_t(n) + 2;
          return false;
        }
        if (data.substr(pos + size_t(n), 2) != "\r\n") {
          error = "a RESP bulk string at byte " + std::to_string(start) + " does not end in CRLF";
          return false;
        }
        out.kind = RespValue::Kind::bulk;
        out.text = data.substr(pos, size_t(n));
        pos += size_t(n) + 2;
        return true;
      }
      case '*': {
        int64_t n = 0;
        if (!number(head, n)) return false;
        if (n == -1) {
          out.kind = RespValue::Kind::nil;
          return true;
        }
        if (n < 0 || uint64_t(n) > limits.max_items) {
          error = "a RESP array of " + std::to_string(n) + " items at byte " +
                  std::to_string(start) + " (at most " + std::to_string(limits.max_items) + ")";
          return false;
        }
        if (depth >= limits.max_depth) {
          error = "RESP arrays nested deeper than " + std::to_string(limits.max_depth);
          return false;
        }
        // Each item takes at least 3 bytes ("+\r\n"): a count the bytes cannot hold yet is
        // not reserved for.
        out.kind = RespValue::Kind::array;
        out.items.reserve(std::min<size_t>(size_t(n), (data.size() - pos) / 3 + 1));
        for (int64_t i = 0; i < n; ++i) {
          out.items.emplace_back();
          if (!value(out.items.back(), depth + 1)) return false;
        }
        return true;
      }
      default: {
        static constexpr char kHex[] = "0123456789abcdef";
        const auto u = static_cast<unsigned char>(type);
        error = "RESP type byte 0x";
        error += kHex[u >> 4];
        error += kHex[u & 15];
        error += " at byte ";
        error += std::to_string(start);
        return false;
      }
    }
  }
};

}  // namespace

RespParse parse_resp(std::string_view data, const RespLimits& limits) {
  Parser parser{data, limits, 0, 0, {}};
  RespParse out;
  if (parser.value(out.value, 0)) {
    out.status = RespParse::Status::done;
    out.used = parser.pos;
  } else if (!parser.error.empty()) {
    out.status = RespParse::Status::bad;
    out.error = std::move(parser.error);
    out.value = {};
  } else {
    out.status = RespParse::Status::more;
    out.need = std::max(parser.need, data.size() + 1);
    out.value = {};
  }
  return out;
}

std::string resp_command(const std::vector<std::string_view>& args) {
  size_t size = 16;
  for (std::string_view a : args) size += a.size() + 24;
  std::string out;
  out.reserve(size);
  out += '*';
  out += std::to_string(args.size());
  out += "\r\n";
  for (std::string_view a : args) {
    out += '$';
    out += std::to_string(a.size());
    out += "\r\n";
    out += a;
    out += "\r\n";
  }
  return out;
}

}  // namespace sx3d::muse
