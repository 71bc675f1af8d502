# Per-tick cost of the Simbody remote scene, split into Simbody step, IK and F/T read.
if(TELEOP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_sim bench_sim.cpp)
  target_link_libraries(bench_sim PRIVATE teleop_remote_simbody_arm benchmark::benchmark)
endif()
