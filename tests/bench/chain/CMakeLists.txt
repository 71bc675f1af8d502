# Benchmarks (Google Benchmark): figures go to docs/benchmarks.md. Not timed tests: ctest only
# checks that each benchmark still runs (bench.smoke.*), never how fast.
if(NOT TELEOP_BUILD_BENCHMARKS)
  return()
endif()
find_package(benchmark REQUIRED)
add_executable(bench_chain bench_chain.cpp ${PROJECT_SOURCE_DIR}/tests/engine/builtin_registry.cpp)
target_link_libraries(bench_chain PRIVATE
  teleop_engine teleop_replay teleop_ideal_point teleop_admittance
  teleop_feedback_measured_cosh teleop_feedback_virtual_spring_damper teleop_feedback_none
  benchmark::benchmark)
target_compile_definitions(bench_chain PRIVATE TELEOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME bench.smoke.chain COMMAND bench_chain --benchmark_min_time=0.01)
target_include_directories(bench_chain PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine)
