// Fuzzes the SLC preprocessor, parser, checker, lowering and back ends: any bytes, read as
// each source dialect, converted to each target. convert() reports bad input as
// diagnostics; anything else escaping (or a crash, hang, sanitizer report) is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "slc/slc.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  using sx3d::slc::Language;
  // The first byte picks dialect, target and stage, so one corpus covers them all.
  const Language from[] = {Language::kCg, Language::kHlsl, Language::kGlsl};
  const Language to[] = {Language::kGlslEs300, Language::kGlsl120, Language::kCg, Language::kHlsl};
  uint8_t pick = data[0];
  std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  sx3d::slc::Stage stage = (pick & 1) ? sx3d::slc::Stage::kFragment : sx3d::slc::Stage::kVertex;
  sx3d::slc::ConvertResult r =
      sx3d::slc::convert(text, from[(pick >> 1) % 3], to[(pick >> 3) % 4], stage);
  (void)r;
  return 0;
}
