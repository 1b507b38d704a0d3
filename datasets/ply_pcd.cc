// PLY and PCD files. Both are read here from memory by castbench's own parsers, which check
// every count in a header against the bytes that follow before allocating anything (PCL's
// readers accept truncated files and wrong counts, and allocate what a header asks for);
// PCD's binary_compressed data is unpacked with PCL's LZF decoder. Files are written through
// PCL (the only file that includes PCL), and ReadPlyDataPcl reads through PCL's PLY parser for
// comparison.
#include <pcl/PCLPointCloud2.h>
#include <pcl/io/lzf.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

#include "datasets/file_text.h"
#include "datasets/point_cloud.h"
#include "datasets/point_file.h"
#include "datasets/tsplib.h"

namespace castbench::datasets {

namespace {

pcl::PCLPointCloud2 ToBlob(const CloudFile& c) {
  const std::size_t n = c.xyz.size();
  if (static_cast<std::size_t>(c.width) * c.height != n) {
    throw std::invalid_argument("cloud grid does not match its size");
  }
  pcl::PCLPointCloud2 b;
  b.width = static_cast<std::uint32_t>(c.width);
  b.height = static_cast<std::uint32_t>(c.height);
  auto field = [&](const char* name, std::uint32_t offset, std::uint8_t type) {
    pcl::PCLPointField f;
    f.name = name;
    f.offset = offset;
    f.datatype = type;
    f.count = 1;
    b.fields.push_back(f);
  };
  field("x", 0, pcl::PCLPointField::FLOAT32);
  field("y", 4, pcl::PCLPointField::FLOAT32);
  field("z", 8, pcl::PCLPointField::FLOAT32);
  std::uint32_t step = 12;
  const bool has_s = !c.surface.empty(), has_b = !c.boundary.empty();
  if (has_s) field("surface", step, pcl::PCLPointField::INT32), step += 4;
  if (has_b) field("boundary", step, pcl::PCLPointField::UINT8), step += 1;
  b.point_step = step;
  b.row_step = step * b.width;
  b.is_dense = true;
  b.data.resize(static_cast<std::size_t>(step) * n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint8_t* p = b.data.data() + i * step;
    std::memcpy(p, c.xyz[i].data(), 12);
    if (!c.xyz[i].allFinite()) b.is_dense = false;
    std::uint32_t o = 12;
    if (has_s) std::memcpy(p + o, &c.surface[i], 4), o += 4;
    if (has_b) p[o] = c.boundary[i];
  }
  return b;
}

double FieldValue(const std::uint8_t* p, std::uint8_t type) {
  switch (type) {
    case pcl::PCLPointField::INT8: {
      std::int8_t v;
      std::memcpy(&v, p, 1);
      return v;
    }
    case pcl::PCLPointField::UINT8: {
      std::uint8_t v;
      std::memcpy(&v, p, 1);
      return v;
    }
    case pcl::PCLPointField::INT16: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    case pcl::PCLPointField::UINT16: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    case pcl::PCLPointField::INT32: {
      std::int32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case pcl::PCLPointField::UINT32: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case pcl::PCLPointField::FLOAT32: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case pcl::PCLPointField::FLOAT64: {
      double v;
      std::memcpy(&v, p, 8);
      return v;
    }
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

// A property of fixed-size records: byte offset and PCL datatype code.
struct FieldAt {
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;
};

// Points from n records of `step` bytes at `data` (little endian); f: x, y, z, surface,
// boundary (the last two optional, datatype 0 when absent).
CloudData FromRecords(const std::uint8_t* data, std::size_t n, std::size_t step,
                      const FieldAt (&f)[5], const std::string& path) {
  CloudData c;
  c.xyz.resize(n);
  if (f[3].datatype) c.surface.resize(n);
  if (f[4].datatype) c.boundary.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = data + i * step;
    for (int k = 0; k < 3; ++k) c.xyz[i][k] = FieldValue(p + f[k].offset, f[k].datatype);
    if (f[3].datatype) {
      const double v = FieldValue(p + f[3].offset, f[3].datatype);
      if (!std::isfinite(v) || v != std::floor(v)) {
        throw FormatError(path, 0, "point " + std::to_string(i) + ": 'surface' is not an integer");
      }
      c.surface[i] = static_cast<std::int32_t>(v);
    }
    if (f[4].datatype) {
      const double v = FieldValue(p + f[4].offset, f[4].datatype);
      if (v != 0 && v != 1) {
        throw FormatError(path, 0, "point " + std::to_string(i) + ": 'boundary' must be 0 or 1");
      }
      c.boundary[i] = static_cast<std::uint8_t>(v);
    }
  }
  return c;
}

const char* const kFieldNames[5] = {"x", "y", "z", "surface", "boundary"};

CloudData FromBlob(const pcl::PCLPointCloud2& b, const std::string& path, std::size_t expected) {
  const std::size_t n = static_cast<std::size_t>(b.width) * b.height;
  if (n != expected) {
    throw FormatError(path, 0,
                      "header declares " + std::to_string(expected) + " points but " +
                          std::to_string(n) + " were read");
  }
  if (b.data.size() < n * b.point_step) {
    throw FormatError(
        path, 0, "data ends before the " + std::to_string(n) + " declared points (truncated?)");
  }
  FieldAt f[5];
  for (const auto& field : b.fields) {
    for (int k = 0; k < 5; ++k) {
      if (field.name == kFieldNames[k]) f[k] = {field.offset, field.datatype};
    }
  }
  for (int k = 0; k < 3; ++k) {
    if (!f[k].datatype)
      throw FormatError(path, 0, std::string("no '") + kFieldNames[k] + "' property");
  }
  CloudData c = FromRecords(b.data.data(), n, b.point_step, f, path);
  c.width = static_cast<int>(b.width);
  c.height = static_cast<int>(b.height);
  return c;
}

// ---------------------------------------------------------------------------------------
// The readers. Everything is validated against the bytes that are there before anything is
// allocated: a count in a header can only ask for as many entries as the data can hold.

enum class Scalar : std::uint8_t {
  kNone,
  kI8,
  kU8,
  kI16,
  kU16,
  kI32,
  kU32,
  kI64,
  kU64,
  kF32,
  kF64
};

std::size_t ScalarSize(Scalar t) {
  switch (t) {
    case Scalar::kI8:
    case Scalar::kU8:
      return 1;
    case Scalar::kI16:
    case Scalar::kU16:
      return 2;
    case Scalar::kI32:
    case Scalar::kU32:
    case Scalar::kF32:
      return 4;
    case Scalar::kI64:
    case Scalar::kU64:
    case Scalar::kF64:
      return 8;
    case Scalar::kNone:
      break;
  }
  return 0;
}

bool IsInteger(Scalar t) { return t != Scalar::kF32 && t != Scalar::kF64 && t != Scalar::kNone; }

Scalar PlyScalar(const std::string& t) {
  static const std::map<std::string, Scalar> types = {
      {"char", Scalar::kI8},    {"int8", Scalar::kI8},     {"uchar", Scalar::kU8},
      {"uint8", Scalar::kU8},   {"short", Scalar::kI16},   {"int16", Scalar::kI16},
      {"ushort", Scalar::kU16}, {"uint16", Scalar::kU16},  {"int", Scalar::kI32},
      {"int32", Scalar::kI32},  {"uint", Scalar::kU32},    {"uint32", Scalar::kU32},
      {"float", Scalar::kF32},  {"float32", Scalar::kF32}, {"double", Scalar::kF64},
      {"float64", Scalar::kF64}};
  auto it = types.find(t);
  return it == types.end() ? Scalar::kNone : it->second;
}

// A binary value (little endian unless `swap`) as a double.
double Decode(const char* p, Scalar t, bool swap) {
  unsigned char raw[8] = {0};
  const std::size_t n = ScalarSize(t);
  std::memcpy(raw, p, n);
  if (swap) std::reverse(raw, raw + n);
  auto get = [&raw](auto v) {
    std::memcpy(&v, raw, sizeof v);
    return static_cast<double>(v);
  };
  switch (t) {
    case Scalar::kI8:
      return get(std::int8_t{});
    case Scalar::kU8:
      return get(std::uint8_t{});
    case Scalar::kI16:
      return get(std::int16_t{});
    case Scalar::kU16:
      return get(std::uint16_t{});
    case Scalar::kI32:
      return get(std::int32_t{});
    case Scalar::kU32:
      return get(std::uint32_t{});
    case Scalar::kI64:
      return get(std::int64_t{});
    case Scalar::kU64:
      return get(std::uint64_t{});
    case Scalar::kF32:
      return get(float{});
    case Scalar::kF64:
      return get(double{});
    case Scalar::kNone:
      break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// A text token as a value of type t: floats as the file's precision (strtof for float, so an
// ascii float reads as the same float a binary file would hold), integers exactly and in the
// type's range. False if the token is not such a number.
bool ParseToken(std::string_view tok, Scalar t, double* out) {
  char buf[80];
  if (tok.empty() || tok.size() >= sizeof buf) return false;
  std::memcpy(buf, tok.data(), tok.size());
  buf[tok.size()] = '\0';
  char* end = nullptr;
  if (t == Scalar::kF32) {
    *out = static_cast<double>(std::strtof(buf, &end));
    return end == buf + tok.size();
  }
  const double v = std::strtod(buf, &end);
  if (end != buf + tok.size()) return false;
  *out = v;
  if (t == Scalar::kF64) return true;
  if (!std::isfinite(v) || v != std::floor(v)) return false;
  double lo = 0, hi = 0;
  switch (t) {
    case Scalar::kI8:
      lo = -128, hi = 127;
      break;
    case Scalar::kU8:
      hi = 255;
      break;
    case Scalar::kI16:
      lo = -32768, hi = 32767;
      break;
    case Scalar::kU16:
      hi = 65535;
      break;
    case Scalar::kI32:
      lo = -2147483648.0, hi = 2147483647.0;
      break;
    case Scalar::kU32:
      hi = 4294967295.0;
      break;
    case Scalar::kI64:
      lo = -9.2233720368547758e18, hi = 9.2233720368547758e18;
      break;
    default:
      hi = 1.8446744073709552e19;
  }
  return v >= lo && v <= hi;
}

// Blank-separated tokens of text[begin, end).
class TokenCursor {
 public:
  TokenCursor(const std::string& text, std::size_t begin, std::size_t end)
      : text_(text), i_(begin), end_(end) {}
  bool Next(std::string_view* tok) {
    while (i_ < end_ && std::isspace(static_cast<unsigned char>(text_[i_]))) ++i_;
    if (i_ >= end_) return false;
    std::size_t j = i_;
    while (j < end_ && !std::isspace(static_cast<unsigned char>(text_[j]))) ++j;
    *tok = std::string_view(text_.data() + i_, j - i_);
    i_ = j;
    return true;
  }
  std::size_t Remaining() {
    std::size_t n = 0;
    std::string_view t;
    while (Next(&t)) ++n;
    return n;
  }

 private:
  const std::string& text_;
  std::size_t i_, end_;
};

// An unsigned decimal count (header fields); false on anything else or above `max`.
bool ParseCount(const std::string& tok, std::uint64_t max, std::uint64_t* out) {
  if (tok.empty() || tok.size() > 19) return false;
  std::uint64_t v = 0;
  for (char ch : tok) {
    if (ch < '0' || ch > '9') return false;
    v = v * 10 + static_cast<std::uint64_t>(ch - '0');
  }
  if (v > max) return false;
  *out = v;
  return true;
}

std::string Quote(std::string_view s) {
  std::string q = "'";
  for (char ch : s.substr(0, 40)) q += std::isprint(static_cast<unsigned char>(ch)) ? ch : '?';
  if (s.size() > 40) q += "...";
  return q + "'";
}

// The next line of text from *pos (without its '\n' or '\r'); false at the end.
bool NextLine(const std::string& text, std::size_t* pos, std::string* line) {
  if (*pos >= text.size()) return false;
  std::size_t eol = text.find('\n', *pos);
  if (eol == std::string::npos) eol = text.size();
  line->assign(text, *pos, eol - *pos);
  if (!line->empty() && line->back() == '\r') line->pop_back();
  *pos = eol + 1;
  return true;
}

std::vector<std::string> Words(const std::string& line) {
  std::vector<std::string> w;
  std::istringstream ls(line);
  std::string t;
  while (ls >> t) w.push_back(t);
  return w;
}

// Stores the fields of entry i that the cloud keeps (x y z surface boundary; slot -1 absent).
struct Slots {
  int k[5] = {-1, -1, -1, -1, -1};
  bool labels_s() const { return k[3] >= 0; }
  bool labels_b() const { return k[4] >= 0; }
};

void StoreEntry(CloudData* c, std::size_t i, const double* v, const Slots& s,
                const std::string& path) {
  for (int a = 0; a < 3; ++a) c->xyz[i][a] = v[s.k[a]];
  if (s.labels_s()) {
    const double x = v[s.k[3]];
    if (!std::isfinite(x) || x != std::floor(x) || x < -2147483648.0 || x > 2147483647.0) {
      throw FormatError(path, 0, "point " + std::to_string(i) + ": 'surface' is not an integer");
    }
    c->surface[i] = static_cast<std::int32_t>(x);
  }
  if (s.labels_b()) {
    const double x = v[s.k[4]];
    if (x != 0 && x != 1) {
      throw FormatError(path, 0, "point " + std::to_string(i) + ": 'boundary' must be 0 or 1");
    }
    c->boundary[i] = static_cast<std::uint8_t>(x);
  }
}

void Allocate(CloudData* c, std::size_t n, const Slots& s) {
  c->xyz.assign(n, Vec3::Zero());
  if (s.labels_s()) c->surface.assign(n, 0);
  if (s.labels_b()) c->boundary.assign(n, 0);
}

void CheckGrid(std::uint64_t width, std::uint64_t height, const std::string& path) {
  const std::uint64_t kMax = static_cast<std::uint64_t>(std::numeric_limits<int>::max());
  if (width > kMax || height > kMax) throw FormatError(path, 0, "grid size out of range");
}

// ---- PLY

struct PlyProperty {
  std::string name;
  bool list = false;
  Scalar type = Scalar::kNone, count_type = Scalar::kNone;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> props;
  std::size_t min_bytes = 0;  // binary: bytes of one entry with every list empty
};

// Reads a whole PLY file (ascii, binary little or big endian). Organised clouds carry a
// range_grid element (one list of 0 or 1 vertex index per pixel, in increasing order) and
// their grid size in 'obj_info num_cols' / 'obj_info num_rows', as PCL writes them.
CloudData ParsePly(const std::string& text, const std::string& path) {
  std::size_t pos = 0;
  std::string line;
  long line_no = 0;
  if (!NextLine(text, &pos, &line) || line != "ply") {
    throw FormatError(path, 1, "not a PLY file (first line must be 'ply')");
  }
  ++line_no;
  std::string format;
  std::vector<PlyElement> elements;
  std::uint64_t cols = 0, rows = 0;
  bool end_header = false;
  while (NextLine(text, &pos, &line)) {
    ++line_no;
    const auto w = Words(line);
    if (w.empty()) continue;
    const std::string& key = w[0];
    if (key == "end_header") {
      end_header = true;
      break;
    }
    if (key == "format") {
      if (!format.empty()) throw FormatError(path, line_no, "second 'format' line");
      if (w.size() < 2) throw FormatError(path, line_no, "'format' without a format");
      format = w[1];
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") {
        throw FormatError(path, line_no, "unknown PLY format " + Quote(format));
      }
    } else if (key == "element") {
      PlyElement e;
      if (w.size() != 3 ||
          !ParseCount(w[2], std::numeric_limits<std::uint64_t>::max() / 2, &e.count)) {
        throw FormatError(path, line_no, "bad element line " + Quote(line));
      }
      e.name = w[1];
      for (const auto& o : elements) {
        if (o.name == e.name) throw FormatError(path, line_no, "second element " + Quote(e.name));
      }
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) throw FormatError(path, line_no, "property before any element");
      PlyProperty p;
      if (w.size() == 5 && w[1] == "list") {
        p.list = true;
        p.count_type = PlyScalar(w[2]);
        p.type = PlyScalar(w[3]);
        p.name = w[4];
        if (!IsInteger(p.count_type) || ScalarSize(p.count_type) > 4 || p.type == Scalar::kNone) {
          throw FormatError(path, line_no, "bad list property " + Quote(line));
        }
      } else if (w.size() == 3 && w[1] != "list") {
        p.type = PlyScalar(w[1]);
        p.name = w[2];
        if (p.type == Scalar::kNone) {
          throw FormatError(path, line_no, "unknown property type " + Quote(w[1]));
        }
      } else {
        throw FormatError(path, line_no, "bad property line " + Quote(line));
      }
      auto& e = elements.back();
      for (const auto& o : e.props) {
        if (o.name == p.name) throw FormatError(path, line_no, "second property " + Quote(p.name));
      }
      e.min_bytes += ScalarSize(p.list ? p.count_type : p.type);
      e.props.push_back(p);
    } else if (key == "obj_info") {
      std::uint64_t v = 0;
      if (w.size() == 3 && (w[1] == "num_cols" || w[1] == "num_rows")) {
        if (!ParseCount(w[2], std::numeric_limits<int>::max(), &v)) {
          throw FormatError(path, line_no, "bad " + w[1] + " value " + Quote(w[2]));
        }
        (w[1] == "num_cols" ? cols : rows) = v;
      }
    } else if (key != "comment") {
      throw FormatError(path, line_no, "unexpected header line " + Quote(line));
    }
  }
  if (!end_header) throw FormatError(path, 0, "no 'end_header' line");
  if (format.empty()) throw FormatError(path, 0, "no 'format' line");
  const PlyElement* vertex = nullptr;
  const PlyElement* grid = nullptr;
  for (const auto& e : elements) {
    if (e.props.empty() && e.count > 0) {
      throw FormatError(path, 0, "element " + Quote(e.name) + " has no properties");
    }
    if (e.name == "vertex") vertex = &e;
    if (e.name == "range_grid") grid = &e;
  }
  if (!vertex) throw FormatError(path, 0, "no 'element vertex'");
  Slots slots;
  for (std::size_t k = 0; k < vertex->props.size(); ++k) {
    for (int j = 0; j < 5; ++j) {
      if (vertex->props[k].name != kFieldNames[j]) continue;
      if (vertex->props[k].list) {
        throw FormatError(
            path, 0,
            std::string("vertex property '") + kFieldNames[j] + "' is a list, expected a number");
      }
      slots.k[j] = static_cast<int>(k);
    }
  }
  for (int j = 0; j < 3; ++j) {
    if (slots.k[j] < 0) {
      throw FormatError(path, 0, std::string("vertex has no '") + kFieldNames[j] + "' property");
    }
  }
  if (vertex->count == 0) throw FormatError(path, 0, "no points in file (element vertex 0)");
  if (grid &&
      (grid->props.size() != 1 || !grid->props[0].list || !IsInteger(grid->props[0].type))) {
    throw FormatError(path, 0, "range_grid must have one list property of vertex indices");
  }
  const bool ascii = format == "ascii", swap = format == "binary_big_endian";
  const std::size_t bytes = text.size() - std::min(pos, text.size());
  // No element may declare more entries than its data can hold (ascii: one line each).
  for (const auto& e : elements) {
    const std::size_t per = ascii ? 2 : e.min_bytes;
    if (per > 0 && e.count > bytes / per) {
      throw FormatError(path, 0,
                        "element " + Quote(e.name) + " declares " + std::to_string(e.count) +
                            " entries but the data holds " + std::to_string(bytes) +
                            " bytes (truncated?)");
    }
  }
  CloudData c;
  Allocate(&c, vertex->count, slots);
  std::vector<std::int64_t> pixel_vertex;  // range_grid: vertex of each pixel, -1 if none
  if (grid) pixel_vertex.reserve(grid->count);
  std::uint64_t grid_vertices = 0;
  std::vector<double> values;
  // A bad label is reported after the walk: when a count in the header is wrong, the walk's
  // error (truncated, trailing data, range_grid) says so better than a label read off by one.
  std::optional<FormatError> label_error;
  auto store = [&](std::uint64_t i) {
    try {
      StoreEntry(&c, i, values.data(), slots, path);
    } catch (const FormatError& e) {
      if (!label_error) label_error = e;
    }
  };
  auto grid_entry = [&](std::uint64_t i, std::uint64_t count, double index, long lno) {
    if (count > 1) {
      throw FormatError(path, lno,
                        "range_grid entry " + std::to_string(i) + " lists " +
                            std::to_string(count) + " vertices");
    }
    if (count == 1) {
      if (index != static_cast<double>(grid_vertices)) {
        throw FormatError(path, lno,
                          "range_grid entry " + std::to_string(i) + " points to vertex " +
                              (std::isfinite(index) ? std::to_string(static_cast<long long>(index))
                                                    : std::string("?")) +
                              ", expected " + std::to_string(grid_vertices));
      }
      pixel_vertex.push_back(static_cast<std::int64_t>(grid_vertices++));
    } else {
      pixel_vertex.push_back(-1);
    }
  };
  if (!ascii) {
    const char* d = text.data();
    const std::size_t size = text.size();
    for (const auto& e : elements) {
      values.assign(e.props.size(), 0.0);
      const bool is_vertex = &e == vertex, is_grid = &e == grid;
      for (std::uint64_t i = 0; i < e.count; ++i) {
        auto truncated = [&]() {
          return FormatError(path, 0,
                             "data ends in element " + Quote(e.name) + " entry " +
                                 std::to_string(i) + " of " + std::to_string(e.count) +
                                 " (truncated?)");
        };
        for (std::size_t k = 0; k < e.props.size(); ++k) {
          const auto& p = e.props[k];
          if (!p.list) {
            const std::size_t n = ScalarSize(p.type);
            if (n > size - pos) throw truncated();
            if (is_vertex) values[k] = Decode(d + pos, p.type, swap);
            pos += n;
            continue;
          }
          const std::size_t cn = ScalarSize(p.count_type), vn = ScalarSize(p.type);
          if (cn > size - pos) throw truncated();
          const double count = Decode(d + pos, p.count_type, swap);
          pos += cn;
          if (count < 0) {
            throw FormatError(path, 0,
                              "element " + Quote(e.name) + " entry " + std::to_string(i) +
                                  ": negative list length");
          }
          const auto n = static_cast<std::uint64_t>(count);
          if (n > (size - pos) / vn) throw truncated();
          if (is_grid) grid_entry(i, n, n == 1 ? Decode(d + pos, p.type, swap) : 0.0, 0);
          pos += n * vn;
        }
        if (is_vertex) store(i);
      }
    }
    if (pos != size) {
      throw FormatError(path, 0,
                        "binary data holds " + std::to_string(bytes) +
                            " bytes but the header declares " +
                            std::to_string(bytes - (size - pos)) + " (trailing data)");
    }
  } else {
    long lno = line_no;
    for (const auto& e : elements) {
      values.assign(e.props.size(), 0.0);
      const bool is_vertex = &e == vertex, is_grid = &e == grid;
      for (std::uint64_t i = 0; i < e.count; ++i) {
        // The next non-blank line.
        std::size_t b = pos, eol = pos;
        bool found = false;
        while (pos < text.size()) {
          ++lno;
          b = pos;
          eol = text.find('\n', pos);
          if (eol == std::string::npos) eol = text.size();
          pos = eol + 1;
          TokenCursor probe(text, b, eol);
          std::string_view t;
          if (probe.Next(&t)) {
            found = true;
            break;
          }
        }
        if (!found) {
          throw FormatError(path, lno,
                            "file ends after " + std::to_string(i) + " of " +
                                std::to_string(e.count) + " " + e.name + " lines (truncated?)");
        }
        TokenCursor tc(text, b, eol);
        std::size_t wanted = 0;  // values the line must carry so far
        auto bad_count = [&](std::size_t found_values) {
          return FormatError(path, lno,
                             "expected " + std::to_string(wanted) + " values, found " +
                                 std::to_string(found_values));
        };
        std::size_t seen = 0;
        auto next = [&](Scalar t, double* v) {
          std::string_view tok;
          if (!tc.Next(&tok)) throw bad_count(seen);
          ++seen;
          if (!ParseToken(tok, t, v)) {
            throw FormatError(path, lno, "expected a number, found " + Quote(tok));
          }
        };
        for (std::size_t k = 0; k < e.props.size(); ++k) {
          const auto& p = e.props[k];
          ++wanted;
          if (!p.list) {
            next(p.type, &values[k]);
            continue;
          }
          double count = 0;
          next(p.count_type, &count);
          if (count < 0) throw FormatError(path, lno, "negative list length");
          const auto n = static_cast<std::uint64_t>(count);
          if (n > eol - b) throw bad_count(seen);  // cannot fit on the line
          wanted += n;
          double first = 0, v = 0;
          for (std::uint64_t j = 0; j < n; ++j) {
            next(p.type, &v);
            if (j == 0) first = v;
          }
          if (is_grid) grid_entry(i, n, first, lno);
        }
        const std::size_t extra = tc.Remaining();
        if (extra > 0) throw bad_count(seen + extra);
        if (is_vertex) store(i);
      }
    }
    for (; pos < text.size(); ++pos) {
      if (!std::isspace(static_cast<unsigned char>(text[pos]))) {
        throw FormatError(path, lno, "trailing data after the declared elements");
      }
    }
  }
  if (grid && grid_vertices != vertex->count) {
    throw FormatError(path, 0,
                      "range_grid lists " + std::to_string(grid_vertices) +
                          " vertices but the header declares " + std::to_string(vertex->count));
  }
  if (label_error) throw *label_error;
  if (!grid) {
    CheckGrid(vertex->count, 1, path);
    c.width = static_cast<int>(vertex->count);
    c.height = 1;
    return c;
  }
  if (cols == 0 || rows == 0 || cols * rows != grid->count) {
    throw FormatError(path, 0,
                      "range_grid of " + std::to_string(grid->count) +
                          " pixels needs 'obj_info num_cols' x 'obj_info num_rows' to match, "
                          "found " +
                          std::to_string(cols) + " x " + std::to_string(rows));
  }
  CloudData o;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  o.width = static_cast<int>(cols);
  o.height = static_cast<int>(rows);
  o.xyz.assign(grid->count, Vec3::Constant(nan));
  if (slots.labels_s()) o.surface.assign(grid->count, -1);
  if (slots.labels_b()) o.boundary.assign(grid->count, 0);
  for (std::size_t i = 0; i < pixel_vertex.size(); ++i) {
    const std::int64_t v = pixel_vertex[i];
    if (v < 0) continue;
    const auto k = static_cast<std::size_t>(v);
    o.xyz[i] = c.xyz[k];
    if (slots.labels_s()) o.surface[i] = c.surface[k];
    if (slots.labels_b()) o.boundary[i] = c.boundary[k];
  }
  return o;
}

// ---- PCD (PCL's format, v0.7: ascii, binary, binary_compressed)

Scalar PcdScalar(char type, std::uint64_t size) {
  if (type == 'F') return size == 4 ? Scalar::kF32 : size == 8 ? Scalar::kF64 : Scalar::kNone;
  const bool u = type == 'U';
  if (type != 'U' && type != 'I') return Scalar::kNone;
  switch (size) {
    case 1:
      return u ? Scalar::kU8 : Scalar::kI8;
    case 2:
      return u ? Scalar::kU16 : Scalar::kI16;
    case 4:
      return u ? Scalar::kU32 : Scalar::kI32;
    case 8:
      return u ? Scalar::kU64 : Scalar::kI64;
    default:
      return Scalar::kNone;
  }
}

CloudData ParsePcd(const std::string& text, const std::string& path) {
  constexpr std::uint64_t kMaxCount = 1u << 20;  // values per field
  std::size_t pos = 0;
  std::string line, data;
  long line_no = 0;
  std::vector<std::string> names;
  std::vector<std::uint64_t> sizes, counts;
  std::vector<char> types;
  std::uint64_t width = 0, height = 0, points = 0;
  std::set<std::string> seen;
  while (data.empty() && NextLine(text, &pos, &line)) {
    ++line_no;
    const auto w = Words(line);
    if (w.empty() || w[0][0] == '#') continue;
    const std::string& key = w[0];
    if (key != "VERSION" && key != "FIELDS" && key != "SIZE" && key != "TYPE" && key != "COUNT" &&
        key != "WIDTH" && key != "HEIGHT" && key != "VIEWPOINT" && key != "POINTS" &&
        key != "DATA") {
      throw FormatError(path, line_no, "unexpected header line " + Quote(line));
    }
    if (!seen.insert(key).second) throw FormatError(path, line_no, "second " + key + " line");
    auto list = [&](std::vector<std::uint64_t>* out, std::uint64_t max) {
      for (std::size_t k = 1; k < w.size(); ++k) {
        std::uint64_t v = 0;
        if (!ParseCount(w[k], max, &v)) {
          throw FormatError(path, line_no, "bad " + key + " value " + Quote(w[k]));
        }
        out->push_back(v);
      }
    };
    auto one = [&](std::uint64_t* out) {
      std::vector<std::uint64_t> v;
      list(&v, std::numeric_limits<int>::max());
      if (v.size() != 1) throw FormatError(path, line_no, key + " needs one value");
      *out = v[0];
    };
    if (key == "FIELDS") {
      names.assign(w.begin() + 1, w.end());
    } else if (key == "SIZE") {
      list(&sizes, 8);
    } else if (key == "COUNT") {
      list(&counts, kMaxCount);
    } else if (key == "TYPE") {
      for (std::size_t k = 1; k < w.size(); ++k) {
        if (w[k].size() != 1) throw FormatError(path, line_no, "bad TYPE value " + Quote(w[k]));
        types.push_back(w[k][0]);
      }
    } else if (key == "WIDTH") {
      one(&width);
    } else if (key == "HEIGHT") {
      one(&height);
    } else if (key == "DATA") {
      if (w.size() != 2) throw FormatError(path, line_no, "DATA needs one type");
      data = w[1];
    } else if (key == "POINTS") {
      std::vector<std::uint64_t> v;
      for (std::size_t k = 1; k < w.size(); ++k) {
        std::uint64_t x = 0;
        if (!ParseCount(w[k], std::numeric_limits<std::uint64_t>::max() / 2, &x)) {
          throw FormatError(path, line_no, "bad POINTS value " + Quote(w[k]));
        }
        v.push_back(x);
      }
      if (v.size() != 1) throw FormatError(path, line_no, "POINTS needs one value");
      points = v[0];
    }
  }
  if (data.empty()) throw FormatError(path, 0, "no DATA line (not a PCD file?)");
  if (names.empty() || !seen.count("WIDTH") || !seen.count("HEIGHT")) {
    throw FormatError(path, 0, "header lacks FIELDS, WIDTH or HEIGHT");
  }
  const std::size_t nf = names.size();
  if (sizes.size() != nf) {
    throw FormatError(path, 0,
                      "SIZE lists " + std::to_string(sizes.size()) + " sizes for " +
                          std::to_string(nf) + " fields");
  }
  if (types.size() != nf) {
    throw FormatError(path, 0,
                      "TYPE lists " + std::to_string(types.size()) + " types for " +
                          std::to_string(nf) + " fields");
  }
  if (!seen.count("COUNT")) counts.assign(nf, 1);
  if (counts.size() != nf) {
    throw FormatError(path, 0,
                      "COUNT lists " + std::to_string(counts.size()) + " counts for " +
                          std::to_string(nf) + " fields");
  }
  std::vector<Scalar> scalar(nf);
  std::vector<std::size_t> offset(nf);  // within a point (binary) or within a field block
  std::size_t stride = 0, values_per_point = 0;
  Slots slots;
  for (std::size_t k = 0; k < nf; ++k) {
    scalar[k] = PcdScalar(types[k], sizes[k]);
    if (scalar[k] == Scalar::kNone) {
      throw FormatError(path, 0,
                        "field " + Quote(names[k]) + ": TYPE " + std::string(1, types[k]) +
                            " with SIZE " + std::to_string(sizes[k]) + " is not a number type");
    }
    if (counts[k] == 0) throw FormatError(path, 0, "field " + Quote(names[k]) + ": COUNT 0");
    offset[k] = stride;
    stride += sizes[k] * counts[k];  // at most 2^20 fields x 8 x 2^20: no overflow
    values_per_point += counts[k];
    for (int j = 0; j < 5; ++j) {
      if (names[k] != kFieldNames[j]) continue;
      if (slots.k[j] >= 0) throw FormatError(path, 0, "second field " + Quote(names[k]));
      if (counts[k] != 1) {
        throw FormatError(path, 0, "field " + Quote(names[k]) + " must have COUNT 1");
      }
      slots.k[j] = static_cast<int>(k);
    }
  }
  for (int j = 0; j < 3; ++j) {
    if (slots.k[j] < 0)
      throw FormatError(path, 0, std::string("no '") + kFieldNames[j] + "' field");
  }
  if (width == 0 || height == 0) throw FormatError(path, 0, "no points in file");
  const std::uint64_t n = width * height;  // both below 2^31
  if (seen.count("POINTS") && points != n) {
    throw FormatError(
        path, 0,
        "POINTS " + std::to_string(points) + " differs from WIDTH x HEIGHT " + std::to_string(n));
  }
  const std::size_t bytes = text.size() - std::min(pos, text.size());
  CloudData c;
  c.width = static_cast<int>(width);
  c.height = static_cast<int>(height);
  std::vector<double> values(nf);
  if (data == "binary" || data == "binary_compressed") {
    std::string inflated;
    const char* body = text.data() + std::min(pos, text.size());
    if (data == "binary") {
      // PCL may pad binary files; only a short file is an error.
      if (n > bytes / stride) {
        throw FormatError(path, 0,
                          "binary data holds " + std::to_string(bytes) + " bytes but " +
                              std::to_string(n) + " points of " + std::to_string(stride) +
                              " bytes need more (truncated?)");
      }
    } else {
      std::uint32_t packed = 0, unpacked = 0;
      if (bytes < 8) throw FormatError(path, 0, "compressed data lacks its sizes (truncated?)");
      std::memcpy(&packed, body, 4);
      std::memcpy(&unpacked, body + 4, 4);
      if (packed > bytes - 8) {
        throw FormatError(path, 0,
                          "compressed data of " + std::to_string(packed) + " bytes declared, " +
                              std::to_string(bytes - 8) + " present (truncated?)");
      }
      if (n > std::numeric_limits<std::uint32_t>::max() / stride || unpacked != n * stride) {
        throw FormatError(path, 0,
                          "compressed data unpacks to " + std::to_string(unpacked) + " bytes but " +
                              std::to_string(n) + " points need " + std::to_string(n) + " x " +
                              std::to_string(stride));
      }
      // LZF expands at most about 90-fold (a 3-byte back reference copies up to 264 bytes).
      if (unpacked / 100 > packed) {
        throw FormatError(path, 0,
                          std::to_string(packed) + " compressed bytes cannot unpack to " +
                              std::to_string(unpacked));
      }
      inflated.resize(unpacked);
      const unsigned got = pcl::lzfDecompress(body + 8, packed, inflated.data(), unpacked);
      if (got != unpacked) {
        throw FormatError(path, 0,
                          "corrupt compressed data (unpacked " + std::to_string(got) + " of " +
                              std::to_string(unpacked) + " bytes)");
      }
      body = inflated.data();
    }
    const bool soa = data == "binary_compressed";  // field after field, not point after point
    Allocate(&c, n, slots);
    for (std::size_t i = 0; i < n; ++i) {
      for (int j = 0; j < 5; ++j) {
        const int k = slots.k[j];
        if (k < 0) continue;
        const std::size_t at = soa ? offset[k] * n + i * sizes[k] : i * stride + offset[k];
        values[k] = Decode(body + at, scalar[k], false);
      }
      StoreEntry(&c, i, values.data(), slots, path);
    }
    return c;
  }
  if (data != "ascii") throw FormatError(path, line_no, "unknown DATA type " + Quote(data));
  if (n > bytes / 2 + 1) {
    throw FormatError(path, 0,
                      std::to_string(n) + " points declared but the data holds " +
                          std::to_string(bytes) + " bytes (truncated?)");
  }
  Allocate(&c, n, slots);
  std::size_t read = 0;
  long lno = line_no;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    ++lno;
    TokenCursor tc(text, pos, eol);
    pos = eol + 1;
    std::string_view tok;
    std::size_t found = 0;
    for (std::size_t k = 0; k < nf; ++k) {
      for (std::uint64_t r = 0; r < counts[k]; ++r) {
        if (!tc.Next(&tok)) break;
        ++found;
        double v = 0;
        if (!ParseToken(tok, scalar[k], &v)) {
          throw FormatError(path, lno, "expected a number, found " + Quote(tok));
        }
        if (r == 0) values[k] = v;
      }
    }
    found += tc.Remaining();
    if (found == 0) continue;
    if (found != values_per_point) {
      throw FormatError(path, lno,
                        "expected " + std::to_string(values_per_point) + " values, found " +
                            std::to_string(found));
    }
    if (read >= n) {
      throw FormatError(path, lno, "more than the " + std::to_string(n) + " declared points");
    }
    StoreEntry(&c, read++, values.data(), slots, path);
  }
  if (read != n) {
    throw FormatError(path, 0,
                      "file holds " + std::to_string(read) + " of " + std::to_string(n) +
                          " declared points (truncated?)");
  }
  return c;
}

}  // namespace

void WritePly(const std::string& path, const CloudFile& cloud, Encoding encoding) {
  if (encoding == Encoding::kBinaryCompressed) {
    throw std::invalid_argument("PLY has no compressed encoding (" + path + ")");
  }
  const pcl::PCLPointCloud2 blob = ToBlob(cloud);
  pcl::PLYWriter w;
  const Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  const Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  const int rc = encoding == Encoding::kBinary
                     ? w.writeBinary(path, blob, origin, orientation, false)
                     : w.writeASCII(path, blob, origin, orientation, 8, false);
  if (rc != 0) throw FormatError(path, 0, "cannot write PLY file");
}

void WritePcd(const std::string& path, const CloudFile& cloud, Encoding encoding) {
  const pcl::PCLPointCloud2 blob = ToBlob(cloud);
  pcl::PCDWriter w;
  const Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  const Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  const int rc = encoding == Encoding::kBinary ? w.writeBinary(path, blob, origin, orientation)
                 : encoding == Encoding::kBinaryCompressed
                     ? w.writeBinaryCompressed(path, blob, origin, orientation)
                     : w.writeASCII(path, blob, origin, orientation, 8);
  if (rc != 0) throw FormatError(path, 0, "cannot write PCD file");
}

CloudData ParseCloudData(const std::string& bytes, const std::string& path) {
  const std::string ext = Extension(path);
  if (ext == ".ply") return ParsePly(bytes, path);
  if (ext == ".pcd") return ParsePcd(bytes, path);
  throw FormatError(path, 0, "expected a .ply or .pcd file, found '" + ext + "'");
}

CloudData ReadPlyDataPcl(const std::string& path) {
  const std::size_t n = ParsePly(ReadFileText(path), path).xyz.size();
  pcl::PCLPointCloud2 blob;
  pcl::PLYReader r;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  if (r.read(path, blob, origin, orientation, version) != 0) {
    throw FormatError(path, 0, "PCL cannot parse the PLY file");
  }
  return FromBlob(blob, path, n);
}

namespace {

CloudFile ToFloat(CloudData d) {
  CloudFile c;
  c.width = d.width;
  c.height = d.height;
  c.xyz.reserve(d.xyz.size());
  for (const auto& p : d.xyz) c.xyz.push_back(p.cast<float>());
  c.surface = std::move(d.surface);
  c.boundary = std::move(d.boundary);
  return c;
}

}  // namespace

CloudFile ReadPly(const std::string& path) { return ToFloat(ParsePly(ReadFileText(path), path)); }

CloudFile ReadPcd(const std::string& path) { return ToFloat(ParsePcd(ReadFileText(path), path)); }

CloudData ReadCloudData(const std::string& path) {
  const std::string ext = Extension(path);
  if (ext != ".ply" && ext != ".pcd") {
    throw FormatError(path, 0, "expected a .ply or .pcd file, found '" + ext + "'");
  }
  return ParseCloudData(ReadFileText(path), path);
}

}  // namespace castbench::datasets
