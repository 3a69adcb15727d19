// Fuzzes the SLC XML reader (and the checker that validates what it read), then the back
// ends on whatever it accepted.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "slc/slc.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  using sx3d::slc::Language;
  for (Language to : {Language::kGlslEs300, Language::kHlsl}) {
    sx3d::slc::ConvertResult r =
        sx3d::slc::convert(text, Language::kXml, to, sx3d::slc::Stage::kVertex);
    (void)r;
  }
  return 0;
}
