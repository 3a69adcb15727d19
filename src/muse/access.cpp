#include "muse/access.h"

#include <algorithm>
#include <array>
#include <boost/asio/ip/address.hpp>
#include <cctype>
#include <cstdint>

#include "base/remote_sources.h"

namespace sx3d::muse {
namespace {

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// "name:port" or "[v6]:port" to the name (brackets kept off); "" when malformed (the port,
// when there is one, must be digits: the Host goes into headers).
std::string_view host_name(std::string_view host) {
  std::string_view name, rest;
  if (host.starts_with('[')) {
    size_t close = host.find(']');
    if (close == std::string_view::npos) return {};
    name = host.substr(1, close - 1);
    rest = host.substr(close + 1);
  } else {
    name = host.substr(0, host.find(':'));
    rest = host.substr(name.size());
  }
  if (!rest.empty() &&
      (rest.size() < 2 || rest.size() > 6 || rest[0] != ':' ||
       !std::all_of(rest.begin() + 1, rest.end(), [](char c) { return c >= '0' && c <= '9'; })))
    return {};
  if (!std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' || c == ':';
      }))
    return {};
  return name;
}

constexpr std::array<uint32_t, 64> kK = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

uint32_t rotr(uint32_t x, int n) {
  return (x >> n) | (x << (32 - n));
}

}  // namespace

bool host_allowed(std::string_view host, const std::vector<std::string>& names) {
  std::string name = lower(host_name(host));
  if (name.empty()) return false;
  boost::system::error_code ec;
  boost::asio::ip::make_address(name, ec);
  if (!ec || name == "localhost") return true;
  return std::any_of(names.begin(), names.end(),
                     [&](const std::string& n) { return lower(host_name(n)) == name; });
}

bool origin_allowed(std::string_view origin, std::string_view host,
                    const std::vector<std::string>& allowed) {
  if (origin.empty()) return true;
  std::string o = lower(origin);
  if (o.ends_with('/')) o.pop_back();
  std::string h = lower(host);
  if (o == "http://" + h || o == "https://" + h) return true;
  return std::any_of(allowed.begin(), allowed.end(), [&](const std::string& a) {
    std::string entry = lower(a);
    if (entry.ends_with('/')) entry.pop_back();
    return entry == "*" || entry == o;
  });
}

std::string sha256_base64(std::string_view data) {
  std::array<uint32_t, 8> h = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                               0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  std::string message(data);
  const uint64_t bits = uint64_t(data.size()) * 8;
  message += char(0x80);
  while (message.size() % 64 != 56) message += char(0);
  for (int i = 7; i >= 0; --i) message += char((bits >> (8 * i)) & 0xff);
  for (size_t chunk = 0; chunk < message.size(); chunk += 64) {
    std::array<uint32_t, 64> w{};
    for (int i = 0; i < 16; ++i)
      for (int b = 0; b < 4; ++b)
        w[i] = (w[i] << 8) | static_cast<unsigned char>(message[chunk + 4 * i + b]);
    for (int i = 16; i < 64; ++i) {
      uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
      uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    auto [a, b, c, d, e, f, g, hh] = h;
    for (int i = 0; i < 64; ++i) {
      uint32_t s1 = rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25);
      uint32_t ch = (e & f) ^ (~e & g);
      uint32_t t1 = hh + s1 + ch + kK[i] + w[i];
      uint32_t s0 = rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22);
      uint32_t maj = (a & b) ^ (a & c) ^ (b & c);
      uint32_t t2 = s0 + maj;
      hh = g;
      g = f;
      f = e;
      e = d + t1;
      d = c;
      c = b;
      b = a;
      a = t1 + t2;
    }
    h[0] += a, h[1] += b, h[2] += c, h[3] += d, h[4] += e, h[5] += f, h[6] += g, h[7] += hh;
  }
  std::string digest;
  for (uint32_t v : h)
    for (int i = 3; i >= 0; --i) digest += char((v >> (8 * i)) & 0xff);
  static constexpr char kBase64[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < digest.size(); i += 3) {
    uint32_t n = uint32_t(static_cast<unsigned char>(digest[i])) << 16;
    if (i + 1 < digest.size()) n |= uint32_t(static_cast<unsigned char>(digest[i + 1])) << 8;
    if (i + 2 < digest.size()) n |= static_cast<unsigned char>(digest[i + 2]);
    out += kBase64[(n >> 18) & 63];
    out += kBase64[(n >> 12) & 63];
    out += i + 1 < digest.size() ? kBase64[(n >> 6) & 63] : '=';
    out += i + 2 < digest.size() ? kBase64[n & 63] : '=';
  }
  return out;
}

std::vector<std::string> inline_script_hashes(std::string_view html) {
  std::vector<std::string> hashes;
  std::string lowered = lower(html);
  for (size_t at = lowered.find("<script"); at != std::string::npos;
       at = lowered.find("<script", at + 1)) {
    size_t tag_end = lowered.find('>', at);
    if (tag_end == std::string::npos) break;
    std::string_view tag(lowered.data() + at, tag_end - at);
    size_t end = lowered.find("</script", tag_end);
    if (end == std::string::npos) break;
    if (tag.find(" src=") == std::string_view::npos && end > tag_end + 1)
      hashes.push_back("'sha256-" + sha256_base64(html.substr(tag_end + 1, end - tag_end - 1)) +
                       "'");
    at = end;
  }
  return hashes;
}

std::string content_security_policy(std::string_view host, std::string_view frame_ancestors,
                                    const std::vector<std::string>& script_hashes) {
  std::string scripts = "'self' 'unsafe-eval' 'wasm-unsafe-eval'";
  for (const std::string& hash : script_hashes) scripts += " " + hash;
  std::string h(host);
  return "default-src 'self'; script-src " + scripts +
         "; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; connect-src 'self' "
         "ws://" +
         h + " wss://" + h + " " + std::string(origin_of(kRcsbDownload)) +
         "; worker-src 'self' blob:; object-src 'none'; base-uri 'none'; form-action 'none'; "
         "frame-ancestors " +
         std::string(frame_ancestors);
}

}  // namespace sx3d::muse
