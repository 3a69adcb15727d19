// Whole-file input and output. Inputs are read into memory once; parsers work on the
// bytes in place (std::string_view) and never copy them again.
#pragma once

#include <string>
#include <string_view>

namespace sx3d {

// How much input is read before it is refused (sx3d::Error, saying which limit and how to
// raise it), checked before the memory is taken: a file's size before it is read, gzip while
// it inflates (a 4 MiB file that inflates to 4 GiB stops at 80 MiB, in a fraction of a
// second, holding no more than that).
struct InputLimits {
  // Largest input in bytes: the file (or stdin) as read, and the inflated bytes of gzip.
  size_t max_bytes = size_t{2} << 30;  // 2 GiB
  // Largest inflated / compressed ratio of gzip input, checked once the inflated bytes pass
  // ratio_floor (small files of blanks may inflate 1000 times). Structure files deflate 3-8
  // times (1AON.pdb.gz 4.1, 1AON.cif.gz 4.4); 0: no ratio limit.
  double max_ratio = 20;
  size_t ratio_floor = size_t{64} << 20;  // 64 MiB
};

// True when the bytes start with the gzip magic number.
bool is_gzip(std::string_view bytes);

// Inflates gzip data (several members allowed). Throws sx3d::Error on corrupt data.
// Native builds only: in the browser the page inflates with DecompressionStream.
std::string gunzip(std::string_view bytes, const std::string& name_for_errors,
                   const InputLimits& limits = {});

// Deflates into one gzip member, in 1 MiB pieces on all cores natively. Native builds only:
// the page compresses with CompressionStream.
std::string gzip(std::string_view bytes);

// Whether the file name asks for gzip: .gz, or X3D's compressed .x3dz, .x3dvz and .wrz.
bool name_says_gzip(const std::string& path);

// Reads a file ("-" is stdin) and inflates it when it is gzip, whatever its name.
std::string read_input(const std::string& path, const InputLimits& limits = {});

// "2 GiB", "64 MiB", "512 bytes": a byte count for messages.
std::string byte_size_text(size_t bytes);

// Writes a file ("-" is stdout), gzip when name_says_gzip. Throws sx3d::Error when it cannot.
void write_output(const std::string& path, std::string_view bytes);

// The file name without folders, lower case, named as if not compressed:
// "x/1AON.pdb.gz" -> "1aon.pdb", "Scene.X3DZ" -> "scene.x3d".
std::string input_name_lower(const std::string& path);

}  // namespace sx3d
