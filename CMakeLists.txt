cmake_minimum_required(VERSION 3.16)
project(tirefit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TIREFIT_WERROR "Treat compiler warnings as errors" OFF)
option(TIREFIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TIREFIT_BUILD_TESTS "Build the test suite" ON)
option(TIREFIT_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ON)
option(TIREFIT_FUZZ "Build the libFuzzer targets (needs clang; see tools/fuzz.sh)" OFF)
option(TIREFIT_NATIVE "Tune for the build machine (-march=native)" OFF)
option(TIREFIT_STATIC_ARCHIVES
  "Link the executables' dependencies from their static archives where Debian ships them (faster start-up)" ON)

find_package(Ceres 2.1 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(gflags REQUIRED)
find_package(glog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
if(TIREFIT_STATIC_ARCHIVES)
  include(cmake/StaticArchives.cmake)
  tirefit_link_solver_archives()
  tirefit_link_logging_archives()
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Warnings apply to tirefit's own targets only.
add_library(tirefit_warnings INTERFACE)
target_compile_options(tirefit_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${TIREFIT_WERROR}>:-Werror>)
if(TIREFIT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TIREFIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TIREFIT_NATIVE)
  add_compile_options(-march=native)
endif()

add_subdirectory(lib)
add_subdirectory(apps)

if(TIREFIT_FUZZ)
  foreach(fuzzer csv_fuzzer spec_fuzzer number_fuzzer tir_fuzzer ttc_fuzzer mat_fuzzer)
    add_executable(${fuzzer} tests/fuzz/${fuzzer}.cc)
    target_link_libraries(${fuzzer} PRIVATE tirefit glog::glog)
    target_include_directories(${fuzzer} PRIVATE lib/src)
    target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
if(TIREFIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TIREFIT_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: benchmarks are not built")
  endif()
endif()

# Installed CMake package: find_package(tirefit) gives tirefit::tirefit;
# find_package(tirefit COMPONENTS plot) also tirefit::plot (needs PLplot).
set(TIREFIT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tirefit)
install(EXPORT tirefitTargets NAMESPACE tirefit:: DESTINATION ${TIREFIT_CMAKE_DIR})
install(EXPORT tirefitPlotTargets NAMESPACE tirefit:: DESTINATION ${TIREFIT_CMAKE_DIR})
configure_package_config_file(cmake/tirefitConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tirefitConfig.cmake INSTALL_DESTINATION ${TIREFIT_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tirefitConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tirefitConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/tirefitConfigVersion.cmake DESTINATION ${TIREFIT_CMAKE_DIR})
install(FILES datasets/beckman-ferrari-fx.csv datasets/mf61-rig-run.dat datasets/mf61-rig-run.json
  datasets/MagicFormula61_Paramerters.tir datasets/LICENSE-mfeval.txt datasets/README.md
  DESTINATION ${CMAKE_INSTALL_DATADIR}/tirefit/datasets)
