// Fuzzes the classic VRML reader (.x3dv and VRML97), then round-trips what it accepted
// through the classic writer.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "base/error.h"
#include "x3d/vrml.h"
#include "x3d/x3d_xml.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  sx3d::x3d::Scene scene;
  try {
    scene = sx3d::x3d::read_vrml(bytes, {"fuzz.wrl", {}, 8});
  } catch (const sx3d::ParseError&) {
    return 0;
  } catch (const sx3d::Error&) {
    return 0;
  }
  sx3d::x3d::Scene back = sx3d::x3d::read_vrml(sx3d::x3d::write_x3dv(scene));  // must not throw
  (void)sx3d::x3d::write_x3d_xml(scene);
  (void)back;
  return 0;
}
