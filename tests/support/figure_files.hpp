// Checks of the figure files the commands write (moto/bridge/gnuplot.hpp, draw_png_and_svg): a
// PNG starts with the PNG signature, an SVG is an XML document whose root element is <svg>, closed
// at its end; and the figure files of a directory.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace moto::test {

/// The bytes of a file (empty when it cannot be read: every signature check then fails).
inline std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The 8-byte PNG signature (ISO/IEC 15948 sec. 5.2) and more than a header (some image data).
inline bool is_png(const std::string& b) { return b.size() > 1000 && b.compare(0, 8, "\x89PNG\r\n\x1a\n", 8) == 0; }

/// An XML declaration, the <svg root element, its closing tag at the end (the file is complete).
inline bool is_svg(const std::string& b) {
  const std::size_t close = b.rfind("</svg>");
  return b.rfind("<?xml", 0) == 0 && b.find("<svg ") != std::string::npos && close != std::string::npos &&
         b.find_first_not_of(" \r\n", close + 6) == std::string::npos;
}

/// The names (relative to dir, sorted) of the files under dir ending in `ext` (".png", ".svg").
inline std::vector<std::string> files_ending(const std::filesystem::path& dir, const std::string& ext) {
  std::vector<std::string> v;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ext) v.push_back(std::filesystem::relative(e.path(), dir).generic_string());
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace moto::test
