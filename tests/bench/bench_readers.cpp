// Reader throughput on large dense models (issue 3: rows of 50 kB and more, n >= 5000 read in time
// linear in the file size). For each n the same random A (n x n) is written as a numeric table, a
// MATLAB script, a MATRIXx FSAVE file with (1P3E25.17) and, as the peer, a MatrixMarket array
// file; each is parsed from memory and timed (best of 3). Linear time shows as a constant MB/s
// across n (a quadratic reader would slow down 4x per doubling of the file).
// Usage: bench_readers [n ...]   (default 500 1000 2000)
#include <fmt/format.h>

#include <time.h>

#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "io/matlab_script.hpp"
#include "io/matrix_market.hpp"
#include "io/matrixx_fsave.hpp"
#include "io/numeric_table.hpp"

using namespace rtmor;

namespace {

double best_seconds(const std::function<void()>& run) {
  double best = 1e300;
  for (int k = 0; k < 3; ++k) {
    timespec t0{}, t1{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
    run();
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t1);
    const double seconds = static_cast<double>(t1.tv_sec - t0.tv_sec) +
                           1e-9 * static_cast<double>(t1.tv_nsec - t0.tv_nsec);
    best = std::min(best, seconds);
  }
  return best;
}

std::string fsave_text(const Matrix& a) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "MATRIXx bench\nA {} {} 0(1P3E25.17)\n", a.rows(),
                 a.cols());
  for (Index k = 0; k < a.size(); ++k) {
    fmt::format_to(std::back_inserter(out), "{:25.16E}", a.data()[k]);
    if (k % 3 == 2 || k + 1 == a.size())
      fmt::format_to(std::back_inserter(out), "\n");
  }
  return fmt::to_string(out);
}

std::string table_text(const Matrix& a) {
  fmt::memory_buffer out;
  for (Index i = 0; i < a.rows(); ++i) {
    for (Index j = 0; j < a.cols(); ++j)
      fmt::format_to(std::back_inserter(out), " {:.17g}", a(i, j));
    fmt::format_to(std::back_inserter(out), "\n");
  }
  return fmt::to_string(out);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<Index> sizes;
  for (int k = 1; k < argc; ++k)
    sizes.push_back(std::atol(argv[k]));
  if (sizes.empty())
    sizes = {500, 1000, 2000};
  fmt::print("{:>6} {:>16} {:>10} {:>10} {:>10}\n", "n", "reader", "MB", "cpu s", "MB/s");
  for (const Index n : sizes) {
    std::mt19937_64 random(42);
    std::normal_distribution<double> normal;
    Matrix a(n, n);
    for (Index k = 0; k < a.size(); ++k)
      a.data()[k] = normal(random) * 1e3;
    StateSpace model;
    model.A = a;
    model.B = Matrix(n, 0);
    model.C = Matrix(0, n);
    model.D = Matrix(0, 0);
    const std::string table = table_text(a), script = format_matlab_script(model),
                      fsave = fsave_text(a), mtx = format_matrix_market(a);
    const ReaderOptions options;
    const auto report = [n](const char* name, const std::string& text,
                            const std::function<void()>& run) {
      const double s = best_seconds(run);
      const double mb = static_cast<double>(text.size()) / 1e6;
      fmt::print("{:>6} {:>16} {:>10.1f} {:>10.3f} {:>10.1f}\n", n, name, mb, s, mb / s);
    };
    report("numeric-table", table, [&] { parse_numeric_table(table, "t", "A", options, nullptr); });
    report("matlab-script", script, [&] { read_matlab_script(script, "s", options, nullptr); });
    report("matrixx-fsave", fsave, [&] { read_matrixx_fsave(fsave, "f", options, nullptr); });
    report("matrix-market", mtx, [&] { parse_matrix_market(mtx, "m"); });
  }
  return 0;
}
