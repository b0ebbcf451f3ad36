# A standalone program that draws a fit's figures with an installed
# tirefit's plot component:
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/tirefit-prefix
#   cmake --build build
#   ./build/plot_beckman /path/to/beckman-ferrari-fx.csv FIGURE_DIR
cmake_minimum_required(VERSION 3.16)
project(plot_beckman LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(tirefit 0.1 REQUIRED COMPONENTS plot)

add_executable(plot_beckman main.cc)
target_link_libraries(plot_beckman PRIVATE tirefit::plot)
