// Errors at the edge: a bad file names the file, the line and what was expected.
#pragma once

#include <stdexcept>
#include <string>

namespace castbench::datasets {

class FormatError : public std::runtime_error {
 public:
  FormatError(const std::string& file, long line, const std::string& what)
      : std::runtime_error(Compose(file, line, what)) {}

 private:
  static std::string Compose(const std::string& file, long line, const std::string& what) {
    std::string m = file;
    if (line > 0) {
      m += ':';
      m += std::to_string(line);
    }
    m += ": ";
    m += what;
    return m;
  }
};

}  // namespace castbench::datasets
