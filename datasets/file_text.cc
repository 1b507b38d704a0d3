#include "datasets/file_text.h"

#include <fstream>
#include <sstream>

namespace castbench::datasets {

std::string ReadFileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError(path, 0, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace castbench::datasets
