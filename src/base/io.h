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

// Reads a file ("-" is stdin) and inflates it when it is gzip, whatever its name.
std::string read_input(const std::string& path);

// Writes a file ("-" is stdout). Throws sx3d::Error when it cannot.
void write_output(const std::string& path, std::string_view bytes);

// The file name without folders and without .gz, lower-cased extension included:
// "x/1AON.pdb.gz" -> "1aon.pdb".
std::string input_name_lower(const std::string& path);

}  // namespace sx3d
