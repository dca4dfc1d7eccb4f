add_executable(volt_bench VoltBench.cpp)
target_link_libraries(volt_bench PRIVATE volt::csg volt::render benchmark::benchmark_main)
