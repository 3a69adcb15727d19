// The kinds of file we read and the names that say which: the one list of extensions that
// the readers, the CLI, the page (through the bindings) and the server take.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace sx3d {

enum class FileKind : uint8_t { kUnknown, kPdb, kMmcif, kCml, kSdf, kX3d, kX3dClassic };

struct FileExtension {
  const char* extension;  // ".pdb", lower case
  FileKind kind;
};

// Every plain extension, by kind: .pdb .ent .pdb1, .cif .mmcif, .cml .xml (CML 1's
// examples), .sdf .sd .mol, .x3d, .x3dv .wrl.
std::span<const FileExtension> file_extensions();
// The compressed forms, read as the plain ones (input_name_lower): .gz after any of them,
// and X3D's own .x3dz .x3dvz .wrz.
std::span<const char* const> compressed_extensions();

// The kind a file's name says (case-insensitive, a compressed name as its plain one);
// kUnknown when it says none.
FileKind file_kind(const std::string& path);
inline bool is_molecule(FileKind k) {
  return k == FileKind::kPdb || k == FileKind::kMmcif || k == FileKind::kCml || k == FileKind::kSdf;
}

// ".pdb .ent ... .wrl": the plain extensions for a message.
std::string extension_list();

}  // namespace sx3d
