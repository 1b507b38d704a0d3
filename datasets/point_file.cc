#include "datasets/point_file.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "datasets/file_text.h"

namespace castbench::datasets {

namespace {

// Splits a line on blanks and commas.
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',' || std::isspace(static_cast<unsigned char>(c))) {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

double ParseNumber(const std::string& tok, const std::string& file, long line) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(tok.c_str(), &end);
  if (end == tok.c_str() || *end != '\0' || errno == ERANGE) {
    throw FormatError(file, line, "expected a number, found '" + tok + "'");
  }
  if (!std::isfinite(v)) throw FormatError(file, line, "coordinate '" + tok + "' is not finite");
  return v;
}

template <typename Fn>
void ForEachLine(const std::string& text, Fn fn) {
  long line_no = 0;
  std::size_t b = 0;
  while (b <= text.size()) {
    std::size_t e = text.find('\n', b);
    if (e == std::string::npos) e = text.size();
    std::string line = text.substr(b, e - b);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    ++line_no;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    fn(line, line_no);
    if (e == text.size()) break;
    b = e + 1;
  }
}

}  // namespace

std::string Extension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

PointFile ParseXyz(const std::string& text, const std::string& file) {
  PointFile out;
  int dims = 0;
  long first_line = 0;
  ForEachLine(text, [&](const std::string& line, long no) {
    const auto f = Fields(line);
    if (f.empty()) return;
    // A header row of names (x,y,z) on the first data line of a CSV is skipped.
    if (out.points.empty() && dims == 0 && !f[0].empty() &&
        std::isalpha(static_cast<unsigned char>(f[0][0])) && f[0] != "nan" && f[0] != "inf" &&
        f[0] != "NaN") {
      bool all_alpha = true;
      for (const auto& s : f) all_alpha &= std::isalpha(static_cast<unsigned char>(s[0])) != 0;
      if (all_alpha) return;
    }
    if (f.size() != 2 && f.size() != 3) {
      throw FormatError(
          file, no, "expected 2 or 3 coordinates, found " + std::to_string(f.size()) + " fields");
    }
    const int d = static_cast<int>(f.size());
    if (dims == 0) {
      dims = d;
      first_line = no;
    } else if (d != dims) {
      throw FormatError(file, no,
                        "has " + std::to_string(d) + " coordinates but line " +
                            std::to_string(first_line) + " has " + std::to_string(dims));
    }
    Vec3 p = Vec3::Zero();
    for (int i = 0; i < d; ++i) p[i] = ParseNumber(f[i], file, no);
    out.points.push_back(p);
  });
  if (out.points.empty()) throw FormatError(file, 0, "no points in file");
  out.dims = dims;
  return out;
}

PointFile ParseNistDs(const std::string& text, const std::string& file) {
  PointFile out;
  long expected = -1;
  ForEachLine(text, [&](const std::string& line, long no) {
    const auto f = Fields(line);
    if (f.empty()) return;
    if (expected < 0) {
      char* end = nullptr;
      expected = std::strtol(f[0].c_str(), &end, 10);
      if (f.size() != 1 || *end != '\0' || expected < 1) {
        throw FormatError(file, no, "first line must be the number of points");
      }
      // Reserve no more than the text can hold (a point line has at least 6 bytes): the
      // count is unchecked until the end (fuzz_nist_ds: "9191191" reserved 220 MB).
      out.points.reserve(std::min(static_cast<std::size_t>(expected), text.size() / 6 + 1));
      return;
    }
    if (f.size() != 3) {
      throw FormatError(file, no, "expected x y z, found " + std::to_string(f.size()) + " fields");
    }
    if (static_cast<long>(out.points.size()) >= expected) {
      throw FormatError(file, no, "more points than the count " + std::to_string(expected));
    }
    out.points.emplace_back(ParseNumber(f[0], file, no), ParseNumber(f[1], file, no),
                            ParseNumber(f[2], file, no));
  });
  if (expected < 0) throw FormatError(file, 0, "empty file");
  if (static_cast<long>(out.points.size()) != expected) {
    throw FormatError(file, 0,
                      "file ends after " + std::to_string(out.points.size()) + " of " +
                          std::to_string(expected) + " points (truncated?)");
  }
  out.dims = 3;
  return out;
}

PointFile ReadPlainPointFile(const std::string& path) {
  const std::string ext = Extension(path);
  if (ext == ".xyz" || ext == ".txt" || ext == ".csv") return ParseXyz(ReadFileText(path), path);
  if (ext == ".ds") return ParseNistDs(ReadFileText(path), path);
  throw FormatError(
      path, 0,
      "unknown point-file extension '" + ext + "' (expected .xyz .txt .csv .ds .ply .pcd)");
}

}  // namespace castbench::datasets
