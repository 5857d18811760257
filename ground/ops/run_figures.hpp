#pragma once
// The run's figures: path.png (the driven path on the shaded terrain under the flight's
// costmap, goals, zones, start and end, with axes in metres, a legend and the costmap's colour
// bar) and planning_time.png (planning time per cycle against the budget, in seconds).
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>

#include "ground/ops/run_record.hpp"

namespace rp::ground {

// The colour path.png gives a costmap code (msg::kCell*): green free ground through red at
// 20 s/m, dark red lethal, magenta kept out. Unknown cells are never drawn (the relief shows).
cv::Scalar cell_colour(std::uint8_t code);

cv::Mat path_figure(const RunRecord& r);
cv::Mat planning_figure(const RunRecord& r);

// Writes both into out_dir (through .partial names); throws TerrainIoError when one cannot be.
void write_run_figures(RunRecord& r, const std::string& out_dir);

}  // namespace rp::ground
