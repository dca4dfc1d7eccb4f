add_executable(volt_bench VoltBench.cpp)
target_link_libraries(volt_bench PRIVATE volt::csg volt::render benchmark::benchmark_main)

add_executable(volt_filter_accuracy FilterAccuracy.cpp)
target_include_directories(volt_filter_accuracy PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(volt_filter_accuracy PRIVATE volt::voxelize)

add_executable(volt_bench_mesh BenchMesh.cpp)
target_include_directories(volt_bench_mesh PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(volt_bench_mesh PRIVATE volt::voxelize)

add_executable(volt_df3 Df3Export.cpp)
target_link_libraries(volt_df3 PRIVATE volt::volume)

add_executable(volt_image_error ImageError.cpp)
target_link_libraries(volt_image_error PRIVATE volt::volume)

add_executable(volt_volume_diff VolumeDiff.cpp)
target_link_libraries(volt_volume_diff PRIVATE volt::volume)

add_executable(volt_camera_path CameraPath.cpp)
target_link_libraries(volt_camera_path PRIVATE volt::render)
