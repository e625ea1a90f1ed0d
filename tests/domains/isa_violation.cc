// Built with -mavx2 (tests/CMakeLists.txt): a function outside the rollout
// kernels that uses AVX, which tests/domains/kernel_isa_check.sh must report.
using V4d = double __attribute__((vector_size(32)));

[[gnu::noinline]] void ScaleAndAdd(V4d* y, const V4d* x, double a, int n) {
  for (int i = 0; i < n; ++i) y[i] += a * x[i];
}

int main(int argc, char**) {
  V4d x[2] = {{1, 2, 3, 4}, {5, 6, 7, 8}}, y[2] = {};
  ScaleAndAdd(y, x, 0.5, argc + 1);
  return y[0][0] == 0.5 ? 0 : 1;
}
