add_executable(volt main.cpp Commands.cpp)
target_link_libraries(volt PRIVATE volt::csg volt::texture volt::voxelize volt::render CLI11::CLI11)
