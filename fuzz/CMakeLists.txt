# One fuzz target a reader (fuzz/README.md). With VOLT_FUZZ (clang, `make fuzz`) each links
# libFuzzer; otherwise each links Replay.cpp's main() and CTest replays its seed and regression
# corpora (fuzz/corpus/NAME, fuzz/regressions/NAME) as the test fuzz.NAME.
add_library(volt_fuzz_support STATIC FuzzTarget.cpp)
target_link_libraries(volt_fuzz_support PUBLIC volt::volume)
add_library(volt_fuzz_fixtures STATIC Fixtures.cpp)
target_link_libraries(volt_fuzz_fixtures PUBLIC volt_fuzz_support volt::csg)

# volt_fuzz_target(NAME DEPENDS targets...): fuzz/NAME.cpp.
function(volt_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  if(VOLT_FUZZ)
    add_executable(fuzz_${name} ${name}.cpp)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${name} ${name}.cpp Replay.cpp)
    add_test(NAME fuzz.${name}
             COMMAND fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  target_link_libraries(fuzz_${name} PRIVATE volt_fuzz_support ${ARG_DEPENDS})
  add_dependencies(fuzz_${name} volt_oiio)
endfunction()

volt_fuzz_target(vdb DEPENDS volt::volume)
volt_fuzz_target(csg DEPENDS volt::csg volt_fuzz_fixtures)
volt_fuzz_target(texture DEPENDS volt::texture volt::csg volt_fuzz_fixtures)
volt_fuzz_target(scene DEPENDS volt::render volt::csg volt_fuzz_fixtures)
volt_fuzz_target(obj DEPENDS volt::voxelize)
volt_fuzz_target(ply DEPENDS volt::voxelize)
volt_fuzz_target(stl DEPENDS volt::voxelize)
volt_fuzz_target(off DEPENDS volt::voxelize)
volt_fuzz_target(gltf DEPENDS volt::voxelize)
volt_fuzz_target(nifti DEPENDS volt::volume)
volt_fuzz_target(inr DEPENDS volt::volume)
volt_fuzz_target(slc DEPENDS volt::volume)
volt_fuzz_target(tiff DEPENDS volt::volume)
volt_fuzz_target(raw DEPENDS volt::volume)
volt_fuzz_target(transfer DEPENDS volt::render)
volt_fuzz_target(image DEPENDS volt::volume)
