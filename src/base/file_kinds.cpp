#include "base/file_kinds.h"

#include "base/io.h"

namespace sx3d {
namespace {

constexpr FileExtension kExtensions[] = {
    {".pdb", FileKind::kPdb},        {".ent", FileKind::kPdb},     {".pdb1", FileKind::kPdb},
    {".cif", FileKind::kMmcif},      {".mmcif", FileKind::kMmcif}, {".cml", FileKind::kCml},
    {".xml", FileKind::kCml},        {".sdf", FileKind::kSdf},     {".sd", FileKind::kSdf},
    {".mol", FileKind::kSdf},        {".x3d", FileKind::kX3d},     {".x3dv", FileKind::kX3dClassic},
    {".wrl", FileKind::kX3dClassic},
};
constexpr const char* kCompressed[] = {".gz", ".x3dz", ".x3dvz", ".wrz"};

}  // namespace

std::span<const FileExtension> file_extensions() {
  return kExtensions;
}

std::span<const char* const> compressed_extensions() {
  return kCompressed;
}

FileKind file_kind(const std::string& path) {
  std::string name = input_name_lower(path);
  for (const FileExtension& e : kExtensions)
    if (name.ends_with(e.extension)) return e.kind;
  return FileKind::kUnknown;
}

std::string extension_list() {
  std::string out;
  for (const FileExtension& e : kExtensions)
    out += std::string(out.empty() ? "" : " ") + e.extension;
  return out;
}

}  // namespace sx3d
