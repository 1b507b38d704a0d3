// The inspect verb's Markdown report (--out DIR): registration per scan, the features in the
// base frame with their uncertainty, the plan, and a figure of the path (SVG).
#pragma once

#include <string>
#include <vector>

#include "algorithms/inspect/inspect.h"

namespace castbench::reports {

// `files`: one name per scan; `figure`: the SVG's file name, linked from the text.
std::string InspectMarkdown(const inspect::Result& r, const std::vector<std::string>& files,
                            const std::string& figure);

// The plan seen along the mean hole axis: the tool points, numbered by feature, each with its
// centre's 1-sigma ellipse (enlarged, scale in the caption), and the path from the start.
std::string PlanSvg(const inspect::Result& r);

}  // namespace castbench::reports
