// Compute-heavy floating point for the emulator benchmark: n-body steps and a matrix product.
#include <math.h>
#include <stdio.h>

enum { kBodies = 32, kSteps = 400, kM = 64 };

int main(void) {
  double x[kBodies][3], v[kBodies][3], m[kBodies];
  for (int i = 0; i < kBodies; ++i) {
    for (int k = 0; k < 3; ++k) {
      x[i][k] = (i * 7 + k * 3) % 11 - 5.0;
      v[i][k] = ((i + k) % 5 - 2) * 0.01;
    }
    m[i] = 1.0 + (i % 3);
  }
  for (int s = 0; s < kSteps; ++s) {
    for (int i = 0; i < kBodies; ++i) {
      double a[3] = {0, 0, 0};
      for (int j = 0; j < kBodies; ++j) {
        if (i == j) continue;
        double d[3], r2 = 1e-3;
        for (int k = 0; k < 3; ++k) {
          d[k] = x[j][k] - x[i][k];
          r2 += d[k] * d[k];
        }
        const double inv = m[j] / (r2 * sqrt(r2));
        for (int k = 0; k < 3; ++k) a[k] += d[k] * inv;
      }
      for (int k = 0; k < 3; ++k) v[i][k] += 0.001 * a[k];
    }
    for (int i = 0; i < kBodies; ++i)
      for (int k = 0; k < 3; ++k) x[i][k] += 0.001 * v[i][k];
  }
  static float A[kM][kM], B[kM][kM], C[kM][kM];
  for (int i = 0; i < kM; ++i)
    for (int j = 0; j < kM; ++j) {
      A[i][j] = (float)((i * j) % 7) * 0.25f;
      B[i][j] = (float)((i + 2 * j) % 5) - 2.0f;
    }
  for (int r = 0; r < 4; ++r)
    for (int i = 0; i < kM; ++i)
      for (int j = 0; j < kM; ++j) {
        float acc = 0;
        for (int k = 0; k < kM; ++k) acc += A[i][k] * B[k][j];
        C[i][j] = acc + r;
      }
  double e = 0;
  for (int i = 0; i < kBodies; ++i)
    e += m[i] * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
  printf("energy %.12e x0 %.12f c %.3f %.3f\n", e, x[0][0], C[3][5], C[63][63]);
  return 0;
}
