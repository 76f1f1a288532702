# SPDX-License-Identifier: MIT
add_executable(rime_bench bench_neighbours.cpp bench_step.cpp)
target_link_libraries(rime_bench PRIVATE rime benchmark::benchmark benchmark::benchmark_main rime_warnings)
