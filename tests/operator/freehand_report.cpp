// Prints the freehand "ACG" calibration figures (mean and peak board-normal force over the
// contact samples) for seeds 1..N; with --trace SEED writes t,fz,x,y,z CSV to stdout.
// Scalar parameters can be overridden with trailing key=value arguments (for tuning).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "teleop/operator/freehand.h"
#include "teleop/operator/simulated_operator.h"

int main(int argc, char** argv) {
  using namespace teleop::op;
  auto values = teleop::ParamValues::defaults(block_info().params);
  int positional = argc;
  for (int i = 1; i < argc; ++i) {
    const char* eq = std::strchr(argv[i], '=');
    if (eq == nullptr) continue;
    if (positional == argc) positional = i;
    values.set_scalar(std::string(argv[i], static_cast<std::size_t>(eq - argv[i])),
                      std::atof(eq + 1));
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
  const int n = argc > 1 ? std::atoi(argv[1]) : 10;
  double sm = 0, sp = 0;
  for (int s = 1; s <= n; ++s) {
    const auto r = run_freehand(values, static_cast<std::uint64_t>(s));
    const auto d = draw_trial(parse_operator_params(values), static_cast<std::uint64_t>(s));
    std::printf(
        "seed %2d  mean %7.3f N  peak %7.3f N  contact %5zu samples  %.1f s  %s"
        "  (target %.2f N, delay %.0f ms, speed %.0f mm/s)\n",
        s, r.mean_contact, r.peak, r.contact_samples, r.force_normal.size() * r.dt,
        r.finished ? "done" : "UNFINISHED", d.target_force, d.delay * 1e3, d.speed * 1e3);
    sm += r.mean_contact;
    sp += r.peak;
  }
  std::printf("average  mean %.3f N  peak %.3f N\n", sm / n, sp / n);
  return 0;
}
