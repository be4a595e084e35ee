// bench_post: modal-ke and classify on a long history (1 million steps, the state of a plate of
// 300 nodes x 5 freedoms sampled every 100 steps, 8 modes), wall time and peak memory printed.
// A benchmark, not a test: nothing is asserted.
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "libdel/core/log.hpp"
#include "libdel/io/history_writer.hpp"
#include "libdel/post/post_runs.hpp"

namespace {
double peak_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}
}  // namespace

int main() {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("del-bench-post-" + del::io::new_uuid());
  fs::create_directories(dir);
  const std::string wing = (dir / "wing.h5").string(), modes = (dir / "modes.h5").string(),
                    hist = (dir / "history.h5").string();
  const del::io::Provenance prov{"bench_post", "bench_post", ""};
  const std::size_t n_nodes = 300, n_dof = 5 * n_nodes, k = 8, steps = 1000000, every = 100;
  constexpr double pi = std::numbers::pi;
  {
    del::io::OutputFile w(wing, del::io::schema::wing, prov);
    w.commit();
  }
  const del::io::InputFile win(wing, del::io::schema::wing);
  {
    // Modes: unit vectors on the first k freedoms with unit mass (M = I): orthonormal.
    del::io::OutputFile out(modes, del::io::schema::modes, prov);
    out.add_input("wing", win);
    std::vector<double> shapes(k * n_dof, 0.0);
    for (std::size_t m = 0; m < k; ++m) shapes[m * n_dof + 5 * m + 2] = 1.0;
    out.root().write("shapes", shapes, {k, n_nodes, 5});
    std::vector<std::string> labels;
    std::vector<double> freq;
    for (std::size_t m = 0; m < k; ++m)
      labels.push_back(std::string(1, 'M').append(std::to_string(m + 1))), freq.push_back(5.0 * (m + 1));
    out.root().write_strings("labels", labels);
    out.root().write("frequency_hz", freq);
    const auto g = out.root().create_group("mass");
    std::vector<std::int64_t> ptr(n_dof + 1), col(n_dof);
    for (std::size_t i = 0; i <= n_dof; ++i) ptr[i] = static_cast<std::int64_t>(i);
    for (std::size_t i = 0; i < n_dof; ++i) col[i] = static_cast<std::int64_t>(i);
    g.write("row_ptr", ptr);
    g.write("col", col);
    g.write("val", std::vector<double>(n_dof, 1.0));
    out.commit();
  }
  del::Timer tw;
  {
    del::io::HistoryLayout layout{{"time", "tip_plunge", "tip_pitch"}, n_dof, 5, 1.0, 5.0};
    del::io::HistoryWriter h(hist, layout, prov, {{"wing", &win}}, 4096);
    std::vector<double> q(n_dof, 0.0), v(n_dof, 0.0);
    const double dt = 2e-5;
    for (std::size_t n = 0; n < steps; ++n) {
      const double t = n * dt, a = 1e-3 * std::exp(-0.1 * t);
      const double x = a * std::sin(2 * pi * 5.0 * t);
      h.add_series(std::vector<double>{t, x, 0.1 * x});
      if (n % every == 0) {
        for (std::size_t m = 0; m < k; ++m)
          v[5 * m + 2] = a * 2 * pi * 5.0 * (m + 1) * std::cos(2 * pi * 5.0 * (m + 1) * t) / (m + 1);
        h.add_state(t, q, v);
      }
    }
  }
  std::printf("history: %zu steps, %zu state samples of %zu freedoms, %.1f MB, written in %.2f s\n", steps,
              steps / every, n_dof, fs::file_size(hist) / 1e6, tw.seconds());
  const del::Log log("bench_post", true);
  const double m0 = peak_mb();
  del::Timer t1;
  (void)del::post::run_modal_ke({hist, modes, (dir / "mke.h5").string(), 8}, prov, log);
  std::printf("modal-ke: %.2f s, peak memory %.0f MB (before: %.0f MB)\n", t1.seconds(), peak_mb(), m0);
  del::Timer t2;
  del::post::ClassifyRunOptions co;
  co.history = hist;
  co.modal_ke = (dir / "mke.h5").string();
  co.output = (dir / "v.json").string();
  const auto v = del::post::run_classify(co, prov, log);
  std::printf("classify: %.2f s, peak memory %.0f MB, class %s\n", t2.seconds(), peak_mb(), v.cls.c_str());
  fs::remove_all(dir);
  return 0;
}
