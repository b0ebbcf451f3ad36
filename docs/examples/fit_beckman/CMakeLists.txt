# A standalone program that uses an installed tirefit:
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/tirefit-prefix
#   cmake --build build
#   ./build/fit_beckman /path/to/beckman-ferrari-fx.csv
cmake_minimum_required(VERSION 3.16)
project(fit_beckman LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(tirefit 0.1 REQUIRED)

add_executable(fit_beckman main.cc)
target_link_libraries(fit_beckman PRIVATE tirefit::tirefit)
