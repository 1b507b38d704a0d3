// For fuzz targets whose reader takes a path: writes the input to one file per process in
// $TMPDIR (default /tmp), named castbench_fuzz_<tag>_<pid>.json. Returns the path, or "" if
// the file cannot be written (the input is then skipped).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace castbench::fuzz {

inline std::string WriteInputFile(const std::uint8_t* data, std::size_t size, const char* tag) {
  const char* dir = std::getenv("TMPDIR");
  const std::string path = std::string(dir ? dir : "/tmp") + "/castbench_fuzz_" + tag + "_" +
                           std::to_string(::getpid()) + ".json";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return "";
  const bool ok = std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && ok ? path : "";
}

}  // namespace castbench::fuzz
