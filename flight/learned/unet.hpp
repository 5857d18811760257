#pragma once
// The learned heuristic's network (paper, "Learned Heuristic"; FACTS §9): a 3-level U-Net that
// maps the heightmap to 8 heading channels, each a logit of P(ACE finds the pose infeasible).
//
// Input: the 0.10 m heightmap folded 2 x 2 into label cells of 0.20 m (flight/learned/learned.hpp,
// prepare_input): channels 0-3, the four sub-cell heights off the map's least-squares plane,
// (z - plane) / height_scale_m, 0 where unknown; channels 4-7, 1 where the sub-cell is known,
// else 0; channels 8-9, the plane's slopes dz/dx and dz/dy. Channel k of the output is the
// heading k · 45 deg, counter-clockwise from world +x, for a pose at the label cell's centre.
//
//   enc1 = conv3(conv3(in))               W0 @ N    (conv3: 3 x 3, zero padding, ReLU)
//   enc2 = conv3(conv3(pool(enc1)))       W1 @ N/2  (pool: 2 x 2 max)
//   mid  = conv3(conv3(pool(enc2)))       W2 @ N/4
//   dec2 = conv3(conv3([up(mid), enc2]))  W1 @ N/2  (up: nearest x2; [a, b]: a's channels, b's)
//   dec1 = conv3(conv3([up(dec2), enc1])) W0 @ N
//   out  = conv1(dec1)                    8 @ N     (1 x 1, no ReLU: logits)
// The same network in PyTorch: tools/learn/unet.py. Every sum is a chain of fmaf in a fixed order
// (bias, then input channel, kernel row, kernel column), so the host and the PowerPC 750 give the
// same bits (both fuse in hardware). No heap after load().
#include <cstdint>
#include <string>
#include <vector>

namespace rp::flight {

constexpr int kLearnedHeadings = 8;
constexpr int kLearnedInputChannels = 10;
constexpr int kLearnedLevels = 3;

struct UnetShape {
  int grid = 80;  // label cells per side (the heightmap's side / 2)
  int widths[kLearnedLevels] = {8, 16, 32};
  float height_scale_m = 0.25f;  // input normalisation
};

// One convolution's tensors, PyTorch layout: weight [cout][cin][k][k], bias [cout].
struct ConvTensor {
  int cin = 0, cout = 0, k = 0;
  const float* weight = nullptr;
  const float* bias = nullptr;
};

constexpr int kUnetConvs = 11;  // enc1 a/b, enc2 a/b, mid a/b, dec2 a/b, dec1 a/b, head
// Tensor shapes of the architecture, in file order (names as tools/learn/unet.py's state_dict).
struct ConvSpec {
  const char* name;
  int cin, cout, k;
};
void unet_conv_specs(const UnetShape& shape, ConvSpec out[kUnetConvs]);

class Unet {
 public:
  // Sizes every buffer for the shape (grid a multiple of 16: each level's side a multiple of 4);
  // `tensors` must point at storage that outlives the Unet.
  void init(const UnetShape& shape, const ConvTensor tensors[kUnetConvs]);
  bool ready() const { return ready_; }
  const UnetShape& shape() const { return shape_; }

  // `input`: kLearnedInputChannels planes of grid x grid, row-major. Writes
  // kLearnedHeadings planes of logits, grid x grid.
  void forward(const float* input, float* logits);
  // Multiply-adds of one forward pass.
  long long multiply_adds() const;

 private:
  struct Buf {
    int ch = 0, n = 0;  // channels, side (interior); stored with a zero border of 1
    std::vector<float> v;
    float* plane(int c) { return v.data() + static_cast<std::size_t>(c) * (n + 2) * (n + 2); }
  };
  static void alloc(Buf& b, int ch, int n);
  void conv3(Buf& in, int c0, int cin, const ConvTensor& t, Buf& out, int o0);
  static void pool(Buf& in, int c0, int ch, Buf& out);
  static void upsample(Buf& in, int ch, Buf& out);

  UnetShape shape_;
  ConvTensor t_[kUnetConvs];
  Buf in_, tmp1_, cat1_, pool1_, tmp2_, cat2_, pool2_, tmp3_, mid_, dec2_, dec1_;
  bool ready_ = false;
};

}  // namespace rp::flight
