add_executable(tirefit_cli
  batch_command.cc
  batch_progress.cc
  batch_summary.cc
  command_line.cc
  compare_command.cc
  console.cc
  conditioning.cc
  dataset_cache.cc
  eval_command.cc
  fit_command.cc
  fit_outputs.cc
  flags.cc
  grid_command.cc
  info_command.cc
  main.cc
  pipeline.cc
  settings.cc
  synth_command.cc
  text_table.cc
  weighting.cc
)
set_target_properties(tirefit_cli PROPERTIES OUTPUT_NAME tirefit)
# The bundled data: beside an installed binary (found from where it runs,
# so that a prefix given at install time works), else in the source tree.
file(RELATIVE_PATH TIREFIT_DATASET_FROM_BINARY "${CMAKE_INSTALL_FULL_BINDIR}"
  "${CMAKE_INSTALL_FULL_DATADIR}/tirefit/datasets/beckman-ferrari-fx.csv")
target_compile_definitions(tirefit_cli PRIVATE
  TIREFIT_SOURCE_DATASET="${PROJECT_SOURCE_DIR}/datasets/beckman-ferrari-fx.csv"
  TIREFIT_DATASET_FROM_BINARY="${TIREFIT_DATASET_FROM_BINARY}")
target_link_libraries(tirefit_cli PRIVATE tirefit tirefit_plot gflags glog::glog nlohmann_json::nlohmann_json
  tirefit_warnings)
# The CLI allocates with jemalloc (Debian: libjemalloc-dev), configured for
# transparent huge pages (malloc_conf.cc): fresh memory is most of what a
# large fit costs beyond its arithmetic. Not under the sanitizers, which
# bring their own allocator.
if(NOT TIREFIT_SANITIZE)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(JEMALLOC REQUIRED IMPORTED_TARGET jemalloc)
  target_sources(tirefit_cli PRIVATE malloc_conf.cc)
  # With TIREFIT_STATIC_ARCHIVES (cmake/StaticArchives.cmake) jemalloc and
  # the C++ runtime are linked from their archives too: libstdc++ alone
  # was 0.8 ms of the loader's time. jemalloc's malloc, defined in the
  # executable, still serves the libraries it loads (PLplot, matio).
  find_library(TIREFIT_JEMALLOC_ARCHIVE libjemalloc_pic.a)
  if(TIREFIT_STATIC_ARCHIVES AND TIREFIT_JEMALLOC_ARCHIVE)
    target_link_libraries(tirefit_cli PRIVATE ${TIREFIT_JEMALLOC_ARCHIVE} Threads::Threads ${CMAKE_DL_LIBS})
    target_link_options(tirefit_cli PRIVATE -static-libstdc++ -static-libgcc)
  else()
    target_link_libraries(tirefit_cli PRIVATE PkgConfig::JEMALLOC)
  endif()
endif()
install(TARGETS tirefit_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
