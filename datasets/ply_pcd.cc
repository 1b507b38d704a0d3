// PLY and PCD through PCL (the only file that includes PCL). PCL's PLY parser accepts
// truncated files and wrong counts silently, so the header is parsed here first and the
// data size checked against it; PCD headers are checked the same way. Binary little-endian
// PLY files of vertices only are then read directly (PCL's parser is slow on large scans);
// every other PLY goes through PCL.
#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string_view>

#include "datasets/point_cloud.h"
#include "datasets/point_file.h"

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

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw FormatError(path, 0, "cannot open file");
  const std::streamoff size = in.tellg();
  if (size < 0) throw FormatError(path, 0, "cannot read file");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  if (!in.read(text.data(), size)) throw FormatError(path, 0, "cannot read file");
  return text;
}

std::size_t TypeSize(const std::string& t) {
  static const std::map<std::string, std::size_t> sizes = {
      {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
      {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  auto it = sizes.find(t);
  return it == sizes.end() ? 0 : it->second;
}

std::uint8_t TypeCode(const std::string& t) {
  static const std::map<std::string, std::uint8_t> codes = {
      {"char", pcl::PCLPointField::INT8},      {"int8", pcl::PCLPointField::INT8},
      {"uchar", pcl::PCLPointField::UINT8},    {"uint8", pcl::PCLPointField::UINT8},
      {"short", pcl::PCLPointField::INT16},    {"int16", pcl::PCLPointField::INT16},
      {"ushort", pcl::PCLPointField::UINT16},  {"uint16", pcl::PCLPointField::UINT16},
      {"int", pcl::PCLPointField::INT32},      {"int32", pcl::PCLPointField::INT32},
      {"uint", pcl::PCLPointField::UINT32},    {"uint32", pcl::PCLPointField::UINT32},
      {"float", pcl::PCLPointField::FLOAT32},  {"float32", pcl::PCLPointField::FLOAT32},
      {"double", pcl::PCLPointField::FLOAT64}, {"float64", pcl::PCLPointField::FLOAT64}};
  auto it = codes.find(t);
  return it == codes.end() ? 0 : it->second;
}

// What the direct reader needs of a checked PLY header: set when the file is binary little
// endian and holds only vertices of scalar properties (other elements empty, like the `face 0`
// PCL writes), as WritePly and most scanners write.
struct PlyDirect {
  bool usable = false;
  std::size_t data = 0, step = 0;
  FieldAt f[5];
};

// The number of blank-separated numbers in text[begin, end); throws on anything else.
std::size_t CountNumbers(const std::string& text, std::size_t begin, std::size_t end,
                         const std::string& path, long line) {
  std::size_t fields = 0, i = begin;
  char buf[64];
  while (true) {
    while (i < end && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i >= end) break;
    std::size_t j = i;
    while (j < end && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
    const std::size_t len = j - i;
    const std::string_view tok(text.data() + i, len);
    if (len >= sizeof buf)
      throw FormatError(path, line, "expected a number, found '" + std::string(tok) + "'");
    std::memcpy(buf, text.data() + i, len);
    buf[len] = '\0';
    char* endp = nullptr;
    std::strtod(buf, &endp);
    if (endp != buf + len) {
      throw FormatError(path, line, "expected a number, found '" + std::string(tok) + "'");
    }
    ++fields;
    i = j;
  }
  return fields;
}

// Checks a PLY header against the data that follows; returns the vertex count.
std::size_t CheckPly(const std::string& text, const std::string& path,
                     PlyDirect* direct = nullptr) {
  if (text.compare(0, 3, "ply") != 0 || (text.size() > 3 && text[3] != '\n' && text[3] != '\r')) {
    throw FormatError(path, 1, "not a PLY file (first line must be 'ply')");
  }
  const std::size_t end = text.find("end_header");
  if (end == std::string::npos) throw FormatError(path, 0, "no 'end_header' line");
  std::size_t data = text.find('\n', end);
  if (data == std::string::npos) throw FormatError(path, 0, "no data after 'end_header'");
  ++data;
  std::istringstream hs(text.substr(0, end));
  std::string line, format;
  long line_no = 0;
  struct Property {
    bool list = false;
    std::size_t size = 0, count_size = 0;
    std::uint8_t code = 0;
  };
  struct Element {
    std::string name;
    std::size_t count = 0, stride = 0;
    bool list = false;
    std::vector<std::string> props;
    std::vector<Property> layout;
  };
  std::vector<Element> elements;
  while (std::getline(hs, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "format") {
      std::string version;
      ls >> format >> version;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") {
        throw FormatError(path, line_no, "unknown PLY format '" + format + "'");
      }
    } else if (key == "element") {
      Element e;
      long long count = -1;
      ls >> e.name >> count;
      if (!ls || count < 0) throw FormatError(path, line_no, "bad element line '" + line + "'");
      e.count = static_cast<std::size_t>(count);
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) throw FormatError(path, line_no, "property before any element");
      std::string type, name;
      ls >> type;
      if (type == "list") {
        std::string ct, it;
        ls >> ct >> it >> name;
        if (!TypeSize(ct) || !TypeSize(it) || TypeSize(ct) > 4) {
          throw FormatError(path, line_no, "bad list property '" + line + "'");
        }
        elements.back().list = true;
        elements.back().layout.push_back({true, TypeSize(it), TypeSize(ct)});
      } else {
        ls >> name;
        if (!TypeSize(type))
          throw FormatError(path, line_no, "unknown property type '" + type + "'");
        elements.back().stride += TypeSize(type);
        elements.back().layout.push_back({false, TypeSize(type), 0, TypeCode(type)});
      }
      if (name.empty()) throw FormatError(path, line_no, "property without a name");
      elements.back().props.push_back(name);
    } else if (key != "comment" && key != "obj_info" && key != "ply" && !key.empty()) {
      throw FormatError(path, line_no, "unexpected header line '" + line + "'");
    }
  }
  if (format.empty()) throw FormatError(path, 0, "no 'format' line");
  const Element* vertex = nullptr;
  const Element* grid = nullptr;  // organised clouds: one list of 0 or 1 vertex per pixel
  for (const auto& e : elements) {
    if (e.name == "vertex") vertex = &e;
    if (e.name == "range_grid") grid = &e;
  }
  if (!vertex) throw FormatError(path, 0, "no 'element vertex'");
  for (const char* axis : {"x", "y", "z"}) {
    bool found = false;
    for (const auto& p : vertex->props) found |= p == axis;
    if (!found) throw FormatError(path, 0, std::string("vertex has no '") + axis + "' property");
  }
  if (vertex->count == 0) throw FormatError(path, 0, "no points in file (element vertex 0)");
  const std::size_t bytes = text.size() - data;
  if (format != "ascii") {
    // Walk the elements: scalar-only ones by stride, list-carrying ones entry by entry.
    const bool big = format == "binary_big_endian";
    std::size_t pos = 0, grid_vertices = 0;
    for (const auto& e : elements) {
      if (!e.list) {
        pos += e.count * e.stride;
        continue;
      }
      for (std::size_t i = 0; i < e.count; ++i) {
        for (const auto& p : e.layout) {
          if (!p.list) {
            pos += p.size;
            continue;
          }
          if (pos + p.count_size > bytes) break;
          unsigned char raw[8] = {0};
          std::memcpy(raw, text.data() + data + pos, p.count_size);
          if (big) std::reverse(raw, raw + p.count_size);
          std::uint64_t count = 0;
          std::memcpy(&count, raw, p.count_size);  // little-endian host
          if (e.name == "range_grid" && pos + p.count_size + count * p.size <= bytes) {
            // An organised cloud: each pixel lists 0 or 1 vertex, in increasing order.
            if (count > 1)
              throw FormatError(path, 0,
                                "range_grid entry " + std::to_string(i) + " lists " +
                                    std::to_string(count) + " vertices");
            if (count == 1) {
              unsigned char iraw[8] = {0};
              std::memcpy(iraw, text.data() + data + pos + p.count_size, p.size);
              if (big) std::reverse(iraw, iraw + p.size);
              std::uint64_t index = 0;
              std::memcpy(&index, iraw, p.size);
              if (index != grid_vertices) {
                throw FormatError(path, 0,
                                  "range_grid entry " + std::to_string(i) + " points to vertex " +
                                      std::to_string(index) + ", expected " +
                                      std::to_string(grid_vertices));
              }
              ++grid_vertices;
            }
          }
          pos += p.count_size + count * p.size;
        }
        if (pos > bytes) break;
      }
      if (pos > bytes) break;
    }
    if (pos != bytes) {
      throw FormatError(
          path, 0,
          "binary data holds " + std::to_string(bytes) + " bytes but the header declares " +
              (pos > bytes ? "more (truncated?)" : std::to_string(pos) + " (trailing data)"));
    }
    if (grid && grid_vertices != vertex->count) {
      throw FormatError(path, 0,
                        "range_grid lists " + std::to_string(grid_vertices) +
                            " vertices but the header declares " + std::to_string(vertex->count));
    }
    bool only_vertices = !vertex->list;
    for (const auto& e : elements) only_vertices &= &e == vertex || e.count == 0;
    if (direct && !big && only_vertices) {
      direct->usable = true;
      direct->data = data;
      direct->step = vertex->stride;
      std::uint32_t offset = 0;
      for (std::size_t k = 0; k < vertex->props.size(); ++k) {
        for (int j = 0; j < 5; ++j)
          if (vertex->props[k] == kFieldNames[j]) direct->f[j] = {offset, vertex->layout[k].code};
        offset += static_cast<std::uint32_t>(vertex->layout[k].size);
      }
    }
    return grid ? grid->count : vertex->count;
  }
  // ascii: each element line must carry exactly its properties, as numbers.
  std::size_t pos = data, grid_vertices = 0;
  long lno = line_no + 2;
  for (const auto& e : elements) {
    for (std::size_t i = 0; i < e.count; ++i, ++lno) {
      if (pos >= text.size()) {
        throw FormatError(path, lno,
                          "file ends after " + std::to_string(i) + " of " +
                              std::to_string(e.count) + " " + e.name + " lines (truncated?)");
      }
      std::size_t eol = text.find('\n', pos);
      if (eol == std::string::npos) eol = text.size();
      if (&e == grid) {
        std::istringstream ls(text.substr(pos, eol - pos));
        long long count = -1, index = -1;
        ls >> count;
        if (count == 1) ls >> index;
        if (!ls || count < 0 || count > 1 ||
            (count == 1 && index != static_cast<long long>(grid_vertices))) {
          throw FormatError(path, lno, "bad range_grid entry");
        }
        grid_vertices += static_cast<std::size_t>(count);
      } else if (!e.list) {
        const std::size_t fields = CountNumbers(text, pos, eol, path, lno);
        if (fields != e.props.size()) {
          throw FormatError(path, lno,
                            "expected " + std::to_string(e.props.size()) + " values, found " +
                                std::to_string(fields));
        }
      }
      pos = eol + 1;
    }
  }
  for (; pos < text.size(); ++pos) {
    if (!std::isspace(static_cast<unsigned char>(text[pos]))) {
      throw FormatError(path, lno, "trailing data after the declared elements");
    }
  }
  if (grid && grid_vertices != vertex->count) {
    throw FormatError(path, 0,
                      "range_grid lists " + std::to_string(grid_vertices) +
                          " vertices but the header declares " + std::to_string(vertex->count));
  }
  return grid ? grid->count : vertex->count;
}

// Checks a PCD header: POINTS = WIDTH * HEIGHT and the data size; returns POINTS.
std::size_t CheckPcd(const std::string& text, const std::string& path) {
  std::size_t pos = 0, points = 0, width = 0, height = 0, stride = 0, nfields = 0;
  bool has_points = false, has_w = false, has_h = false;
  std::string data;
  std::vector<std::size_t> sizes, counts;
  long line_no = 0;
  while (pos < text.size() && data.empty()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    std::string line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    auto read_count = [&](std::size_t* v) {
      long long x = -1;
      ls >> x;
      if (!ls || x < 0) throw FormatError(path, line_no, "bad " + key + " value");
      *v = static_cast<std::size_t>(x);
    };
    if (key == "FIELDS") {
      std::string f;
      while (ls >> f) ++nfields;
    } else if (key == "SIZE") {
      std::size_t s;
      while (ls >> s) sizes.push_back(s);
    } else if (key == "COUNT") {
      std::size_t s;
      while (ls >> s) counts.push_back(s);
    } else if (key == "WIDTH") {
      read_count(&width), has_w = true;
    } else if (key == "HEIGHT") {
      read_count(&height), has_h = true;
    } else if (key == "POINTS") {
      read_count(&points), has_points = true;
    } else if (key == "DATA") {
      ls >> data;
      if (data.empty()) throw FormatError(path, line_no, "DATA without a type");
    } else if (key != "VERSION" && key != "TYPE" && key != "VIEWPOINT") {
      throw FormatError(path, line_no, "unexpected header line '" + line + "'");
    }
  }
  if (data.empty()) throw FormatError(path, 0, "no DATA line (not a PCD file?)");
  if (!has_w || !has_h || nfields == 0)
    throw FormatError(path, 0, "header lacks FIELDS, WIDTH or HEIGHT");
  if (!has_points) points = width * height;
  if (points != width * height) {
    throw FormatError(path, 0,
                      "POINTS " + std::to_string(points) + " differs from WIDTH x HEIGHT " +
                          std::to_string(width * height));
  }
  if (points == 0) throw FormatError(path, 0, "no points in file");
  if (sizes.size() != nfields) throw FormatError(path, 0, "SIZE does not list every field");
  for (std::size_t k = 0; k < nfields; ++k)
    stride += sizes[k] * (k < counts.size() ? counts[k] : 1);
  const std::size_t bytes = pos <= text.size() ? text.size() - pos : 0;
  if (data == "binary") {
    // PCL pads binary files; only a short file is an error.
    if (bytes < points * stride) {
      throw FormatError(path, 0,
                        "binary data holds " + std::to_string(bytes) + " bytes but " +
                            std::to_string(points) + " points need " +
                            std::to_string(points * stride) +
                            (bytes < points * stride ? " (truncated?)" : ""));
    }
  } else if (data == "ascii") {
    std::size_t lines = 0;
    long lno = line_no;
    while (pos < text.size()) {
      std::size_t eol = text.find('\n', pos);
      if (eol == std::string::npos) eol = text.size();
      ++lno;
      const std::size_t fields = CountNumbers(text, pos, eol, path, lno);
      pos = eol + 1;
      if (fields == 0) continue;
      if (fields != nfields) {
        throw FormatError(
            path, lno,
            "expected " + std::to_string(nfields) + " values, found " + std::to_string(fields));
      }
      ++lines;
    }
    if (lines != points) {
      throw FormatError(path, 0,
                        "file holds " + std::to_string(lines) + " of " + std::to_string(points) +
                            " declared points" + (lines < points ? " (truncated?)" : ""));
    }
  } else if (data != "binary_compressed") {
    throw FormatError(path, 0, "unknown DATA type '" + data + "'");
  }
  return points;
}

}  // namespace

void WritePly(const std::string& path, const CloudFile& cloud, Encoding encoding) {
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
                                               : w.writeASCII(path, blob, origin, orientation, 8);
  if (rc != 0) throw FormatError(path, 0, "cannot write PCD file");
}

namespace {

CloudData ReadPlyData(const std::string& path) {
  PlyDirect direct;
  const std::string text = Slurp(path);
  const std::size_t n = CheckPly(text, path, &direct);
  if (direct.usable) {
    // Binary little endian, vertices only: read in place (PCL's PLY parser takes about
    // 0.4 s for 1.3 million points, this about 0.03 s); CheckPly has verified the size.
    CloudData c = FromRecords(reinterpret_cast<const std::uint8_t*>(text.data()) + direct.data, n,
                              direct.step, direct.f, path);
    c.width = static_cast<int>(n);
    c.height = 1;
    return c;
  }
  return ReadPlyDataPcl(path);
}

}  // namespace

CloudData ReadPlyDataPcl(const std::string& path) {
  const std::size_t n = CheckPly(Slurp(path), path);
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

CloudData ReadPcdData(const std::string& path) {
  const std::size_t n = CheckPcd(Slurp(path), path);
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader r;
  if (r.read(path, blob) != 0) throw FormatError(path, 0, "PCL cannot parse the PCD file");
  return FromBlob(blob, path, n);
}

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

CloudFile ReadPly(const std::string& path) { return ToFloat(ReadPlyData(path)); }

CloudFile ReadPcd(const std::string& path) { return ToFloat(ReadPcdData(path)); }

CloudData ReadCloudData(const std::string& path) {
  const std::string ext = Extension(path);
  if (ext == ".ply") return ReadPlyData(path);
  if (ext == ".pcd") return ReadPcdData(path);
  throw FormatError(path, 0, "expected a .ply or .pcd file, found '" + ext + "'");
}

}  // namespace castbench::datasets
