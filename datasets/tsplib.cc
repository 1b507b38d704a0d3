#include "datasets/tsplib.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "datasets/file_text.h"

namespace castbench::datasets {

namespace {

std::string Trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// A cursor over whitespace-separated tokens that knows each token's line.
class Tokens {
 public:
  Tokens(const std::vector<std::string>& lines, std::size_t first_line, const std::string& file)
      : lines_(lines), line_(first_line), file_(file) {}

  // Next token, or empty at the end of the file or at "EOF".
  std::string Next() {
    while (line_ < lines_.size()) {
      const std::string& l = lines_[line_];
      while (pos_ < l.size() && std::isspace(static_cast<unsigned char>(l[pos_]))) ++pos_;
      if (pos_ < l.size()) {
        std::size_t e = pos_;
        while (e < l.size() && !std::isspace(static_cast<unsigned char>(l[e]))) ++e;
        std::string tok = l.substr(pos_, e - pos_);
        pos_ = e;
        token_line_ = static_cast<long>(line_) + 1;
        return tok;
      }
      ++line_;
      pos_ = 0;
    }
    token_line_ = static_cast<long>(lines_.size());
    return {};
  }

  double Number(const char* what) {
    const std::string tok = Next();
    if (tok.empty() || tok == "EOF") {
      throw FormatError(file_, token_line_, std::string("file ends early: expected ") + what);
    }
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0' || errno == ERANGE) {
      throw FormatError(file_, token_line_,
                        std::string("expected a number for ") + what + ", found '" + tok + "'");
    }
    if (!std::isfinite(v)) {
      throw FormatError(file_, token_line_, std::string("non-finite value for ") + what);
    }
    return v;
  }

  long line() const { return token_line_; }
  std::size_t next_line_index() const { return pos_ == 0 ? line_ : line_ + 1; }

 private:
  const std::vector<std::string>& lines_;
  std::size_t line_;
  std::size_t pos_ = 0;
  long token_line_ = 0;
  const std::string& file_;
};

std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string cur;
  for (char c : text) {
    if (c == '\n') {
      lines.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) lines.push_back(cur);
  return lines;
}

struct Header {
  std::map<std::string, std::string> keys;
  std::string section;       // the first data section's keyword
  std::size_t section_line;  // index of the line after the section keyword
};

Header ReadHeader(const std::vector<std::string>& lines, const std::string& file,
                  const std::vector<std::string>& sections) {
  Header h;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string line = Trim(lines[i]);
    if (line.empty()) continue;
    const std::string up = Upper(line);
    for (const auto& s : sections) {
      if (up == s || up.rfind(s + " ", 0) == 0 || up.rfind(s + ":", 0) == 0) {
        h.section = s;
        h.section_line = i + 1;
        return h;
      }
    }
    if (up == "EOF") break;
    const auto colon = line.find(':');
    if (colon == std::string::npos) {
      throw FormatError(file, static_cast<long>(i) + 1,
                        "expected 'KEY : VALUE' or a data section, found '" + line + "'");
    }
    h.keys[Upper(Trim(line.substr(0, colon)))] = Trim(line.substr(colon + 1));
  }
  throw FormatError(file, static_cast<long>(lines.size()),
                    "no data section (expected one of NODE_COORD_SECTION, EDGE_WEIGHT_SECTION, "
                    "TOUR_SECTION)");
}

int Dimension(const Header& h, const std::string& file) {
  auto it = h.keys.find("DIMENSION");
  if (it == h.keys.end()) throw FormatError(file, 0, "missing DIMENSION");
  char* end = nullptr;
  const long n = std::strtol(it->second.c_str(), &end, 10);
  if (end == it->second.c_str() || *end != '\0' || n < 1 || n > 10'000'000) {
    throw FormatError(file, 0, "DIMENSION must be a positive integer, found '" + it->second + "'");
  }
  return static_cast<int>(n);
}

std::string Key(const Header& h, const std::string& k) {
  auto it = h.keys.find(k);
  return it == h.keys.end() ? std::string() : Upper(it->second);
}

// Fills the symmetric matrix from an EXPLICIT section in the given layout.
std::vector<double> ReadMatrix(Tokens& tok, int n, const std::string& format,
                               const std::string& file) {
  std::vector<double> m(static_cast<std::size_t>(n) * n, 0.0);
  auto set = [&](int i, int j, double v) {
    m[static_cast<std::size_t>(i) * n + j] = v;
    m[static_cast<std::size_t>(j) * n + i] = v;
  };
  // Row-wise layouts of a symmetric matrix; the column-wise ones are their transposes.
  std::string f = format;
  if (f == "UPPER_COL")
    f = "LOWER_ROW";
  else if (f == "LOWER_COL")
    f = "UPPER_ROW";
  else if (f == "UPPER_DIAG_COL")
    f = "LOWER_DIAG_ROW";
  else if (f == "LOWER_DIAG_COL")
    f = "UPPER_DIAG_ROW";
  if (f == "FULL_MATRIX") {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double v = tok.Number("a FULL_MATRIX entry");
        if (j < i && m[static_cast<std::size_t>(i) * n + j] != v) {
          throw FormatError(file, tok.line(),
                            "FULL_MATRIX is not symmetric at (" + std::to_string(i + 1) + ", " +
                                std::to_string(j + 1) + ")");
        }
        if (j >= i) set(i, j, v);
      }
  } else if (f == "UPPER_ROW") {
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) set(i, j, tok.Number("an UPPER_ROW entry"));
  } else if (f == "LOWER_ROW") {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j) set(i, j, tok.Number("a LOWER_ROW entry"));
  } else if (f == "UPPER_DIAG_ROW") {
    for (int i = 0; i < n; ++i)
      for (int j = i; j < n; ++j) set(i, j, tok.Number("an UPPER_DIAG_ROW entry"));
  } else if (f == "LOWER_DIAG_ROW") {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j) set(i, j, tok.Number("a LOWER_DIAG_ROW entry"));
  } else {
    throw FormatError(file, 0, "unsupported EDGE_WEIGHT_FORMAT '" + format + "'");
  }
  for (int i = 0; i < n; ++i) {
    if (m[static_cast<std::size_t>(i) * n + i] != 0.0) {
      throw FormatError(file, 0, "diagonal entry " + std::to_string(i + 1) + " is not zero");
    }
  }
  for (double v : m) {
    if (v < 0) throw FormatError(file, 0, "negative edge weight");
  }
  return m;
}

}  // namespace

TsplibInstance ParseTsplib(const std::string& text, const std::string& file) {
  const std::vector<std::string> lines = SplitLines(text);
  if (lines.empty()) throw FormatError(file, 0, "empty file");
  const Header h = ReadHeader(lines, file, {"NODE_COORD_SECTION", "EDGE_WEIGHT_SECTION"});
  TsplibInstance out;
  out.name = h.keys.count("NAME") ? h.keys.at("NAME") : file;
  out.comment = h.keys.count("COMMENT") ? h.keys.at("COMMENT") : "";
  const std::string type = Key(h, "TYPE");
  if (!type.empty() && type != "TSP") {
    throw FormatError(file, 0, "TYPE '" + type + "' is not supported (symmetric TSP only)");
  }
  out.dimension = Dimension(h, file);
  const int n = out.dimension;
  out.edge_weight_type = Key(h, "EDGE_WEIGHT_TYPE");
  out.edge_weight_format = Key(h, "EDGE_WEIGHT_FORMAT");
  Tokens tok(lines, h.section_line, file);
  const std::string& wt = out.edge_weight_type;
  if (wt == "EXPLICIT") {
    if (h.section != "EDGE_WEIGHT_SECTION") {
      throw FormatError(file, static_cast<long>(h.section_line),
                        "EDGE_WEIGHT_TYPE EXPLICIT needs an EDGE_WEIGHT_SECTION first");
    }
    auto m = ReadMatrix(tok, n, out.edge_weight_format, file);
    out.instance = tour::Instance::FromMatrix(std::move(m), n, out.name);
    return out;
  }
  tour::Metric metric;
  if (wt == "EUC_2D")
    metric = tour::Metric::kEuc2d;
  else if (wt == "CEIL_2D")
    metric = tour::Metric::kCeil2d;
  else if (wt == "ATT")
    metric = tour::Metric::kAtt;
  else if (wt == "GEO")
    metric = tour::Metric::kGeo;
  else if (wt.empty())
    throw FormatError(file, 0, "missing EDGE_WEIGHT_TYPE");
  else
    throw FormatError(file, 0, "unsupported EDGE_WEIGHT_TYPE '" + wt + "'");
  if (h.section != "NODE_COORD_SECTION") {
    throw FormatError(file, static_cast<long>(h.section_line),
                      "EDGE_WEIGHT_TYPE " + wt + " needs a NODE_COORD_SECTION");
  }
  Points3 pts(n, Vec3::Zero());
  std::vector<char> seen(n, 0);
  for (int k = 0; k < n; ++k) {
    const std::string id_tok = tok.Next();
    if (id_tok.empty() || id_tok == "EOF") {
      throw FormatError(file, tok.line(),
                        "NODE_COORD_SECTION ends after " + std::to_string(k) + " of " +
                            std::to_string(n) + " nodes (truncated file?)");
    }
    char* end = nullptr;
    const long id = std::strtol(id_tok.c_str(), &end, 10);
    if (end == id_tok.c_str() || *end != '\0' || id < 1 || id > n) {
      throw FormatError(
          file, tok.line(),
          "expected a node number 1.." + std::to_string(n) + ", found '" + id_tok + "'");
    }
    if (seen[id - 1]) {
      throw FormatError(file, tok.line(), "node " + std::to_string(id) + " appears twice");
    }
    seen[id - 1] = 1;
    const double x = tok.Number("an x coordinate");
    const double y = tok.Number("a y coordinate");
    pts[id - 1] = Vec3(x, y, 0.0);
  }
  out.instance = tour::Instance::FromPoints(std::move(pts), metric, out.name);
  return out;
}

TsplibInstance ReadTsplib(const std::string& path) { return ParseTsplib(ReadFileText(path), path); }

std::vector<int> ParseTsplibTour(const std::string& text, const std::string& file) {
  const std::vector<std::string> lines = SplitLines(text);
  if (lines.empty()) throw FormatError(file, 0, "empty file");
  const Header h = ReadHeader(lines, file, {"TOUR_SECTION"});
  // DIMENSION is optional in tour files (rd100.opt.tour has none): then the tour must be a
  // permutation of 1..k for the k nodes it lists.
  const int n = h.keys.count("DIMENSION") ? Dimension(h, file) : -1;
  Tokens tok(lines, h.section_line, file);
  std::vector<int> order;
  std::vector<char> seen(n > 0 ? n : 0, 0);
  while (true) {
    const std::string t = tok.Next();
    if (t.empty() || t == "EOF") {
      throw FormatError(file, tok.line(), "TOUR_SECTION is not closed by -1 (truncated file?)");
    }
    char* end = nullptr;
    const long v = std::strtol(t.c_str(), &end, 10);
    if (end == t.c_str() || *end != '\0') {
      throw FormatError(file, tok.line(), "expected a node number, found '" + t + "'");
    }
    if (v == -1) break;
    if (n < 0 && v >= 1 && v <= 10'000'000 && v > static_cast<long>(seen.size())) {
      seen.resize(static_cast<std::size_t>(v), 0);
    }
    if (v < 1 || v > static_cast<long>(seen.size()) || seen[v - 1]) {
      throw FormatError(file, tok.line(),
                        "node " + t + " is out of range or repeated" +
                            (n > 0 ? " (DIMENSION " + std::to_string(n) + ")" : std::string()));
    }
    seen[v - 1] = 1;
    order.push_back(static_cast<int>(v - 1));
  }
  if (order.size() != seen.size()) {
    throw FormatError(file, tok.line(),
                      "tour has " + std::to_string(order.size()) + " nodes, expected " +
                          std::to_string(seen.size()));
  }
  return order;
}

std::vector<int> ReadTsplibTour(const std::string& path) {
  return ParseTsplibTour(ReadFileText(path), path);
}

}  // namespace castbench::datasets
