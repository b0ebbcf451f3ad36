find_package(GTest REQUIRED)
include(GoogleTest)

# tirefit_add_test(NAME): builds tests/NAME.cc against the library and
# registers its GoogleTest cases with CTest.
function(tirefit_add_test name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE tirefit GTest::gtest GTest::gtest_main glog::glog
    nlohmann_json::nlohmann_json
    tirefit_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
  target_compile_definitions(${name} PRIVATE
    TIREFIT_DATASETS_DIR="${PROJECT_SOURCE_DIR}/datasets"
    TIREFIT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    TIREFIT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    TIREFIT_CLI="$<TARGET_FILE:tirefit_cli>")
  # PLplot's drivers leave fontconfig's and ltdl's caches allocated at exit,
  # which LeakSanitizer would report (tests/lsan.supp).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endfunction()

# Library: data in -> model -> objective -> search / fit -> report out.
tirefit_add_test(csv_test)
tirefit_add_test(file_io_test)
tirefit_add_test(shared_library_test)
tirefit_add_test(parallel_test)
tirefit_add_test(range_test)
tirefit_add_test(parameter_spec_test)
tirefit_add_test(tire_data_test)
tirefit_add_test(data_file_test)
tirefit_add_test(mat_file_test)
target_link_libraries(mat_file_test PRIVATE PkgConfig::MATIO)
tirefit_add_test(row_filter_test)
tirefit_add_test(row_groups_test)
tirefit_add_test(row_decimation_test)
tirefit_add_test(parameter_selection_test)
tirefit_add_test(magic_trick_test)
tirefit_add_test(magic_trick_kernel_test)
tirefit_add_test(pacejka89_fx_test)
tirefit_add_test(pacejka89_test)
tirefit_add_test(pacejka94_test)
tirefit_add_test(tir_file_test)
tirefit_add_test(magic_formula_test)
tirefit_add_test(objective_test)
tirefit_add_test(formula_block_cost_test)
tirefit_add_test(grid_search_test)
tirefit_add_test(fit_test)
tirefit_add_test(robust_fit_test)
tirefit_add_test(seeding_test)
tirefit_add_test(compressed_block_cost_test)
tirefit_add_test(full_curvature_test)
tirefit_add_test(gram_test)
tirefit_add_test(beckman_regression_test)
tirefit_add_test(synth_test)
tirefit_add_test(rig_run_test)
tirefit_add_test(cli_rig_run_test)
add_dependencies(cli_rig_run_test tirefit_cli)
tirefit_add_test(residual_stats_test)
tirefit_add_test(reporter_test)
tirefit_add_test(plot_data_test)
tirefit_add_test(plots_test)
target_link_libraries(plots_test PRIVATE tirefit_plot)

# The real binary.
tirefit_add_test(cli_test)
add_dependencies(cli_test tirefit_cli)
tirefit_add_test(cli_conditioning_test)
add_dependencies(cli_conditioning_test tirefit_cli)
tirefit_add_test(cli_mat_test)
add_dependencies(cli_mat_test tirefit_cli)
target_link_libraries(cli_mat_test PRIVATE PkgConfig::MATIO)
tirefit_add_test(cli_batch_test)
add_dependencies(cli_batch_test tirefit_cli)
tirefit_add_test(dataset_cache_test)
target_sources(dataset_cache_test PRIVATE ${PROJECT_SOURCE_DIR}/apps/dataset_cache.cc)
target_include_directories(dataset_cache_test PRIVATE ${PROJECT_SOURCE_DIR}/apps)
# The sharding recipes of docs/batch.md (GNU parallel, a Slurm array) as
# written: their merged summaries must equal one process's.
add_test(NAME batch_recipes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batch_recipes_test.sh
  $<TARGET_FILE:tirefit_cli> ${PROJECT_SOURCE_DIR})

# The shell sessions shown in README.md and docs/, run with the real binary and
# compared with the text (tests/doccheck.py; docs/README.md, "Checked
# examples"). Release stage only: it checks text, which the sanitizer build
# prints alike, and the sanitizer stage already runs the CLI tests.
if(NOT TIREFIT_SANITIZE)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_test(NAME doc_examples COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/doccheck.py
    --tirefit=$<TARGET_FILE:tirefit_cli> --root=${PROJECT_SOURCE_DIR})
  set_tests_properties(doc_examples PROPERTIES TIMEOUT 300)
  # The check itself, on a page made to fail (tests/data/doccheck/stale.md):
  # its escapes match, a stale output and a command without a prompt are
  # reported with the page's line and a diff, a skipped session is not run.
  add_test(NAME doc_examples_report_stale_output COMMAND ${Python3_EXECUTABLE}
    ${CMAKE_CURRENT_SOURCE_DIR}/doccheck.py --tirefit=$<TARGET_FILE:tirefit_cli>
    --root=${PROJECT_SOURCE_DIR} tests/data/doccheck/stale.md)
  set_tests_properties(doc_examples_report_stale_output PROPERTIES PASS_REGULAR_EXPRESSION
    "^tests/data/doccheck/stale.md:34: a tirefit command without a `\\$ ` prompt[^\n]*\n\ntests/data/doccheck/stale.md:20: \\$ tirefit --version\n--- tests/data/doccheck/stale.md:21 \\(expected\\)\n\\+\\+\\+ actual output\n@@ -1 \\+1 @@\n-tirefit 0.0.9\n\\+tirefit ${PROJECT_VERSION}\n\ndoccheck: 3 commands checked, 2 problems \\(above\\)\n$")
endif()
