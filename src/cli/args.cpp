#include "cli/args.h"

#include <charconv>

namespace sx3d::cli {

bool Args::flag(const std::string& name) {
  bool found = false;
  std::erase_if(words_, [&](const std::string& w) { return w == name ? (found = true) : false; });
  return found;
}

std::optional<std::string> Args::option(const std::string& name) {
  auto all = options(name);
  if (all.size() > 1) throw UsageError(name + " given more than once");
  if (all.empty()) return std::nullopt;
  return all.front();
}

std::vector<std::string> Args::options(const std::string& name) {
  std::vector<std::string> values;
  std::vector<std::string> rest;
  for (size_t i = 0; i < words_.size(); ++i) {
    const std::string& w = words_[i];
    if (w == name) {
      if (i + 1 >= words_.size()) throw UsageError(name + " needs a value");
      values.push_back(words_[++i]);
    } else if (w.size() > name.size() + 1 && w.compare(0, name.size(), name) == 0 &&
               w[name.size()] == '=') {
      values.push_back(w.substr(name.size() + 1));
    } else {
      rest.push_back(w);
    }
  }
  words_ = std::move(rest);
  return values;
}

std::optional<std::string> Args::choice(const std::string& name,
                                        const std::vector<std::string>& allowed) {
  auto value = option(name);
  if (!value) return value;
  for (const auto& a : allowed)
    if (a == *value) return value;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  throw UsageError(name + " must be one of: " + list + " (got '" + *value + "')");
}

std::optional<int> Args::integer(const std::string& name, int min, int max) {
  auto value = option(name);
  if (!value) return std::nullopt;
  int n = 0;
  auto [end, ec] = std::from_chars(value->data(), value->data() + value->size(), n);
  if (ec != std::errc() || end != value->data() + value->size() || n < min || n > max)
    throw UsageError(name + " must be a whole number from " + std::to_string(min) + " to " +
                     std::to_string(max) + " (got '" + *value + "')");
  return n;
}

std::vector<std::string> Args::positionals(size_t min, size_t max) {
  for (const auto& w : words_)
    if (w.size() > 1 && w[0] == '-') throw UsageError("unknown option " + w);
  if (words_.size() < min) throw UsageError("missing input argument");
  if (words_.size() > max) throw UsageError("unexpected argument " + words_[max]);
  return words_;
}

}  // namespace sx3d::cli
