# The Python module `volt` (docs/python.md), over the API (api/): built by the normal build with
# Debian's pybind11 for Debian's /usr/bin/python3, at build/python/, and installed by
# `cmake --install` into that Python's dist-packages.
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for (Debian's)")
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(volt_python MODULE NO_EXTRAS Module.cpp)
set_target_properties(volt_python PROPERTIES OUTPUT_NAME volt LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(volt_python PRIVATE volt::api)
# The libraries Volt loads on first use are found beside the module.
add_custom_command(TARGET volt_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different $<TARGET_FILE:volt_gltf> $<TARGET_FILE:volt_oiio> $<TARGET_FILE:volt_dicom>
          $<TARGET_FILE:volt_video> ${CMAKE_BINARY_DIR}/python/)
execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib', 'deb_system'))"
                OUTPUT_VARIABLE VOLT_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
install(TARGETS volt_python LIBRARY DESTINATION ${VOLT_PYTHON_SITE})
install(FILES $<TARGET_FILE:volt_gltf> $<TARGET_FILE:volt_oiio> $<TARGET_FILE:volt_dicom> $<TARGET_FILE:volt_video> DESTINATION ${VOLT_PYTHON_SITE})
