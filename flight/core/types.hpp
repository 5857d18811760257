#pragma once
// Small value types of the planning cycle.
#include <cstdint>

namespace rp::flight {

// A planar pose in the world frame: x, y [m]; heading [rad], counter-clockwise from +x.
struct Pose2 {
  double x = 0, y = 0, heading = 0;
};

// The local terrain plane at a world point: its height there and its gradient (the costmap's 2 m
// least-squares fit, FACTS §1). ACE measures heights perpendicular to it (docs/flight.md).
// The default is the horizontal plane z = 0.
struct TerrainPlane {
  double z_m = 0;      // plane height at the query point [m]
  double slope_x = 0;  // dz/dx [m/m]
  double slope_y = 0;  // dz/dy [m/m]
};

// One stereo point in the rover frame (x forward, y left, z up from the ground under the middle
// axle) [m]. Floats, as stereo pipelines deliver them.
struct Point3f {
  float x, y, z;
};

struct Goal {
  double x = 0, y = 0;       // [m] world
  double tolerance_m = 1.0;  // reached when closer than this
};

// The first maneuver of the selected path: what the rover drives before the next cycle.
struct Maneuver {
  enum class Kind : std::uint8_t { kNone = 0, kTurn = 1, kArc = 2 };
  Kind kind = Kind::kNone;
  double turn_rad = 0;   // kTurn: signed turn in place, counter-clockwise positive
  double curvature = 0;  // kArc: [1/m], counter-clockwise positive; 0 = straight
  double length_m = 0;   // kArc: distance along the arc
};

// Keep-out and keep-in zones given by the operators: convex or concave polygons in the world frame.
constexpr int kMaxKeepOut = 8;
constexpr int kMaxPolygonVertices = 16;
struct Polygon {
  int n = 0;
  double x[kMaxPolygonVertices] = {0};
  double y[kMaxPolygonVertices] = {0};
};
// Where the rover must not go: inside any keep-out zone, or outside the keep-in zone when one is
// given (keep_in.n >= 3).
struct KeepOutZones {
  int n = 0;
  Polygon zone[kMaxKeepOut];
  Polygon keep_in;

  bool excludes(double x, double y) const;
};

bool point_in_polygon(const Polygon& p, double x, double y);

// The planner's only view of time: a port, so the same cycle runs under the host's clock, the
// emulator's emulated clock or a test's fake. Seconds since an arbitrary epoch.
class Clock {
 public:
  virtual ~Clock() = default;
  virtual double now_s() = 0;
  // The processor's event counters where it has them (the 750's performance monitor: processor
  // cycles and instructions completed; 32 bits, wrapping). False: none on this clock.
  virtual bool counters(std::uint32_t& cycles, std::uint32_t& instructions) {
    cycles = instructions = 0;
    return false;
  }
};

class NullClock final : public Clock {
 public:
  double now_s() override { return 0.0; }
};

}  // namespace rp::flight

namespace rp::flight {
// Plain comparisons for hot loops: std::fmin/fmax honour NaN rules that cost a library call on
// both targets; these inputs are never NaN.
template <class T>
constexpr T lesser(T a, T b) {
  return b < a ? b : a;
}
template <class T>
constexpr T greater(T a, T b) {
  return a < b ? b : a;
}
// floor(x) as an int, for |x| < 2^31: the same value as static_cast<int>(std::floor(x)) without
// the library call (glibc's PowerPC floor switches rounding modes: about 50 cycles on the 750,
// and the heightmap's fold calls it twice a point).
constexpr int floor_to_int(double x) {
  const int t = static_cast<int>(x);
  return t - (x < t ? 1 : 0);
}
}  // namespace rp::flight
