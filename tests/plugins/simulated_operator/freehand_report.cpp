// Prints the freehand "ACG" figures (mean and peak board-normal force over the contact samples)
// of operators 1..N of the population, with the population's median and 10th/90th percentiles;
// with --trace SEED writes t,fz,x,y,z CSV to stdout. Parameters can be overridden with trailing
// key=value arguments (a scalar, or three comma-separated numbers for population.* ranges).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "quantile.h"
#include "teleop/operator/freehand.h"
#include "teleop/operator/simulated_operator.h"

using teleop::test::quantile;

int main(int argc, char** argv) {
  using namespace teleop::op;
  auto values = teleop::ParamValues::defaults(block_info().params);
  int positional = argc;
  for (int i = 1; i < argc; ++i) {
    const char* eq = std::strchr(argv[i], '=');
    if (eq == nullptr) continue;
    if (positional == argc) positional = i;
    const std::string key(argv[i], static_cast<std::size_t>(eq - argv[i]));
    double x[3];
    if (std::sscanf(eq + 1, "%lf,%lf,%lf", &x[0], &x[1], &x[2]) == 3) {
      values.set_vec3(key, teleop::Vec3(x[0], x[1], x[2]));
    } else {
      values.set_scalar(key, std::atof(eq + 1));
    }
  }
  argc = positional;
  if (argc == 3 && std::strcmp(argv[1], "--trace") == 0) {
    const auto r = run_freehand(values, std::strtoull(argv[2], nullptr, 10));
    std::printf("t,fz,x,y,z\n");
    for (std::size_t i = 0; i < r.force_normal.size(); ++i) {
      std::printf("%.3f,%.4f,%.5f,%.5f,%.5f\n", i * r.dt, r.force_normal[i], r.pen[i].x(),
                  r.pen[i].y(), r.pen[i].z());
    }
    return 0;
  }
  const int n = argc > 1 ? std::atoi(argv[1]) : 20;
  std::vector<double> means, peaks;
  for (int s = 1; s <= n; ++s) {
    const auto r = run_freehand(values, static_cast<std::uint64_t>(s));
    const auto d = draw_trial(parse_operator_params(values), static_cast<std::uint64_t>(s));
    std::printf(
        "operator %2d  mean %7.3f N  peak %7.3f N  contact %5zu samples  %.1f s  %s"
        "  (target %.2f N, gain %.2f, K %.0f N/m, delay %.0f ms, speed %.0f mm/s)\n",
        s, r.mean_contact, r.peak, r.contact_samples, r.force_normal.size() * r.dt,
        r.finished ? "done" : "UNFINISHED", d.target_force, d.gain, d.hand_stiffness, d.delay * 1e3,
        d.speed * 1e3);
    means.push_back(r.mean_contact);
    peaks.push_back(r.peak);
  }
  std::printf("median  mean %.3f N  peak %.3f N\n", quantile(means, 0.5), quantile(peaks, 0.5));
  std::printf("p10-p90 mean %.3f .. %.3f N (width %.3f N)  peak %.3f .. %.3f N\n",
              quantile(means, 0.1), quantile(means, 0.9),
              quantile(means, 0.9) - quantile(means, 0.1), quantile(peaks, 0.1),
              quantile(peaks, 0.9));
  return 0;
}
