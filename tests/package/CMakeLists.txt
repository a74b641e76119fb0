# A project outside rad that uses it as an installed CMake package (tests/cli/cmake_package.sh
# installs rad into a scratch prefix and builds this against it).
cmake_minimum_required(VERSION 3.25)
project(rad_package_user LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(rad 0.1 REQUIRED)

add_executable(dress dress.cc)
target_link_libraries(dress PRIVATE rad::controller rad::sim)
target_compile_definitions(dress PRIVATE MODELS_DIR="${rad_MODELS_DIR}")
