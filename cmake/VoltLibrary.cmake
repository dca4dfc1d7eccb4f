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
