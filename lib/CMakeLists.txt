add_library(tirefit
  src/data/rig_run.cc
  src/data/row_decimation.cc
  src/data/row_filter.cc
  src/data/row_groups.cc
  src/data/row_weights.cc
  src/data/synth.cc
  src/data/tire_data.cc
  src/io/axes.cc
  src/io/csv.cc
  src/io/csv_scanner.cc
  src/io/data_file.cc
  src/io/dataset.cc
  src/io/file_io.cc
  src/io/file_text.cc
  src/io/mat5_structure.cc
  src/io/mat_file.cc
  src/io/matio_library.cc
  src/io/tir_file.cc
  src/io/tir_units.cc
  src/io/ttc_file.cc
  src/io/ttc_writer.cc
  src/io/units.cc
  src/models/magic_formula.cc
  src/models/magic_formula_file.cc
  src/models/magic_formula_kernel.cc
  src/models/magic_formula_seeding.cc
  src/models/magic_formula_simd.cc
  src/models/magic_trick.cc
  src/models/magic_trick_kernel.cc
  src/models/magic_trick_simd.cc
  src/models/model.cc
  src/models/model_info.cc
  src/models/model_registry.cc
  src/models/model_variables.cc
  src/models/pacejka89.cc
  src/models/pacejka89_fx.cc
  src/models/pacejka94.cc
  src/models/pacejka_parameters.cc
  src/models/pacejka_seeding.cc
  src/report/plot_data.cc
  src/report/reporter.cc
  src/report/residual_table.cc
  src/report/residual_stats.cc
  src/solve/compressed_block_cost.cc
  src/solve/curve_features.cc
  src/solve/fit.cc
  src/solve/fit_plan.cc
  src/solve/gram.cc
  src/solve/grid_search.cc
  src/solve/objective.cc
  src/solve/parameter_spec.cc
  src/solve/range.cc
  src/solve/robust_loss.cc
  src/solve/seeding.cc
  src/util/json_text.cc
  src/util/numbers.cc
  src/util/split.cc
  src/util/thread_pool.cc
  src/version.cc
)
add_library(tirefit::tirefit ALIAS tirefit)
# fast_float (Debian: libfast-float-dev) is header-only and used privately.
find_path(FAST_FLOAT_INCLUDE_DIR fast_float/fast_float.h)
if(NOT FAST_FLOAT_INCLUDE_DIR)
  message(FATAL_ERROR "fast_float not found: install libfast-float-dev (tools/setup.sh)")
endif()
target_include_directories(tirefit PRIVATE ${FAST_FLOAT_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(tirefit PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(tirefit PUBLIC cxx_std_17)
target_compile_definitions(tirefit PRIVATE TIREFIT_VERSION="${PROJECT_VERSION}")
target_link_libraries(tirefit
  PUBLIC Ceres::ceres Eigen3::Eigen Threads::Threads
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:tirefit_warnings>)
set_target_properties(tirefit PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The SIMD loops call glibc's libmvec exp/log/atan/sin/cos (see src/models/*_simd.cc).
set_source_files_properties(src/models/magic_trick_simd.cc PROPERTIES
  COMPILE_OPTIONS "-fopenmp-simd;-fno-math-errno;$<$<CXX_COMPILER_ID:Clang>:-Wno-pass-failed>")
# The Magic Formula's loops also need sin and cos kept apart (no sincos) and
# selects on every lane (no trapping comparisons); see the file's comment.
set_source_files_properties(src/solve/gram.cc PROPERTIES
  COMPILE_OPTIONS "-fopenmp-simd;$<$<CXX_COMPILER_ID:Clang>:-Wno-pass-failed>")
set_source_files_properties(src/models/magic_formula_simd.cc PROPERTIES
  COMPILE_OPTIONS "-fopenmp-simd;-fno-math-errno;-fno-trapping-math;-fno-builtin-sin;-fno-builtin-cos;$<$<CXX_COMPILER_ID:Clang>:-Wno-pass-failed>")
target_link_libraries(tirefit PRIVATE mvec)
# tirefit_soname(VAR NAME DIRS): VAR = the soname (libNAME.so.N) of the
# shared library NAME found in DIRS, for a dlopen of the library the
# package names at build time.
function(tirefit_soname var name dirs)
  find_library(_library NAMES ${name} HINTS ${dirs} NO_CACHE REQUIRED)
  file(REAL_PATH "${_library}" _file)
  get_filename_component(_file "${_file}" NAME)
  string(REGEX MATCH "^lib${name}\\.so\\.[0-9]+" _soname "${_file}")
  if(NOT _soname)
    message(FATAL_ERROR "${name}: cannot tell the soname of ${_library} (${_file})")
  endif()
  set(${var} "${_soname}" PARENT_SCOPE)
endfunction()

# MATLAB .mat run files are read with matio (Debian: libmatio-dev), loaded
# with dlopen when the first one is read (src/io/matio_library.h: it brings
# 31 shared libraries with HDF5, too many to load in every process), so only
# its header is used at build time; global for the tests, which write their
# .mat files with it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET GLOBAL matio)
tirefit_soname(TIREFIT_MATIO_SONAME matio "${MATIO_LIBRARY_DIRS}")
target_include_directories(tirefit PRIVATE ${MATIO_INCLUDE_DIRS})
set_source_files_properties(src/io/matio_library.cc PROPERTIES
  COMPILE_DEFINITIONS "TIREFIT_MATIO_SONAME=\"${TIREFIT_MATIO_SONAME}\"")
# zlib checks a MAT 7 file's compressed variables before matio reads them.
find_package(ZLIB REQUIRED)
target_link_libraries(tirefit PRIVATE ZLIB::ZLIB ${CMAKE_DL_LIBS})

# tirefit::plot: the figures of a fit, drawn with PLplot (Debian:
# libplplot-dev, plplot-driver-cairo); kept apart so that the core library
# does not depend on it. PLplot itself is loaded with dlopen when the first
# figure is drawn (src/report/plplot_library.h: it brings 14 shared
# libraries), so only its header is used at build time.
pkg_check_modules(PLPLOT REQUIRED plplot)
tirefit_soname(TIREFIT_PLPLOT_SONAME plplot "${PLPLOT_LIBRARY_DIRS}")
add_library(tirefit_plot src/report/plots.cc src/report/plplot_library.cc)
add_library(tirefit::plot ALIAS tirefit_plot)
set_target_properties(tirefit_plot PROPERTIES EXPORT_NAME plot POSITION_INDEPENDENT_CODE ON)
target_include_directories(tirefit_plot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${PLPLOT_INCLUDE_DIRS})
set_source_files_properties(src/report/plplot_library.cc PROPERTIES
  COMPILE_DEFINITIONS "TIREFIT_PLPLOT_SONAME=\"${TIREFIT_PLPLOT_SONAME}\"")
target_link_libraries(tirefit_plot PUBLIC tirefit PRIVATE ${CMAKE_DL_LIBS}
  $<BUILD_INTERFACE:tirefit_warnings>)

install(TARGETS tirefit EXPORT tirefitTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS tirefit_plot EXPORT tirefitPlotTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/tirefit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
