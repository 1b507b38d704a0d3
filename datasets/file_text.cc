#include "datasets/file_text.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace castbench::datasets {

std::string ReadFileText(const std::string& path) {
  // A directory opens as a stream on Linux and reads as nothing (or, sized by seeking, as
  // 2^63 bytes): name it before reading.
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw FormatError(path, 0, "cannot open file (not found)");
  if (std::filesystem::is_directory(st)) throw FormatError(path, 0, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError(path, 0, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw FormatError(path, 0, "cannot read file");
  return ss.str();
}

}  // namespace castbench::datasets
