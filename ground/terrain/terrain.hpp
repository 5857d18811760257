#pragma once
// Terrain generators and the terrain SPEC language used by every CLI command (docs/terrain.md).
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "ground/terrain/height_grid.hpp"

namespace rp::ground {

// Region and resolution of a generated truth grid.
struct TerrainExtent {
  double x_min_m = -20.0, x_max_m = 100.0;
  double y_min_m = -25.0, y_max_m = 25.0;
  double res_m = 0.05;  // truth resolution [m], <= 0.05 (issue 4)
};

// A SPEC that cannot be parsed or is out of range; what() names the spec and the offending part.
// Also thrown for an unusable TerrainExtent (what() then starts with "terrain extent").
class TerrainSpecError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Paper's classes (FACTS §1): benign = CFA <= 7% and slope <= 15 deg; complex otherwise.
enum class TerrainClass { kBenign, kComplex };
const char* to_string(TerrainClass c);
TerrainClass classify_terrain(double cfa, double slope_deg);

// One rock: a buried ellipsoid whose exposed cap has footprint `diameter_m` and height
// `height_m` above the local ground. bury = fraction of the ellipsoid's vertical semi-axis below
// ground (0 = hemi-ellipsoid). Rocks add to the ground; overlapping rocks combine by max.
struct Rock {
  double x_m = 0, y_m = 0;  // centre of the footprint, world frame
  double diameter_m = 0;    // exposed footprint diameter (what CFA counts)
  double height_m = 0;      // exposed height above the local ground
  double bury = 0;          // [0, 0.95]
  // Height of the rock above the local ground at horizontal distance r_m from its centre.
  double profile_m(double r_m) const;
};

// Parameters of `random:` terrains; each has a SPEC key (docs/terrain.md).
struct RandomTerrainParams {
  double cfa = 0.07;        // cfa=      Golombek k: total rock area fraction, (0, 0.5] (FACTS §5)
  double slope_deg = 0.0;   // slope=    tilt of the base plane [deg], [0, 60)
  double aspect_deg = 0.0;  // aspect=   uphill direction, counter-clockwise from +x [deg]
  std::uint64_t seed = 1;   // seed=
  double rough_rms_m = 0.03;  // rough=    RMS of the multi-scale roughness [m], [0, 1]
  double d_min_m = 0.1;       // dmin=     smallest rock diameter [m] (FACTS §5 suggests 0.1-2 m)
  double d_max_m = 2.0;       // dmax=     largest rock diameter [m]
  // Per rock, drawn uniformly from [min, max] (a single value gives min = max):
  double bury_min = 0.2, bury_max = 0.2;  // bury=  burial fraction, [0, 0.95] (assumption [A])
  // hratio= exposed height / diameter: FACTS §5 gives ~0.5 for hemi-ellipsoids; rocks on Mars
  // stand lower as often as not, and some generators bury part of the rock [A]: 0.25-0.5.
  double height_ratio_min = 0.25, height_ratio_max = 0.5;
  double clear_radius_m = 0;  // clear=    no rock footprint within this radius of the origin [m]
  // Roughness spectrum: value-noise octaves from the longest to the shortest wavelength, each
  // octave's amplitude scaled by wavelength^hurst, then the sum normalised to rough_rms_m.
  double rough_max_wavelength_m = 8.0;
  double rough_min_wavelength_m = 0.2;
  double rough_hurst = 0.8;
};

struct PlaneParams {
  double slope_deg = 0.0;   // [0, 60)
  double aspect_deg = 0.0;  // uphill direction, counter-clockwise from +x
};

struct StepParams {
  double height_m = 0.0;  // jump (may be negative)
  double x_m = 0.0;       // cells with centre x >= x_m are raised by height_m
};

// A parsed SPEC. Only the member matching `kind` is meaningful.
struct TerrainSpec {
  enum class Kind { kFlat, kPlane, kStep, kRock, kRandom, kDem };
  Kind kind = Kind::kFlat;
  std::string text;  // the SPEC as given, for messages and metadata
  PlaneParams plane;
  StepParams step;
  Rock rock;  // bury 0
  RandomTerrainParams random;
  std::string dem_path;  // dem:PATH (resolution from the sidecar, see load_dem)

  double slope_deg() const;  // nominal slope of the base plane
  double cfa() const;        // nominal rock area fraction (0 unless random)
  TerrainClass terrain_class() const { return classify_terrain(cfa(), slope_deg()); }
};

// Parses and range-checks a SPEC; throws TerrainSpecError naming the spec and the bad part.
TerrainSpec parse_terrain_spec(std::string_view spec);

// SPEC: flat | plane:SLOPE_DEG[,aspect=DEG] | step:HEIGHT_M@X_M | rock:DIAMETER_M@X,Y[,height=H] |
//       random:cfa=K,slope=DEG,seed=N[,aspect=,rough=,dmin=,dmax=,bury=,hratio=,clear=] |
//       dem:PATH     (see docs/terrain.md)
HeightGrid make_terrain(std::string_view spec, const TerrainExtent& extent);
HeightGrid make_terrain(const TerrainSpec& spec, const TerrainExtent& extent);

// A random terrain together with the rocks drawn for it (rocks whose centre lies in the extent,
// for statistics; rocks centred just outside still shape the grid's edge).
struct RandomTerrain {
  HeightGrid grid;
  std::vector<Rock> rocks;
};
RandomTerrain make_random_terrain(const RandomTerrainParams& p, const TerrainExtent& extent);

// An empty grid covering the extent: nx = round((x_max - x_min) / res) + 1 cell centres from
// x_min (same in y). Throws TerrainSpecError for an unusable extent.
HeightGrid make_grid(const TerrainExtent& extent);

}  // namespace rp::ground
