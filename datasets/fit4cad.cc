#include "datasets/fit4cad.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "datasets/file_text.h"

namespace castbench::datasets {

namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

// Numbers in s separated by blanks or commas; false on any other character.
bool Numbers(const std::string& s, std::vector<double>* out) {
  std::string t = s;
  for (char& c : t)
    if (c == ',') c = ' ';
  std::istringstream in(t);
  std::string tok;
  while (in >> tok) {
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0' || !std::isfinite(v)) return false;
    out->push_back(v);
  }
  return true;
}

// "PrimitiveK..." -> K, and the text between the first '[' after ":=" and the last ']'.
bool PrimitiveLine(const std::string& line, int* k, std::string* body) {
  const auto p = line.find("Primitive");
  const auto eq = line.find(":=");
  if (p == std::string::npos || eq == std::string::npos) return false;
  *k = std::atoi(line.c_str() + p + 9);
  const auto lb = line.find('[', eq), rb = line.rfind(']');
  if (*k <= 0 || lb == std::string::npos || rb == std::string::npos || rb < lb) return false;
  *body = line.substr(lb + 1, rb - lb - 1);
  return true;
}

}  // namespace

Fit4CadCloud ReadFit4Cad(const std::string& dir, const std::string& name) {
  Fit4CadCloud c;
  c.name = name;
  const std::string pf = dir + "/" + name + ".txt";
  {
    const auto lines = Lines(ReadFileText(pf));
    if (lines.empty() || lines[0].find("Points:=[") == std::string::npos)
      throw FormatError(pf, 1, "expected 'Points:=['");
    for (std::size_t i = 1; i < lines.size(); ++i) {
      std::string l = lines[i];
      const auto lb = l.find('['), rb = l.find(']');
      if (lb == std::string::npos) {
        if (l.find_first_not_of(" \t\r];") == std::string::npos) continue;
        throw FormatError(pf, static_cast<long>(i + 1), "expected '[x, y, z]'");
      }
      std::vector<double> v;
      if (rb == std::string::npos || !Numbers(l.substr(lb + 1, rb - lb - 1), &v) || v.size() != 3)
        throw FormatError(pf, static_cast<long>(i + 1), "expected '[x, y, z]' of 3 finite numbers");
      c.points.emplace_back(v[0], v[1], v[2]);
    }
    if (c.points.empty()) throw FormatError(pf, 0, "no points");
  }
  c.label.assign(c.points.size(), -1);
  std::vector<int> index_of;  // K -> primitives index
  const std::string mf = dir + "/" + name + "_primitives.txt";
  {
    const auto lines = Lines(ReadFileText(mf));
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (lines[i].find_first_not_of(" \t\r") == std::string::npos) continue;
      int k = 0;
      std::string body;
      std::vector<double> v;
      if (!PrimitiveLine(lines[i], &k, &body) || !Numbers(body, &v))
        throw FormatError(mf, static_cast<long>(i + 1), "expected 'PrimitiveK:=[i j ...];'");
      Fit4CadPrimitive p;
      p.id = k;
      for (double x : v) {
        if (x != std::floor(x) || x < 1 || x > static_cast<double>(c.points.size()))
          throw FormatError(mf, static_cast<long>(i + 1),
                            "point index out of range 1.." + std::to_string(c.points.size()));
        const int j = static_cast<int>(x) - 1;
        // Points on an edge between faces (mesh vertices) are listed under each of them.
        if (c.label[j] < 0) c.label[j] = static_cast<int>(c.primitives.size());
        p.indices.push_back(j);
      }
      if (static_cast<int>(index_of.size()) <= k) index_of.resize(k + 1, -1);
      if (index_of[k] >= 0) throw FormatError(mf, static_cast<long>(i + 1), "primitive repeated");
      index_of[k] = static_cast<int>(c.primitives.size());
      c.primitives.push_back(std::move(p));
    }
  }
  const std::string ef = dir + "/" + name + "_implicit.txt";
  {
    // Statements may span lines (a torus's long coefficient list): joined until the
    // brackets balance.
    const auto raw = Lines(ReadFileText(ef));
    std::vector<std::string> lines;
    std::vector<long> starts;
    std::string stmt;
    long depth = 0;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (stmt.empty() && raw[i].find_first_not_of(" \t\r") == std::string::npos) continue;
      if (stmt.empty()) starts.push_back(static_cast<long>(i + 1));
      stmt += raw[i] + " ";
      depth += std::count(raw[i].begin(), raw[i].end(), '[') -
               std::count(raw[i].begin(), raw[i].end(), ']');
      if (depth <= 0) {
        lines.push_back(stmt);
        stmt.clear();
        depth = 0;
      }
    }
    if (!stmt.empty()) throw FormatError(ef, starts.back(), "unbalanced brackets");
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const long ln = starts[i];
      int k = 0;
      std::string body;
      if (!PrimitiveLine(lines[i], &k, &body))
        throw FormatError(ef, ln, "expected 'PrimitiveK :=[Type, [coefficients]];'");
      if (k >= static_cast<int>(index_of.size()) || index_of[k] < 0)
        throw FormatError(ef, ln, "Primitive" + std::to_string(k) + " has no points");
      Fit4CadPrimitive& p = c.primitives[index_of[k]];
      const auto comma = body.find(',');
      const auto lb = body.find('[');
      std::vector<double> v;
      if (comma == std::string::npos || lb == std::string::npos || lb < comma ||
          !Numbers(body.substr(lb + 1, body.rfind(']') - lb - 1), &v))
        throw FormatError(ef, ln, "expected '[Type, [coefficients]]'");
      p.type = body.substr(0, comma);
      p.type.erase(std::remove_if(p.type.begin(), p.type.end(), ::isspace), p.type.end());
      p.coefficients = v;
      if (p.type == "Plane") {
        if (v.size() != 4) throw FormatError(ef, ln, "a Plane needs 4 coefficients");
        const Vec3 n(v[0], v[1], v[2]);
        const double len = n.norm();
        if (!(len > 0)) throw FormatError(ef, ln, "a Plane with a zero normal");
        p.normal = n / len;
        p.point = -v[3] / len * p.normal;
      } else if (p.type == "Cylinder") {
        if (v.size() != 10) throw FormatError(ef, ln, "a Cylinder needs 10 coefficients");
        Eigen::Matrix3d Q;
        Q << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
        const Vec3 b(v[6], v[7], v[8]);
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(Q);
        const Vec3 ev = es.eigenvalues();
        // A cylinder: one eigenvalue ~0 (the axis), two equal ones of the same sign.
        int zero = 0;
        for (int a = 1; a < 3; ++a)
          if (std::fabs(ev(a)) < std::fabs(ev(zero))) zero = a;
        const double s = (ev.sum() - ev(zero)) / 2;
        if (!(std::fabs(s) > 0) || std::fabs(ev(zero)) > 1e-6 * std::fabs(s))
          throw FormatError(ef, ln, "the Cylinder's quadric is not a cylinder");
        p.axis = es.eigenvectors().col(zero).normalized();
        // Q p = -b in the plane perpendicular to the axis (pseudo-inverse).
        Vec3 pt = Vec3::Zero();
        for (int a = 0; a < 3; ++a)
          if (a != zero) {
            const Vec3 e = es.eigenvectors().col(a);
            pt -= e.dot(b) / ev(a) * e;
          }
        const double r2 = -(v[9] + b.dot(pt)) / s;
        if (!(r2 > 0)) throw FormatError(ef, ln, "the Cylinder's radius is not real");
        p.point = pt;
        p.radius = std::sqrt(r2);
      }
    }
  }
  return c;
}

std::vector<std::string> ListFit4Cad(const std::string& dir) {
  std::vector<std::pair<int, std::string>> found;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string f = e.path().filename().string();
    if (f.size() > 6 && f.rfind("PC", 0) == 0 && f.find('_') == std::string::npos &&
        f.substr(f.size() - 4) == ".txt")
      found.push_back({std::atoi(f.c_str() + 2), f.substr(0, f.size() - 4)});
  }
  if (ec) throw FormatError(dir, 0, "cannot list directory");
  std::sort(found.begin(), found.end());
  std::vector<std::string> out;
  for (auto& f : found) out.push_back(f.second);
  return out;
}

}  // namespace castbench::datasets
