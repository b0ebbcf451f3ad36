add_library(tirefit
  src/compressed_block_cost.cc
  src/csv.cc
  src/dataset.cc
  src/file_io.cc
  src/fit.cc
  src/fit_data.cc
  src/grid_search.cc
  src/magic_trick.cc
  src/magic_trick_kernel.cc
  src/magic_trick_simd.cc
  src/model_info.cc
  src/model_registry.cc
  src/model_variables.cc
  src/numbers.cc
  src/pacejka89_fx.cc
  src/parameter_spec.cc
  src/range.cc
  src/reporter.cc
  src/residual_stats.cc
  src/split.cc
  src/synth.cc
  src/version.cc
)
add_library(tirefit::tirefit ALIAS tirefit)
# fast_float (Debian: libfast-float-dev) is header-only and used privately.
find_path(FAST_FLOAT_INCLUDE_DIR fast_float/fast_float.h)
if(NOT FAST_FLOAT_INCLUDE_DIR)
  message(FATAL_ERROR "fast_float not found: install libfast-float-dev (tools/setup.sh)")
endif()
target_include_directories(tirefit PRIVATE ${FAST_FLOAT_INCLUDE_DIR})
target_include_directories(tirefit PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(tirefit PUBLIC cxx_std_17)
target_compile_definitions(tirefit PRIVATE TIREFIT_VERSION="${PROJECT_VERSION}")
target_link_libraries(tirefit
  PUBLIC Ceres::ceres Eigen3::Eigen Threads::Threads
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:tirefit_warnings>)
set_target_properties(tirefit PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The SIMD loops call glibc's libmvec exp/log (see src/magic_trick_simd.cc).
set_source_files_properties(src/magic_trick_simd.cc PROPERTIES
  COMPILE_OPTIONS "-fopenmp-simd;-fno-math-errno;$<$<CXX_COMPILER_ID:Clang>:-Wno-pass-failed>")
target_link_libraries(tirefit PRIVATE mvec)

install(TARGETS tirefit EXPORT tirefitTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/tirefit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
