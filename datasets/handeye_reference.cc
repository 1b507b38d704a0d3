#include "datasets/handeye_reference.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "datasets/format_error.h"

namespace castbench::datasets {

namespace {

std::string Slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw FormatError(path, 0, "cannot open");
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Whitespace-separated tokens with their line numbers (CR counts as whitespace).
struct Tokens {
  std::string path;
  std::vector<std::string> tok;
  std::vector<long> line;
  std::size_t pos = 0;
  explicit Tokens(const std::string& p) : path(p) {
    const std::string text = Slurp(p);
    long ln = 1;
    std::string cur;
    for (char c : text) {
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
        if (!cur.empty()) {
          tok.push_back(cur);
          line.push_back(ln);
          cur.clear();
        }
        if (c == '\n') ++ln;
      } else {
        cur += c;
      }
    }
    if (!cur.empty()) {
      tok.push_back(cur);
      line.push_back(ln);
    }
  }
  long Line() const { return pos < line.size() ? line[pos] : (line.empty() ? 0 : line.back()); }
  std::string Next(const std::string& what) {
    if (pos >= tok.size())
      throw FormatError(path, Line(), "unexpected end of file, expected " + what);
    return tok[pos++];
  }
  double Number(const std::string& what) {
    const long ln = Line();
    const std::string t = Next(what);
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(t, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != t.size() || !std::isfinite(v)) {
      throw FormatError(path, ln, "expected " + what + ", got '" + t + "'");
    }
    return v;
  }
  int Count(const std::string& what) {
    const long ln = Line();
    const double v = Number(what);
    if (v < 1 || v > 1e6 || v != std::floor(v)) {
      throw FormatError(path, ln, what + " must be a positive integer");
    }
    return int(v);
  }
};

// A 4x4 row-major matrix as a rigid transform; `scale` multiplies the translation.
Isometry3 Rigid(const double* m, const std::string& path, long line, const std::string& what,
                double scale = 1) {
  Eigen::Matrix4d M;
  for (int i = 0; i < 16; ++i) M(i / 4, i % 4) = m[i];
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-3 ||
      R.determinant() < 0 || std::abs(M(3, 0)) + std::abs(M(3, 1)) + std::abs(M(3, 2)) > 1e-9 ||
      std::abs(M(3, 3) - 1) > 1e-9) {
    throw FormatError(path, line, what + " is not a rigid transform");
  }
  Isometry3 T = Isometry3::Identity();
  // The files carry 6 significant digits: re-orthonormalise the rotation.
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  T.linear() = svd.matrixU() * svd.matrixV().transpose();
  T.translation() = scale * M.topRightCorner<3, 1>();
  return T;
}

Isometry3 ReadMatrix(Tokens& t, const std::string& what) {
  const long ln = t.Line();
  double m[16];
  for (double& v : m) v = t.Number(what + " entry");
  return Rigid(m, t.path, ln, what);
}

}  // namespace

HandEyeReference ReadTabb(const std::string& dir) {
  HandEyeReference r;
  r.name = "tabb_ds1";
  {
    Tokens t(dir + "/robot_cali.txt");
    const int n = t.Count("the pose count");
    for (int i = 0; i < n; ++i) {
      r.T_base_flange.push_back(
          ReadMatrix(t, "robot pose " + std::to_string(i)).inverse(Eigen::Isometry));
    }
  }
  {
    Tokens t(dir + "/cali.txt");
    const int n = t.Count("the image count");
    if (n != int(r.T_base_flange.size())) {
      throw FormatError(t.path, 1,
                        std::to_string(n) + " images but " +
                            std::to_string(r.T_base_flange.size()) +
                            " robot poses in robot_cali.txt");
    }
    for (int i = 0; i < n; ++i) {
      const long ln = t.Line();
      t.Next("an image name");
      std::vector<double> K(9), dist(8);
      double R[9], tr[3];
      for (double& v : K) v = t.Number("K");
      for (double& v : R) v = t.Number("R");
      for (double& v : tr) v = t.Number("t");
      for (double& v : dist) v = t.Number("a distortion value");
      const double m[16] = {R[0], R[1], R[2], tr[0], R[3], R[4], R[5], tr[1],
                            R[6], R[7], R[8], tr[2], 0,    0,    0,    1};
      r.T_camera_target.push_back(Rigid(m, t.path, ln, "image " + std::to_string(i) + " [R|t]"));
      if (i == 0) {
        r.K = K;
        r.distortion = dist;
      }
    }
  }
  {
    Tokens t(dir + "/rwhe_AA_RPI/transformations.txt");
    if (t.Next("'X'") != "X") throw FormatError(t.path, 1, "expected 'X'");
    const Isometry3 X_t = ReadMatrix(t, "X");
    const long ln = t.Line();
    if (t.Next("'Z'") != "Z") throw FormatError(t.path, ln, "expected 'Z 0'");
    t.Number("the camera index");
    const Isometry3 Z_t = ReadMatrix(t, "Z");
    r.X_reference = Z_t.inverse(Eigen::Isometry);
    r.Z_reference = X_t.inverse(Eigen::Isometry);
    r.has_z = true;
  }
  return r;
}

namespace {
// The !!opencv-matrix entries of an OpenCV FileStorage YAML file: name -> 16 numbers (4x4).
std::map<std::string, std::pair<Eigen::Matrix4d, long>> ReadYamlMatrices(const std::string& path) {
  const std::string text = Slurp(path);
  std::map<std::string, std::pair<Eigen::Matrix4d, long>> out;
  std::size_t at = 0;
  auto line_of = [&](std::size_t p) {
    return 1 + long(std::count(text.begin(), text.begin() + long(p), '\n'));
  };
  while ((at = text.find("!!opencv-matrix", at)) != std::string::npos) {
    const std::size_t ls = text.rfind('\n', at);
    const std::size_t ks = ls == std::string::npos ? 0 : ls + 1;
    const std::size_t colon = text.find(':', ks);
    std::string name = text.substr(ks, colon - ks);
    while (!name.empty() && name.back() == ' ') name.pop_back();
    const long ln = line_of(at);
    const std::size_t next = text.find("!!opencv-matrix", at + 1);
    const std::size_t open = text.find('[', at), close = text.find(']', at);
    if (open == std::string::npos || close == std::string::npos || open > close ||
        (next != std::string::npos && close > next)) {
      throw FormatError(path, ln, "matrix '" + name + "' has no data: [...] list");
    }
    auto field = [&](const std::string& key) {
      const std::size_t k = text.find(key + ":", at);
      if (k == std::string::npos || k > open) {
        throw FormatError(path, ln, "matrix '" + name + "' has no " + key);
      }
      return std::string(text, k + key.size() + 1, text.find('\n', k) - (k + key.size() + 1));
    };
    if (std::stoi(field("rows")) != 4 || std::stoi(field("cols")) != 4) {
      throw FormatError(path, ln, "matrix '" + name + "' is not 4x4");
    }
    std::string data = text.substr(open + 1, close - open - 1);
    for (char& c : data) {
      if (c == ',' || c == '\n' || c == '\r') c = ' ';
    }
    std::istringstream ss(data);
    std::vector<double> v;
    std::string tok;
    while (ss >> tok) {
      std::size_t used = 0;
      double x = 0;
      try {
        x = std::stod(tok, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != tok.size() || !std::isfinite(x)) {
        throw FormatError(path, ln, "matrix '" + name + "': bad number '" + tok + "'");
      }
      v.push_back(x);
    }
    if (v.size() != 16) {
      throw FormatError(
          path, ln,
          "matrix '" + name + "' has " + std::to_string(v.size()) + " numbers, expected 16");
    }
    Eigen::Matrix4d M;
    for (int i = 0; i < 16; ++i) M(i / 4, i % 4) = v[i];
    out[name] = {M, ln};
    at = close;
  }
  return out;
}
}  // namespace

HandEyeReference ReadCamodocal(const std::string& dir) {
  HandEyeReference r;
  r.name = "camodocal";
  const std::string pairs = dir + "/TransformPairsInput.yml";
  const auto m = ReadYamlMatrices(pairs);
  // frameCount
  const std::string text = Slurp(pairs);
  const std::size_t k = text.find("frameCount:");
  if (k == std::string::npos) throw FormatError(pairs, 0, "no frameCount");
  const int n = std::atoi(text.c_str() + k + 11);
  if (n < 1) throw FormatError(pairs, 0, "frameCount must be positive");
  for (int i = 0; i < n; ++i) {
    for (const char* which : {"T1_", "T2_"}) {
      const std::string name = which + std::to_string(i);
      if (m.find(name) == m.end()) {
        throw FormatError(pairs, 0,
                          "missing matrix " + name + " (frameCount " + std::to_string(n) + ")");
      }
    }
  }
  // Rigid() takes row-major numbers: pass the transposed storage.
  auto rigid = [&](const std::string& file, const std::pair<Eigen::Matrix4d, long>& e,
                   const std::string& name) {
    const Eigen::Matrix<double, 4, 4, Eigen::RowMajor> rm = e.first;
    return Rigid(rm.data(), file, e.second, name, 1000.0);
  };
  for (int i = 0; i < n; ++i) {
    const std::string a = "T1_" + std::to_string(i), b = "T2_" + std::to_string(i);
    r.T_base_flange.push_back(rigid(pairs, m.at(a), a));
    r.T_camera_target.push_back(rigid(pairs, m.at(b), b).inverse(Eigen::Isometry));
  }
  const std::string calib = dir + "/CalibratedTransform.yml";
  const auto c = ReadYamlMatrices(calib);
  const auto it = c.find("ArmTipToMarkerTagTransform");
  if (it == c.end()) throw FormatError(calib, 0, "no ArmTipToMarkerTagTransform");
  r.X_reference = rigid(calib, it->second, "ArmTipToMarkerTagTransform");
  return r;
}

}  // namespace castbench::datasets
