# volt_library(NAME SOURCES... DEPENDS targets...)
# One library per top-level folder, exported as volt::NAME. Headers are included as
# "NAME/Header.h" from the repository root.
function(volt_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(volt_${name} STATIC ${ARG_SOURCES})
  add_library(volt::${name} ALIAS volt_${name})
  target_include_directories(volt_${name} PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(volt_${name} PUBLIC ${ARG_DEPENDS})
endfunction()

# volt_plugin(NAME SOURCES... DEPENDS targets...)
# A library Volt loads on first use (util/Plugin.h), built beside the executables as libNAME.so.
function(volt_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS})
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin PREFIX "lib")
endfunction()
