include(GoogleTest)

# volt_test(NAME SOURCES... DEPENDS targets...): one GoogleTest executable, its tests run by CTest.
function(volt_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE VOLT_BINARY="$<TARGET_FILE:volt>"
                                             VOLT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
endfunction()

volt_test(volume_tests SOURCES volume/VolumeFileTest.cpp volume/DeferredLeavesTest.cpp util/LazyArrayTest.cpp util/VideoFileTest.cpp util/PngWriterTest.cpp volume/VolumeInfoTest.cpp volume/ScanImportTest.cpp
  volume/DicomImportTest.cpp DEPENDS volt::volume ZLIB::ZLIB PkgConfig::OIIO PkgConfig::FFMPEG)
add_dependencies(volume_tests volt)  # the DICOM tests run volt import
volt_test(mesh_tests SOURCES mesh/WindingSignTest.cpp mesh/MeshoptTest.cpp mesh/ClosestPointTest.cpp
  DEPENDS volt::mesh PkgConfig::TINYGLTF meshoptimizer::meshoptimizer)
volt_test(voxelize_tests
  SOURCES voxelize/FilterTest.cpp voxelize/SphereSamplingTest.cpp voxelize/PrimitiveAccuracyTest.cpp
          voxelize/PrimitiveDistanceTest.cpp voxelize/MeshVoxelizeTest.cpp voxelize/MeshColorTest.cpp
          voxelize/ShellTest.cpp voxelize/HoleFillTest.cpp voxelize/MorphologyTest.cpp
  DEPENDS volt::voxelize PkgConfig::TINYGLTF PkgConfig::OIIO)
volt_test(csg_tests SOURCES csg/LanguageTest.cpp csg/ControlFlowTest.cpp csg/ProfilesAndBlendsTest.cpp csg/CsgVolumeTest.cpp csg/SampleModelsTest.cpp DEPENDS volt::csg)
volt_test(render_tests SOURCES render/BrickFieldTest.cpp render/ClipPlanesTest.cpp render/PixelSamplerTest.cpp render/ProjectionTest.cpp render/SilhouetteTest.cpp render/SceneFileTest.cpp render/RayTracingTest.cpp render/VolumeMixTest.cpp render/KeyframesTest.cpp render/AnimationTest.cpp render/CpuPathTest.cpp render/PacketWalkTest.cpp render/BricksTest.cpp DEPENDS volt::render volt::csg)
add_dependencies(render_tests volt)
# The renderer's tests again on the baseline path (util/CpuPath.h): the run above takes the widest
# path this CPU has, and the closed forms must hold on every path (the CpuPath tests compare the
# paths in between kernel by kernel).
gtest_discover_tests(render_tests TEST_SUFFIX .baseline PROPERTIES ENVIRONMENT VOLT_CPU=baseline
                     DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
volt_test(texture_tests SOURCES texture/TextureTest.cpp texture/BakeTest.cpp DEPENDS volt::texture volt::csg volt::render PkgConfig::OIIO)
volt_test(tools_tests SOURCES tools/CliTest.cpp tools/HostileInputTest.cpp tools/HostileInputRoundTwoTest.cpp tools/MpiTest.cpp tools/MpiBricksTest.cpp DEPENDS volt::mesh PkgConfig::OIIO)
add_dependencies(tools_tests volt)

# The paper's Figures 8 and 9, each one command from Debian's data to the image, the .csg parts,
# and the MRI head as DICOM series.
foreach(figure figure8 figure9 parts dicom)
  add_test(NAME samples.${figure} COMMAND ${PROJECT_SOURCE_DIR}/samples/${figure}/render.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(samples.${figure} PROPERTIES PASS_REGULAR_EXPRESSION "image .*/samples/${figure}.png")
endforeach()

volt_test(api_tests SOURCES api/ApiTest.cpp DEPENDS volt::api PkgConfig::OIIO)
add_dependencies(api_tests volt)

volt_test(navigator_tests SOURCES navigator/NavigatorTest.cpp DEPENDS volt::navigator volt::csg)

# The Python module with Debian's pytest (tests/python/), against the CLI.
if(TARGET volt_python)
  add_test(NAME python.pytest COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;VOLT_BINARY=$<TARGET_FILE:volt>")
endif()

# The navigator in Debian's chromium (tests/browser/): its npm packages installed once first.
add_test(NAME browser.install COMMAND ${PROJECT_SOURCE_DIR}/tests/browser/install.sh)
set_tests_properties(browser.install PROPERTIES FIXTURES_SETUP browser)
add_test(NAME browser.navigator
         COMMAND node ${PROJECT_SOURCE_DIR}/tests/browser/navigator.test.mjs $<TARGET_FILE:volt> ${CMAKE_BINARY_DIR})
set_tests_properties(browser.navigator PROPERTIES FIXTURES_REQUIRED browser TIMEOUT 300)
