#pragma once
// NavCam stereo: ray-cast the true terrain from the mast, keep what both cameras see within
// range, and perturb each range by the stereo error model of FACTS §4, giving the point cloud the
// flight's heightmap takes (docs/ground-sim.md, "Stereo").
#include <cstdint>
#include <vector>

#include "ground/rover/settle.hpp"
#include "ground/sensors/truth_scan.hpp"  // CloudPoint
#include "ground/terrain/height_grid.hpp"

namespace rp::ground {

struct StereoParams {
  // Mast camera pair in the body frame (body origin on the ground under the middle axle).
  double mast_x_m = 0.70;         // forward of the middle axle: not published [A]
  double mast_y_m = 0.0;          // lateral centre of the pair [A]
  double camera_height_m = 1.83;  // FACTS §4 [D]: 1.8-1.86 m above the ground
  double baseline_m = 0.424;      // FACTS §4 [D]
  double tilt_deg = 35.0;         // optical axis below the body horizontal [A] (sees ~0.6-12 m)
  double pan_deg = 0.0;           // optical axis azimuth from body +x [A]
  // Frame: 96 x 73 deg at 0.33 mrad/px is 5120 x 3840 (FACTS §4); the default downsamples by
  // 12.8 to 400 x 304, about 100k points on open terrain. The IFOV follows: hfov / width.
  int width_px = 400;
  int height_px = 304;
  double hfov_deg = 96.0;            // FACTS §4 [P]
  double range_max_m = 12.0;         // stereo range limit [A] (the flight's map is 16 x 16 m)
  double disparity_sigma_px = 0.32;  // FACTS §4 [S], at the processed resolution
  bool both_views = true;            // a point needs a clear line of sight from both cameras
  double march_step_m = 0.0;         // horizontal ray-march step [m]; 0: half the grid cell
  // Rays are walked together in vertical planes through the camera, one per azimuth bin of this
  // many pixels, each ray along its bin's centre azimuth (docs/ground-sim.md, "NavCam stereo").
  // 0: every ray marched on its own along its exact direction (the model before issue 11).
  double azimuth_bin_px = 1.0;
  void validate() const;    // throws std::invalid_argument naming the member
  double ifov_rad() const;  // angle per processed pixel
  double focal_px() const { return 1.0 / ifov_rad(); }
  // FACTS §4: sigma_Z = Z^2 sigma_d / (f b), Z the depth along the optical axis [m].
  double depth_sigma_m(double depth_m) const;
};

struct StereoFrame {
  std::vector<CloudPoint> points;    // level frame of the rover: x along its heading, y left,
                                     // z height above the world datum [m]
  std::vector<float> sigma_z_m;      // per point: predicted 1-sigma error of its height [m]
  std::vector<std::uint32_t> pixel;  // per point: v * width + u in the left image
  // Where the rays went.
  int rays = 0, sky = 0, out_of_range = 0, occluded_right = 0;
};

// Ray-casts one stereo pair. `rover` is the settled state (pose, height, roll, pitch): the cameras
// ride on the body. Noise is seeded by (seed, frame) so frames are independent and repeatable.
class StereoCamera {
 public:
  explicit StereoCamera(const StereoParams& params = {}, std::uint64_t seed = 1);
  StereoFrame capture(const HeightGrid& terrain, const SettledState& rover,
                      std::uint64_t frame) const;
  const StereoParams& params() const { return p_; }

 private:
  StereoParams p_;
  std::uint64_t seed_;
};

}  // namespace rp::ground
