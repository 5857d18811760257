#pragma once
// The learned heuristic layer (paper, "Learned Heuristic" / "Integration"; docs/learned.md):
// once a cycle the U-Net turns the heightmap into 8 heading channels of P(ACE infeasible) at
// 0.20 m; ranking samples them along each path (the two headings nearest the path's heading,
// weighted by nearness) times a cost factor; the costmap adds the mean probability over each
// cell and the 8 headings, times a factor, so it reaches the Dijkstra cost-to-go as well.
// ACE still judges every path: the layer only reorders them.
//
// The weights come from a model file (docs/learned.md, "Weight file") read at boot by the app;
// load() refuses a file whose version, CRC, architecture, cell size, ACE hash or ACE revision do
// not match this flight. All buffers are sized in load(); infer() allocates nothing.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "flight/learned/unet.hpp"
#include "flight/map/heightmap.hpp"

namespace rp::flight {

struct PlannerParams;

struct LearnedParams {
  bool enabled = false;
  double path_cost_s_per_m = 100.0;    // [s/m] added per metre of path at P = 1 (assumption)
  double costmap_cost_s_per_m = 20.0;  // [s/m] added to a costmap cell at mean P = 1 (assumption)

  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("path_cost_s_per_m", path_cost_s_per_m, "s/m", 0.0, 1e6);
    v("costmap_cost_s_per_m", costmap_cost_s_per_m, "s/m", 0.0, 1e6);
  }
  template <class V>
  void check(V&) {}
};

constexpr char kModelMagic[4] = {'R', 'P', 'L', 'H'};
constexpr std::uint16_t kModelVersion = 2;  // 2: the ACE revision after the ACE hash
constexpr const char* kModelArchitecture = "unet3";

// What ACE's verdicts — the labels — depend on: ACE's parameters, the rover geometry, the
// heightmap's cells and the plane fit ACE measures from. A model trained on labels of another
// ACE is refused (CRC-32 over the fields, big-endian, in visit() order).
std::uint32_t ace_params_hash(const PlannerParams& params);

// The model file's header and tensors, parsed and checked.
struct LearnedModel {
  UnetShape shape;
  double cell_m = 0.10;  // heightmap cell the model was trained on
  int map_cells = 160;   // heightmap side
  std::uint32_t ace_hash = 0;
  std::uint16_t ace_revision = 0;  // ACE's code revision the labels came from (kAceRevision)
  std::vector<float> storage;      // every tensor, in file order
  ConvTensor tensors[kUnetConvs];
};

// Parses a model file for a flight planning with `params`. The cell size must be the model's
// and the heightmap the model's or a multiple of 4 cells larger (the network then sees its
// central window, on the same label cells). The model's ACE hash must be that of `params` on a map
// of the model's own size (the labels were made on such maps), and its ACE revision this flight's
// kAceRevision. On any mismatch or damage, returns false and says what in `error`.
bool parse_model(const std::uint8_t* data, std::size_t size, const PlannerParams& params,
                 LearnedModel& out, std::string& error);

// The heightmap's least-squares plane z = z_m + slope_x·dx + slope_y·dy over its known cells
// (dx, dy from the map's centre, metres); level through the mean height when the fit is ill-posed,
// zero when nothing is known. The network sees heights off this plane and its two slopes: the
// whole map's slope, left in the heights, would swamp the local relief ACE judges.
struct MapPlane {
  double z_m = 0, slope_x = 0, slope_y = 0;
};
MapPlane fit_map_plane(const Heightmap& map);
// The same over the n x n cells from (first, first): the network's window of a larger map.
MapPlane fit_map_plane(const Heightmap& map, int first, int n);

class LearnedLayer {
 public:
  LearnedLayer(const LearnedParams& params, const MapParams& map);
  // Takes the parsed model (its storage moves in) and sizes the buffers. Boot only.
  void load(LearnedModel&& model);
  bool loaded() const { return unet_.ready(); }
  void set_params(const LearnedParams& p) { params_ = p; }
  const LearnedParams& params() const { return params_; }

  // The network's input from the heightmap (folded, normalised; see unet.hpp) and one forward
  // pass; then the probabilities. Places the grid where the heightmap lies now: on the whole map,
  // or on its central window of the trained size when the flight maps more (the deep tree).
  void infer(const Heightmap& map);
  // P(infeasible) at a world pose, from the two nearest heading channels; 0 off the grid or where
  // the label cell's heightmap block is wholly unknown (the network has no input there).
  float probability(double x_m, double y_m, double heading_rad) const;
  // Mean P over the label cells centred in [x0, x1) x [y0, y1) and the 8 headings (known cells
  // only); NaN when none is known.
  double mean_probability(double x0, double y0, double x1, double y1) const;

  // Fills the network input for `map` (tests and the dataset tools share this exact step).
  void prepare_input(const Heightmap& map, float* input) const;
  const float* input() const { return input_.data(); }
  const float* logits() const { return logits_.data(); }
  const float* probabilities() const { return prob_.data(); }
  int grid() const { return grid_; }
  // First heightmap cell (both axes) of the network's window: 0 unless the flight maps more
  // than the model was trained on.
  int window_first_cell() const { return window_first_; }
  double grid_cell_m() const { return 2 * cell_; }
  double grid_min_x() const { return x0_; }
  double grid_min_y() const { return y0_; }
  long long multiply_adds() const { return unet_.multiply_adds(); }
  const LearnedModel& model() const { return model_; }

 private:
  LearnedParams params_;
  double cell_;
  int map_cells_;         // the flight's heightmap side
  int grid_;              // the network's label grid side (the model's, once loaded)
  int window_first_ = 0;  // first heightmap cell of the network's window, both axes
  LearnedModel model_;
  Unet unet_;
  std::vector<float> input_, logits_, prob_;
  std::vector<std::uint8_t> known_;  // per label cell: any sub-cell known
  double x0_ = 0, y0_ = 0;
};

}  // namespace rp::flight
