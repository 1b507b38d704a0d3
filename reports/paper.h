// `castbench report paper`: every paper table regenerated, published values beside.
#pragma once

#include <string>

namespace castbench::reports {

// Writes dir/paper.md; returns its path. Throws std::runtime_error if it cannot write.
std::string WritePaperReport(const std::string& dir);

}  // namespace castbench::reports
