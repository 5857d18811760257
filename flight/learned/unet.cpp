#include "flight/learned/unet.hpp"

#include <cmath>

// On x86-64 hosts the convolution has a second copy built with the FMA instructions, which the
// loader picks where the CPU has them: std::fmaf is then one instruction instead of a call into
// libm (host inference 96 -> 12 ms a cycle; docs/performance.md). Both are the fused, singly
// rounded multiply-add of the 750's fmadds, so no bit changes (integration.targets_agree_*).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define RP_HOST_FMA_CLONES __attribute__((target_clones("fma", "default")))
#else
#define RP_HOST_FMA_CLONES
#endif

namespace rp::flight {

void unet_conv_specs(const UnetShape& s, ConvSpec out[kUnetConvs]) {
  const int w0 = s.widths[0], w1 = s.widths[1], w2 = s.widths[2];
  const ConvSpec specs[kUnetConvs] = {{"enc1.a", kLearnedInputChannels, w0, 3},
                                      {"enc1.b", w0, w0, 3},
                                      {"enc2.a", w0, w1, 3},
                                      {"enc2.b", w1, w1, 3},
                                      {"mid.a", w1, w2, 3},
                                      {"mid.b", w2, w2, 3},
                                      {"dec2.a", w2 + w1, w1, 3},
                                      {"dec2.b", w1, w1, 3},
                                      {"dec1.a", w1 + w0, w0, 3},
                                      {"dec1.b", w0, w0, 3},
                                      {"head", w0, kLearnedHeadings, 1}};
  for (int i = 0; i < kUnetConvs; ++i) out[i] = specs[i];
}

void Unet::alloc(Buf& b, int ch, int n) {
  b.ch = ch;
  b.n = n;
  b.v.assign(static_cast<std::size_t>(ch) * (n + 2) * (n + 2), 0.f);  // borders stay zero
}

void Unet::init(const UnetShape& shape, const ConvTensor tensors[kUnetConvs]) {
  shape_ = shape;
  for (int i = 0; i < kUnetConvs; ++i) t_[i] = tensors[i];
  const int n = shape.grid, w0 = shape.widths[0], w1 = shape.widths[1], w2 = shape.widths[2];
  alloc(in_, kLearnedInputChannels, n);
  alloc(tmp1_, w0, n);
  alloc(cat1_, w1 + w0, n);
  alloc(pool1_, w0, n / 2);
  alloc(tmp2_, w1, n / 2);
  alloc(cat2_, w2 + w1, n / 2);
  alloc(pool2_, w1, n / 4);
  alloc(tmp3_, w2, n / 4);
  alloc(mid_, w2, n / 4);
  alloc(dec2_, w1, n / 2);
  alloc(dec1_, w0, n);
  ready_ = true;
}

long long Unet::multiply_adds() const {
  long long total = 0;
  const int n = shape_.grid;
  const int side[kUnetConvs] = {n, n, n / 2, n / 2, n / 4, n / 4, n / 2, n / 2, n, n, n};
  for (int i = 0; i < kUnetConvs; ++i)
    total += 1LL * side[i] * side[i] * t_[i].cin * t_[i].cout * t_[i].k * t_[i].k;
  return total;
}

// 3 x 3 convolution with zero padding and ReLU, input channels [c0, c0 + cin) of `in` into
// output channels [o0, o0 + cout) of `out`. Register-tiled for the 750's 32 FPRs: four output
// channels x four pixels in flight (16 named accumulators, the 6 inputs of a kernel row, one
// channel's 3 weights), each input loaded once per tile and kernel row: 0.375 loads a
// multiply-add, against 0.5 for a tile of two channels (docs/performance.md). Each output's sum
// is still bias, then ci, ky, kx in order, so the tiling does not change a bit. Written out: with
// loops over accumulator arrays, GCC 12 kept them in memory on the 750 (3-5 x the cycles).
RP_HOST_FMA_CLONES void Unet::conv3(Buf& in, int c0, int cin, const ConvTensor& t, Buf& out,
                                    int o0) {
  const int n = in.n, stride = n + 2;
  const std::size_t wstride = static_cast<std::size_t>(cin) * 9;  // one output channel's weights
  // Row by row, every group of four output channels in turn: the three input rows of all
  // channels a row reads stay in the 750's 32 KB data cache across the groups.
  for (int y = 0; y < n; ++y) {
    for (int co = 0; co < t.cout; co += 4) {
      for (int x = 0; x < n; x += 4) {
        float a00 = t.bias[co + 0], a01 = a00, a02 = a00, a03 = a00;
        float a10 = t.bias[co + 1], a11 = a10, a12 = a10, a13 = a10;
        float a20 = t.bias[co + 2], a21 = a20, a22 = a20, a23 = a20;
        float a30 = t.bias[co + 3], a31 = a30, a32 = a30, a33 = a30;
        for (int ci = 0; ci < cin; ++ci) {
          const float* w0 = t.weight + static_cast<std::size_t>(co) * wstride + ci * 9;
          const float *w1 = w0 + wstride, *w2 = w1 + wstride, *w3 = w2 + wstride;
          const float* src = in.plane(c0 + ci) + y * stride + x;
          for (int ky = 0; ky < 3; ++ky) {
            const float* r = src + ky * stride;
            const float r0 = r[0], r1 = r[1], r2 = r[2], r3 = r[3], r4 = r[4], r5 = r[5];
            {  // output channel co + 0
              const float* wc = w0 + 3 * ky;
              const float u0 = wc[0], u1 = wc[1], u2 = wc[2];
              a00 = std::fmaf(u0, r0, a00);
              a01 = std::fmaf(u0, r1, a01);
              a02 = std::fmaf(u0, r2, a02);
              a03 = std::fmaf(u0, r3, a03);
              a00 = std::fmaf(u1, r1, a00);
              a01 = std::fmaf(u1, r2, a01);
              a02 = std::fmaf(u1, r3, a02);
              a03 = std::fmaf(u1, r4, a03);
              a00 = std::fmaf(u2, r2, a00);
              a01 = std::fmaf(u2, r3, a01);
              a02 = std::fmaf(u2, r4, a02);
              a03 = std::fmaf(u2, r5, a03);
            }
            {  // output channel co + 1
              const float* wc = w1 + 3 * ky;
              const float u0 = wc[0], u1 = wc[1], u2 = wc[2];
              a10 = std::fmaf(u0, r0, a10);
              a11 = std::fmaf(u0, r1, a11);
              a12 = std::fmaf(u0, r2, a12);
              a13 = std::fmaf(u0, r3, a13);
              a10 = std::fmaf(u1, r1, a10);
              a11 = std::fmaf(u1, r2, a11);
              a12 = std::fmaf(u1, r3, a12);
              a13 = std::fmaf(u1, r4, a13);
              a10 = std::fmaf(u2, r2, a10);
              a11 = std::fmaf(u2, r3, a11);
              a12 = std::fmaf(u2, r4, a12);
              a13 = std::fmaf(u2, r5, a13);
            }
            {  // output channel co + 2
              const float* wc = w2 + 3 * ky;
              const float u0 = wc[0], u1 = wc[1], u2 = wc[2];
              a20 = std::fmaf(u0, r0, a20);
              a21 = std::fmaf(u0, r1, a21);
              a22 = std::fmaf(u0, r2, a22);
              a23 = std::fmaf(u0, r3, a23);
              a20 = std::fmaf(u1, r1, a20);
              a21 = std::fmaf(u1, r2, a21);
              a22 = std::fmaf(u1, r3, a22);
              a23 = std::fmaf(u1, r4, a23);
              a20 = std::fmaf(u2, r2, a20);
              a21 = std::fmaf(u2, r3, a21);
              a22 = std::fmaf(u2, r4, a22);
              a23 = std::fmaf(u2, r5, a23);
            }
            {  // output channel co + 3
              const float* wc = w3 + 3 * ky;
              const float u0 = wc[0], u1 = wc[1], u2 = wc[2];
              a30 = std::fmaf(u0, r0, a30);
              a31 = std::fmaf(u0, r1, a31);
              a32 = std::fmaf(u0, r2, a32);
              a33 = std::fmaf(u0, r3, a33);
              a30 = std::fmaf(u1, r1, a30);
              a31 = std::fmaf(u1, r2, a31);
              a32 = std::fmaf(u1, r3, a32);
              a33 = std::fmaf(u1, r4, a33);
              a30 = std::fmaf(u2, r2, a30);
              a31 = std::fmaf(u2, r3, a31);
              a32 = std::fmaf(u2, r4, a32);
              a33 = std::fmaf(u2, r5, a33);
            }
          }
        }
        float* d0 = out.plane(o0 + co + 0) + (y + 1) * stride + x + 1;
        float* d1 = out.plane(o0 + co + 1) + (y + 1) * stride + x + 1;
        float* d2 = out.plane(o0 + co + 2) + (y + 1) * stride + x + 1;
        float* d3 = out.plane(o0 + co + 3) + (y + 1) * stride + x + 1;
        d0[0] = a00 > 0.f ? a00 : 0.f;
        d0[1] = a01 > 0.f ? a01 : 0.f;
        d0[2] = a02 > 0.f ? a02 : 0.f;
        d0[3] = a03 > 0.f ? a03 : 0.f;
        d1[0] = a10 > 0.f ? a10 : 0.f;
        d1[1] = a11 > 0.f ? a11 : 0.f;
        d1[2] = a12 > 0.f ? a12 : 0.f;
        d1[3] = a13 > 0.f ? a13 : 0.f;
        d2[0] = a20 > 0.f ? a20 : 0.f;
        d2[1] = a21 > 0.f ? a21 : 0.f;
        d2[2] = a22 > 0.f ? a22 : 0.f;
        d2[3] = a23 > 0.f ? a23 : 0.f;
        d3[0] = a30 > 0.f ? a30 : 0.f;
        d3[1] = a31 > 0.f ? a31 : 0.f;
        d3[2] = a32 > 0.f ? a32 : 0.f;
        d3[3] = a33 > 0.f ? a33 : 0.f;
      }
    }
  }
}

void Unet::pool(Buf& in, int c0, int ch, Buf& out) {
  const int n = out.n, si = in.n + 2, so = n + 2;
  for (int c = 0; c < ch; ++c) {
    const float* s = in.plane(c0 + c);
    float* d = out.plane(c);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const float* p = s + (2 * y + 1) * si + 2 * x + 1;
        float m = p[0];
        m = p[1] > m ? p[1] : m;
        m = p[si] > m ? p[si] : m;
        m = p[si + 1] > m ? p[si + 1] : m;
        d[(y + 1) * so + x + 1] = m;
      }
  }
}

// Nearest-neighbour x2 into channels [0, ch) of `out`.
void Unet::upsample(Buf& in, int ch, Buf& out) {
  const int n = out.n, si = in.n + 2, so = n + 2;
  for (int c = 0; c < ch; ++c) {
    const float* s = in.plane(c);
    float* d = out.plane(c);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) d[(y + 1) * so + x + 1] = s[(y / 2 + 1) * si + x / 2 + 1];
  }
}

void Unet::forward(const float* input, float* logits) {
  const int n = shape_.grid, stride = n + 2;
  const int w0 = shape_.widths[0], w1 = shape_.widths[1], w2 = shape_.widths[2];
  for (int c = 0; c < kLearnedInputChannels; ++c) {
    float* d = in_.plane(c);
    const float* s = input + static_cast<std::size_t>(c) * n * n;
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) d[(y + 1) * stride + x + 1] = s[y * n + x];
  }
  conv3(in_, 0, kLearnedInputChannels, t_[0], tmp1_, 0);
  conv3(tmp1_, 0, w0, t_[1], cat1_, w1);  // enc1, kept for the skip into dec1
  pool(cat1_, w1, w0, pool1_);
  conv3(pool1_, 0, w0, t_[2], tmp2_, 0);
  conv3(tmp2_, 0, w1, t_[3], cat2_, w2);  // enc2, kept for the skip into dec2
  pool(cat2_, w2, w1, pool2_);
  conv3(pool2_, 0, w1, t_[4], tmp3_, 0);
  conv3(tmp3_, 0, w2, t_[5], mid_, 0);
  upsample(mid_, w2, cat2_);
  conv3(cat2_, 0, w2 + w1, t_[6], tmp2_, 0);
  conv3(tmp2_, 0, w1, t_[7], dec2_, 0);
  upsample(dec2_, w1, cat1_);
  conv3(cat1_, 0, w1 + w0, t_[8], tmp1_, 0);
  conv3(tmp1_, 0, w0, t_[9], dec1_, 0);
  // The 1 x 1 head: logits, no ReLU.
  const ConvTensor& h = t_[10];
  for (int co = 0; co < h.cout; ++co) {
    float* d = logits + static_cast<std::size_t>(co) * n * n;
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        float a = h.bias[co];
        for (int ci = 0; ci < h.cin; ++ci)
          a = std::fmaf(h.weight[co * h.cin + ci], dec1_.plane(ci)[(y + 1) * stride + x + 1], a);
        d[y * n + x] = a;
      }
  }
}

}  // namespace rp::flight
