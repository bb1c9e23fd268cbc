# A program built against the installed dsconflict package that loads and runs
# the scaffolded plugin (used by run_sdk_test.sh).
cmake_minimum_required(VERSION 3.25)
project(dsc_sdk_check LANGUAGES CXX)
find_package(dsconflict REQUIRED)
add_executable(check_plugin check_plugin.cpp)
target_link_libraries(check_plugin PRIVATE dsconflict::core)
