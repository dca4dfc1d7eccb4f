# A subcommand is a file under commands/ and a row in Commands.cpp (tools/Command.h).
file(GLOB VOLT_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(volt main.cpp Commands.cpp CommandSupport.cpp Documents.cpp ${VOLT_COMMANDS})
target_link_libraries(volt PRIVATE volt::api CLI11::CLI11)
add_dependencies(volt volt_serve)
