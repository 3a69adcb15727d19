#include "muse/static_files.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

#include "base/percent_decode.h"

namespace sx3d::muse {
namespace fs = std::filesystem;

std::optional<std::string> percent_decode(std::string_view text) {
  // An escaped NUL, '/' or '\\' is refused before decoding, where it can still be told from
  // a literal separator.
  for (size_t i = text.find('%'); i != std::string_view::npos; i = text.find('%', i + 1)) {
    std::string_view code = text.substr(i + 1, 2);
    if (code == "00" || code == "2f" || code == "2F" || code == "5c" || code == "5C")
      return std::nullopt;
  }
  return sx3d::percent_decode(text);
}

std::optional<fs::path> resolve_static_path(const fs::path& root, std::string_view target) {
  // Origin-form only: "/path?query". Absolute-form ("http://host/..."), authority-form
  // and asterisk-form are not static file requests.
  if (target.empty() || target.front() != '/') return std::nullopt;
  target = target.substr(0, std::min(target.find('?'), target.find('#')));
  auto decoded = percent_decode(target);
  if (!decoded) return std::nullopt;

  fs::path relative;
  size_t start = 1;
  while (start <= decoded->size()) {
    size_t end = std::min(decoded->find('/', start), decoded->size());
    std::string_view segment(decoded->data() + start, end - start);
    start = end + 1;
    if (segment.empty() || segment == ".") continue;
    // ".." leaves the root; any other dot name is a dotfile (.env, .git): never served.
    if (segment.front() == '.' || segment.find('\\') != std::string_view::npos ||
        segment.find(':') != std::string_view::npos)
      return std::nullopt;
    relative /= std::string(segment);
  }
  fs::path candidate = root / relative;
  std::error_code ec;
  if (fs::is_directory(candidate, ec)) candidate /= "index.html";
  // Follow symlinks and check the real file still lies inside the root.
  fs::path real = fs::canonical(candidate, ec);
  if (ec) return std::nullopt;
  auto [root_end, real_it] = std::mismatch(root.begin(), root.end(), real.begin(), real.end());
  if (root_end != root.end()) return std::nullopt;
  // Nor a dotfile a symlink inside the root leads to.
  for (auto it = real_it; it != real.end(); ++it)
    if (it->string().starts_with('.')) return std::nullopt;
  if (!fs::is_regular_file(real, ec)) return std::nullopt;
  return real;
}

std::string_view mime_type_for(const fs::path& file) {
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 25> kTypes{{
      {".html", "text/html; charset=utf-8"},
      {".htm", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".wasm", "application/wasm"},
      {".png", "image/png"},
      {".jpg", "image/jpeg"},
      {".svg", "image/svg+xml"},
      {".ico", "image/x-icon"},
      {".txt", "text/plain; charset=utf-8"},
      {".md", "text/plain; charset=utf-8"},
      {".x3d", "model/x3d+xml"},
      {".x3dv", "model/x3d-vrml"},
      {".wrl", "model/vrml"},
      {".pdb", "chemical/x-pdb"},
      {".ent", "chemical/x-pdb"},
      {".cif", "chemical/x-mmcif"},
      {".cml", "chemical/x-cml"},
      {".gz", "application/gzip"},
      // Compressed X3D and VRML go as the gzip they are (no Content-Encoding): the page and
      // X3D browsers inflate them, as they do a file opened from disk.
      {".x3dz", "application/gzip"},
      {".x3dvz", "application/gzip"},
      {".wrz", "application/gzip"},
      {".xsl", "application/xslt+xml"},
  }};
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const auto& [e, type] : kTypes)
    if (e == ext) return type;
  return "application/octet-stream";
}

}  // namespace sx3d::muse
