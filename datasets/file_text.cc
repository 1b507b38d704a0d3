#include "datasets/file_text.h"

#include <filesystem>
#include <fstream>

namespace castbench::datasets {

std::string ReadFileText(const std::string& path) {
  // A directory opens as a stream on Linux and reads as nothing (or, sized by seeking, as
  // 2^63 bytes): name it before reading.
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st))
    throw FormatError(path, 0, "cannot open file (not found)");
  if (std::filesystem::is_directory(st)) throw FormatError(path, 0, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError(path, 0, "cannot open file");
  // Sized once from the file and read into place: a scan of millions of points is one
  // allocation, not a stream's doubling buffer copied out again. A file that grows while read
  // is taken to its end by the loop below.
  std::string text;
  const auto size = std::filesystem::is_regular_file(st) ? std::filesystem::file_size(path, ec)
                                                         : std::uintmax_t{0};
  if (!ec && size > 0) {
    text.resize(static_cast<std::size_t>(size));
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw FormatError(path, 0, "cannot read file");
  if (in) {  // not at the end yet (a pipe, or a file that grew)
    char buf[1 << 16];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
      text.append(buf, static_cast<std::size_t>(in.gcount()));
      if (in.eof()) break;
    }
    if (in.bad()) throw FormatError(path, 0, "cannot read file");
  }
  return text;
}

}  // namespace castbench::datasets
