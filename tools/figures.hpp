#pragma once
// The paper's Figure 2, made by the tool from one planning cycle: heightmap, squared-gradient
// map, rover kernel, gradient cost map, and the costmap with the top-ranked paths; with the
// learned heuristic, its map with the top paths and its 8 heading channels beside ACE's verdicts.
#include <string>

#include "flight/planner/planner.hpp"

namespace rp::tools {

// Writes the PNGs into `dir` (created if missing): the `top_paths` best-ranked paths in cyan, the
// selected path (if any) and the goal in white. Returns "" or an error naming the file.
std::string write_plan_figures(const std::string& dir, const flight::Planner& planner,
                               const flight::Pose2& start, const flight::Goal& goal,
                               const flight::CycleResult& result, int top_paths);

}  // namespace rp::tools
