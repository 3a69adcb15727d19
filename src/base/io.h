// Whole-file input and output. Inputs are read into memory once; parsers work on the
// bytes in place (std::string_view) and never copy them again.
#pragma once

#include <string>
#include <string_view>

namespace sx3d {

// True when the bytes start with the gzip magic number.
bool is_gzip(std::string_view bytes);

// Inflates gzip data (several members allowed). Throws sx3d::Error on corrupt data.
// Native builds only: in the browser the page inflates with DecompressionStream.
std::string gunzip(std::string_view bytes, const std::string& name_for_errors);

// Deflates into one gzip member, in 1 MiB pieces on all cores natively. Native builds only:
// the page compresses with CompressionStream.
std::string gzip(std::string_view bytes);

// Whether the file name asks for gzip: .gz, or X3D's compressed .x3dz, .x3dvz and .wrz.
bool name_says_gzip(const std::string& path);

// Reads a file ("-" is stdin) and inflates it when it is gzip, whatever its name.
std::string read_input(const std::string& path);

// Writes a file ("-" is stdout), gzip when name_says_gzip. Throws sx3d::Error when it cannot.
void write_output(const std::string& path, std::string_view bytes);

// The file name without folders, lower case, named as if not compressed:
// "x/1AON.pdb.gz" -> "1aon.pdb", "Scene.X3DZ" -> "scene.x3d".
std::string input_name_lower(const std::string& path);

}  // namespace sx3d
