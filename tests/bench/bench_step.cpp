// Nanoseconds per step of the generated models (bench_models.cpp), dense vs modal, float vs
// double, against Eigen fixed-size matrices on the same dense coefficients and against the
// arithmetic lower bound: multiply-adds per step divided by the multiply-add throughput of this
// core, measured by a kernel of independent a·x + b updates compiled with the same flags.
//
// Usage: rtmor_bench_step [--steps N] [--inline]  the table (best of 7 repeats per entry)
//        rtmor_bench_step --parts [--steps N]     the modal step's output and update alone
//        rtmor_bench_step --one NAME --steps N    runs one model N steps (for callgrind)
// --inline lets the compiler inline the step into the timing loop (see step_once).
// NAME is e.g. Modal32F, Dense64D, Eigen16F.
#include <Eigen/Core>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "bench_models.hpp"

namespace {

volatile double g_sink = 0.0;
constexpr int kInputs = 4, kOutputs = 4, kInputBuffer = 1024;

template <typename Scalar>
const Scalar* input_buffer() {
  static Scalar buffer[kInputBuffer * kInputs];
  static bool filled = false;
  if (!filled) {
    unsigned state = 12345u;
    for (auto& v : buffer) {
      state = state * 1664525u + 1013904223u;
      v = static_cast<Scalar>(static_cast<double>(state >> 8) / 16777216.0 - 0.5);
    }
    filled = true;
  }
  return buffer;
}

template <typename ScalarType, int R>
struct EigenModel {
  using Scalar = ScalarType;
  using Vec = Eigen::Matrix<Scalar, R, 1>;
  Eigen::Matrix<Scalar, R, R> A;
  Eigen::Matrix<Scalar, R, kInputs> B;
  Eigen::Matrix<Scalar, kOutputs, R> C;
  Vec x = Vec::Zero();
  EigenModel(const double* a, const double* b, const double* c) {
    A = Eigen::Map<const Eigen::Matrix<double, R, R>>(a).template cast<Scalar>();
    B = Eigen::Map<const Eigen::Matrix<double, R, kInputs>>(b).template cast<Scalar>();
    C = Eigen::Map<const Eigen::Matrix<double, kOutputs, R>>(c).template cast<Scalar>();
  }
  void step(const Scalar* u, Scalar* y) noexcept {
    const Eigen::Map<const Eigen::Matrix<Scalar, kInputs, 1>> uu(u);
    Eigen::Map<Eigen::Matrix<Scalar, kOutputs, 1>> yy(y);
    yy.noalias() = C * x;
    Vec next;
    next.noalias() = A * x;
    next.noalias() += B * uu;
    x = next;
  }
};

// Every output of every step is consumed, as the rig consumes them: a sum over y[0] alone let
// the compiler drop the other outputs' multiply-adds from the inlined step (measured: r = 8 ran
// in 10 ns with y[0] alone, 15 ns with all four). One running sum per output keeps the
// consumer off the step's critical path.
struct OutputSums {
  double sum[kOutputs] = {};
  template <typename Scalar>
  void add(const Scalar* y) noexcept {
    for (int i = 0; i < kOutputs; ++i)
      sum[i] += static_cast<double>(y[i]);
  }
  double total() const noexcept {
    double t = 0.0;
    for (double s : sum)
      t += s;
    return t;
  }
};

// One step through a call the compiler may not inline, as a rig makes it: once per period, from
// a loop that reads sensors and writes the command in between, so that consecutive steps never
// overlap. Inlined into the tight loop below, the compiler may keep the state in registers
// across steps and the core may overlap one step's output sums with the next step's update,
// which a rig never sees (`--inline` measures that for comparison). The other parts time the
// step's halves alone and the call with no model at all (`--parts`).
enum class Part { kStep, kOutput, kUpdate, kEmptyCall };

template <Part part, typename Model>
[[gnu::noinline]] void call_once(Model& model, const typename Model::Scalar* u,
                                 typename Model::Scalar* y) noexcept {
  if constexpr (part == Part::kStep) {
    model.step(u, y);
  } else if constexpr (part == Part::kOutput) {
    model.output(u, y);
  } else if constexpr (part == Part::kUpdate) {
    model.update(u);
  } else {
    static_assert(kInputs == kOutputs);
    for (int i = 0; i < kOutputs; ++i)
      y[i] = u[i];
  }
}

bool g_inline = false;

template <typename Model, Part part = Part::kStep>
double run_steps(Model& model, long steps) {
  using Scalar = typename Model::Scalar;
  const Scalar* inputs = input_buffer<Scalar>();
  Scalar y[kOutputs] = {};
  OutputSums sums;
  if (g_inline && part == Part::kStep) {
    for (long k = 0; k < steps; ++k) {
      model.step(inputs + (k % kInputBuffer) * kInputs, y);
      sums.add(y);
    }
  } else {
    for (long k = 0; k < steps; ++k) {
      call_once<part>(model, inputs + (k % kInputBuffer) * kInputs, y);
      sums.add(y);
    }
  }
  return sums.total();
}

template <typename Model, Part part = Part::kStep>
double ns_per_step(Model& model, long steps) {
  double best = 1e300;
  for (int repeat = 0; repeat < 7; ++repeat) {
    const auto start = std::chrono::steady_clock::now();
    g_sink = g_sink + run_steps<Model, part>(model, steps);
    const std::chrono::duration<double, std::nano> elapsed =
        std::chrono::steady_clock::now() - start;
    best = std::min(best, elapsed.count() / static_cast<double>(steps));
  }
  return best;
}

// `--parts`: where a modal step's time goes. Each part is timed through its own call, best of 7;
// the parts overlap in the core, so they do not add up to the step.
template <int R, typename Modal>
void parts_row(long steps, double rate, const char* scalar) {
  auto modal = std::make_unique<Modal>();
  const double t_step = ns_per_step<Modal, Part::kStep>(*modal, steps);
  const double t_output = ns_per_step<Modal, Part::kOutput>(*modal, steps);
  const double t_update = ns_per_step<Modal, Part::kUpdate>(*modal, steps);
  const double t_empty = ns_per_step<Modal, Part::kEmptyCall>(*modal, steps);
  const double output_bound = static_cast<double>(R * kOutputs) / rate;
  const double update_bound = static_cast<double>(2L * R + R * kInputs) / rate;
  std::printf("| %2d | %-6s | %6.1f | %6.1f | %6.1f | %6.1f | %6.1f | %6.1f |\n", R, scalar, t_step,
              t_output, output_bound, t_update, update_bound, t_empty);
}

// Multiply-adds per nanosecond of this core with the build's instruction set: 12 independent
// accumulators of one 16-byte vector each (SSE2 width, what the project's flags target), updated
// as acc = acc·a + b, so that neither latency nor memory limits the rate.
template <typename Scalar>
double multiply_adds_per_ns() {
  using Vector16 [[gnu::vector_size(16)]] = Scalar;
  constexpr int kLanes = static_cast<int>(16 / sizeof(Scalar)), kChains = 12;
  Vector16 acc[kChains];
  for (int c = 0; c < kChains; ++c)
    for (int l = 0; l < kLanes; ++l)
      acc[c][l] = static_cast<Scalar>(1.0 + 1e-3 * (c * kLanes + l));
  Vector16 a, b;
  for (int l = 0; l < kLanes; ++l) {
    a[l] = static_cast<Scalar>(0.999999);
    b[l] = static_cast<Scalar>(1e-7);
  }
  const long iterations = 5000000;
  double best = 0.0;
  for (int repeat = 0; repeat < 7; ++repeat) {
    const auto start = std::chrono::steady_clock::now();
    for (long it = 0; it < iterations; ++it) {
#pragma GCC unroll 12
      for (int c = 0; c < kChains; ++c)
        acc[c] = acc[c] * a + b;
    }
    const std::chrono::duration<double, std::nano> elapsed =
        std::chrono::steady_clock::now() - start;
    best = std::max(best, static_cast<double>(iterations) * kChains * kLanes / elapsed.count());
  }
  double sum = 0.0;
  for (int c = 0; c < kChains; ++c)
    for (int l = 0; l < kLanes; ++l)
      sum += static_cast<double>(acc[c][l]);
  g_sink = g_sink + sum;
  return best;
}

template <int R>
long dense_multiply_adds() {
  return static_cast<long>(R) * R + static_cast<long>(R) * (kInputs + kOutputs);
}
template <int R>
long modal_multiply_adds() {
  return 2L * R + static_cast<long>(R) * (kInputs + kOutputs);
}

template <int R, typename Scalar, typename Dense, typename Modal>
void table_rows(const double* a, const double* b, const double* c, long steps, double rate,
                const char* scalar) {
  auto dense = std::make_unique<Dense>();
  auto modal = std::make_unique<Modal>();
  auto eigen = std::make_unique<EigenModel<Scalar, R>>(a, b, c);
  const double t_dense = ns_per_step(*dense, steps);
  const double t_modal = ns_per_step(*modal, steps);
  const double t_eigen = ns_per_step(*eigen, steps);
  const double bound = static_cast<double>(modal_multiply_adds<R>()) / rate;
  const double best = std::min(t_dense, t_modal);
  std::printf("| %2d | %-6s | %8.1f | %8.1f | %8.1f | %8.1f | %5.2f | %5.2f | %5.2f |\n", R, scalar,
              t_dense, t_modal, t_eigen, bound, t_dense / t_modal, t_dense / t_eigen, best / bound);
}

template <typename Model>
int run_one(long steps) {
  auto model = std::make_unique<Model>();
  g_sink = g_sink + run_steps(*model, steps);
  return 0;
}

template <typename Scalar, int R>
int run_one_eigen(const double* a, const double* b, const double* c, long steps) {
  auto model = std::make_unique<EigenModel<Scalar, R>>(a, b, c);
  g_sink = g_sink + run_steps(*model, steps);
  return 0;
}

}  // namespace

#define RTMOR_BENCH_ONE(R)                                                     \
  if (name == "Dense" #R "F")                                                  \
    return run_one<bench::Dense##R##F>(steps);                                 \
  if (name == "Dense" #R "D")                                                  \
    return run_one<bench::Dense##R##D>(steps);                                 \
  if (name == "Modal" #R "F")                                                  \
    return run_one<bench::Modal##R##F>(steps);                                 \
  if (name == "Modal" #R "D")                                                  \
    return run_one<bench::Modal##R##D>(steps);                                 \
  if (name == "Eigen" #R "F")                                                  \
    return run_one_eigen<float, R>(kEigenA##R, kEigenB##R, kEigenC##R, steps); \
  if (name == "Eigen" #R "D")                                                  \
    return run_one_eigen<double, R>(kEigenA##R, kEigenB##R, kEigenC##R, steps);

int main(int argc, char** argv) {
  long steps = 200000;
  std::string name;
  bool parts = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--inline") == 0) {
      g_inline = true;
    } else if (std::strcmp(argv[i], "--parts") == 0) {
      parts = true;
    } else if (i + 1 < argc && std::strcmp(argv[i], "--steps") == 0) {
      steps = std::atol(argv[++i]);
    } else if (i + 1 < argc && std::strcmp(argv[i], "--one") == 0) {
      name = argv[++i];
    } else {
      std::fprintf(stderr,
                   "usage: rtmor_bench_step [--steps N] [--inline | --parts] [--one NAME]\n");
      return 2;
    }
  }
  if (!name.empty()) {
    RTMOR_BENCH_ONE(8)
    RTMOR_BENCH_ONE(16)
    RTMOR_BENCH_ONE(32)
    RTMOR_BENCH_ONE(64)
    std::fprintf(stderr, "unknown model %s\n", name.c_str());
    return 2;
  }
  const double rate_f = multiply_adds_per_ns<float>(), rate_d = multiply_adds_per_ns<double>();
  std::printf("multiply-add throughput (this build's ISA): float %.2f /ns, double %.2f /ns\n",
              rate_f, rate_d);
  if (parts) {
    std::printf("%ld calls per entry, best of 7; the modal step and its parts, ns\n\n", steps);
    std::printf(
        "|  r | scalar | step | output | output bound | update | update bound | empty call "
        "|\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    parts_row<8, bench::Modal8F>(steps, rate_f, "float");
    parts_row<8, bench::Modal8D>(steps, rate_d, "double");
    parts_row<16, bench::Modal16F>(steps, rate_f, "float");
    parts_row<16, bench::Modal16D>(steps, rate_d, "double");
    parts_row<32, bench::Modal32F>(steps, rate_f, "float");
    parts_row<32, bench::Modal32D>(steps, rate_d, "double");
    parts_row<64, bench::Modal64F>(steps, rate_f, "float");
    parts_row<64, bench::Modal64D>(steps, rate_d, "double");
    return 0;
  }
  std::printf(
      "%ld steps per entry, best of 7, step %s; bound = modal multiply-adds / throughput\n\n",
      steps, g_inline ? "inlined into the loop" : "called, not inlined");
  std::printf(
      "|  r | scalar | dense ns | modal ns | Eigen ns | bound ns | dense/modal | "
      "dense/Eigen | best/bound |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  table_rows<8, float, bench::Dense8F, bench::Modal8F>(kEigenA8, kEigenB8, kEigenC8, steps, rate_f,
                                                       "float");
  table_rows<8, double, bench::Dense8D, bench::Modal8D>(kEigenA8, kEigenB8, kEigenC8, steps, rate_d,
                                                        "double");
  table_rows<16, float, bench::Dense16F, bench::Modal16F>(kEigenA16, kEigenB16, kEigenC16, steps,
                                                          rate_f, "float");
  table_rows<16, double, bench::Dense16D, bench::Modal16D>(kEigenA16, kEigenB16, kEigenC16, steps,
                                                           rate_d, "double");
  table_rows<32, float, bench::Dense32F, bench::Modal32F>(kEigenA32, kEigenB32, kEigenC32, steps,
                                                          rate_f, "float");
  table_rows<32, double, bench::Dense32D, bench::Modal32D>(kEigenA32, kEigenB32, kEigenC32, steps,
                                                           rate_d, "double");
  table_rows<64, float, bench::Dense64F, bench::Modal64F>(kEigenA64, kEigenB64, kEigenC64, steps,
                                                          rate_f, "float");
  table_rows<64, double, bench::Dense64D, bench::Modal64D>(kEigenA64, kEigenB64, kEigenC64, steps,
                                                           rate_d, "double");
  std::printf("\nmultiply-adds per step: dense r^2 + 8r, modal 2r + 8r (m = p = 4)\n");
  return 0;
}
