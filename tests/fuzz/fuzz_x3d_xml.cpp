// Fuzzes the X3D XML reader, then writes what it read and reads that back: a scene we
// accepted must survive our own writer.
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
    scene = sx3d::x3d::read_x3d_xml(bytes, {"fuzz.x3d", {}, 8});
  } catch (const sx3d::ParseError&) {
    return 0;
  } catch (const sx3d::Error&) {
    return 0;
  }
  std::string xml = sx3d::x3d::write_x3d_xml(scene);
  sx3d::x3d::Scene back = sx3d::x3d::read_x3d_xml(xml);  // must not throw
  (void)sx3d::x3d::write_x3dv(scene);
  (void)sx3d::x3d::write_vrml97(scene, {true});
  (void)back;
  return 0;
}
