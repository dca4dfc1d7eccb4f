# The navigator (volt serve): a scene kept in memory, rendered progressively, served to a page.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json CONFIG REQUIRED)
# The page is compiled in: the binary needs no files beside it and no internet.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/page.html VOLT_PAGE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page.html)
configure_file(Page.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/Page.cpp @ONLY)
volt_library(navigator
  SOURCES ViewSession.cpp ViewRenderer.cpp NavigatorServer.cpp ${CMAKE_CURRENT_BINARY_DIR}/Page.cpp
  DEPENDS volt::render PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
# `volt serve` behind a plugin (navigator/ServePlugin.h): the other commands start without
# cpp-httplib and the OpenSSL it links.
volt_plugin(volt_serve SOURCES ServePlugin.cpp DEPENDS volt::navigator)
