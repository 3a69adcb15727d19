// Host and Origin checks and the Content-Security-Policy, as functions.
#include "muse/access.h"

#include <gtest/gtest.h>

namespace sx3d::muse {
namespace {

TEST(Access, HostsAreIpLiteralsLocalhostOrNamedServers) {
  EXPECT_TRUE(host_allowed("127.0.0.1:8080", {}));
  EXPECT_TRUE(host_allowed("192.168.1.20", {}));
  EXPECT_TRUE(host_allowed("[::1]:8080", {}));
  EXPECT_TRUE(host_allowed("localhost:8080", {}));
  EXPECT_TRUE(host_allowed("LAB.example.org:443", {"lab.example.org"}));
  // DNS rebinding: a name the server was not given.
  EXPECT_FALSE(host_allowed("evil.example:8080", {}));
  EXPECT_FALSE(host_allowed("evil.example", {"lab.example.org"}));
  EXPECT_FALSE(host_allowed("", {}));
  // Nothing but a port after the name (the Host goes into the CSP header).
  EXPECT_FALSE(host_allowed("127.0.0.1:80; script-src *", {}));
  EXPECT_FALSE(host_allowed("127.0.0.1:", {}));
  EXPECT_FALSE(host_allowed("[::1", {}));
}

TEST(Access, OriginsAreTheServersOwnOrListed) {
  EXPECT_TRUE(origin_allowed("http://127.0.0.1:8080", "127.0.0.1:8080", {}));
  EXPECT_TRUE(origin_allowed("https://lab.example.org", "lab.example.org", {}));
  EXPECT_TRUE(origin_allowed("", "127.0.0.1:8080", {}));  // not a browser
  EXPECT_FALSE(origin_allowed("http://evil.example", "127.0.0.1:8080", {}));
  EXPECT_FALSE(origin_allowed("http://127.0.0.1:9999", "127.0.0.1:8080", {}));
  EXPECT_FALSE(origin_allowed("null", "127.0.0.1:8080", {}));
  EXPECT_TRUE(
      origin_allowed("https://Lab.Example.org", "127.0.0.1:8080", {"https://lab.example.org/"}));
  EXPECT_TRUE(origin_allowed("http://evil.example", "127.0.0.1:8080", {"*"}));
}

TEST(Access, Sha256MatchesTheStandardVectors) {
  EXPECT_EQ(sha256_base64(""), "47DEQpj8HBSa+/TImW+5JCeuQeRkm5NMpJWZG3hSuFU=");
  EXPECT_EQ(sha256_base64("abc"), "ungWv48Bz+pBQUDeXa4iI7ADYaOWF3qctBD/YfIAFa0=");
  EXPECT_EQ(sha256_base64("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "JI1qYdIGOLjlwCaTDD5gOaM85Flk/yFn9uzt1BnbBsE=");
}

TEST(Access, ThePolicyAllowsWhatThePageNeedsAndItsOwnInlineScripts) {
  std::string page =
      "<script type=\"module\" src=\"main.js\"></script><p>x</p><SCRIPT type=\"module\">"
      "go()</SCRIPT><script>abc</script>";
  auto hashes = inline_script_hashes(page);
  ASSERT_EQ(hashes.size(), 2u);
  EXPECT_EQ(hashes[0], "'sha256-" + sha256_base64("go()") + "'");
  EXPECT_EQ(hashes[1], "'sha256-ungWv48Bz+pBQUDeXa4iI7ADYaOWF3qctBD/YfIAFa0='");
  std::string csp = content_security_policy("127.0.0.1:8080", "'self'", hashes);
  EXPECT_NE(csp.find("script-src 'self' 'unsafe-eval' 'wasm-unsafe-eval' 'sha256-"),
            std::string::npos)
      << csp;
  EXPECT_NE(
      csp.find(
          "connect-src 'self' ws://127.0.0.1:8080 wss://127.0.0.1:8080 https://files.rcsb.org;"),
      std::string::npos)
      << csp;
  EXPECT_NE(csp.find("frame-ancestors 'self'"), std::string::npos) << csp;
  EXPECT_NE(csp.find("object-src 'none'"), std::string::npos) << csp;
}

}  // namespace
}  // namespace sx3d::muse
