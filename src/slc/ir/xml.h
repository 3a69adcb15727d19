// The XML middle layer (shaders/SLC-XML.md, shaders/slc-xml.rng): the checked IR as XML,
// lossless for the common language, with the dissertation's op_/func_ element names.
#pragma once

#include <string>
#include <string_view>

#include "slc/ir/ir.h"

namespace sx3d::slc::ir {

std::string write_xml(const Module& module);

// Reads and validates (runs the checker). Throws sx3d::ParseError with the XML line.
Module read_xml(std::string_view text);

}  // namespace sx3d::slc::ir
