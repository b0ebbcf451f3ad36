# Dependencies linked from the static archives Debian ships beside their
# shared libraries. Most of a small tirefit process's time is the dynamic
# loader's: every shared library is opened, mapped and relocated, and on
# the AMD VM each of their page faults is dear. The executables built here
# link from archives instead (the installed package is unaffected: its
# users find the dependencies themselves):
#
# - tirefit_link_solver_archives(): the back ends of Ceres' sparse and
#   LAPACK solvers (SuiteSparse, CXSparse and ATLAS, which bring gfortran,
#   quadmath, OpenMP and METIS), 14 libraries that tirefit never calls (its
#   fits use DENSE_QR or DENSE_NORMAL_CHOLESKY, which are Eigen's). Loading
#   them was 2.3 ms of every process, 100 page faults of 363.
# - tirefit_link_logging_archives(): glog, gflags and zlib, whose code runs.
#   With the C++ runtime and jemalloc (apps/CMakeLists.txt), a tirefit
#   process loads 7 libraries instead of 15: tirefit --version 4.4 ms
#   instead of 5.7 (docs/performance.md).
#
# Each rewrites this directory's imported targets, every one of a group to
# its archive or none (when an archive is missing nothing changes).

# The static archive beside a shared library path (libx.so or libx.so.1.2),
# or "" when there is none.
function(tirefit_archive_of library out)
  set(archive "")
  if(library MATCHES "^(.*)\\.so(\\.[0-9.]+)?$")
    set(stem "${CMAKE_MATCH_1}")
    if(EXISTS "${stem}.a")
      set(archive "${stem}.a")
    endif()
  endif()
  set(${out} "${archive}" PARENT_SCOPE)
endfunction()

# The library list `libraries` with each shared library path that has an
# archive replaced by it; `ok` false when one has none.
function(tirefit_archives_in libraries out ok)
  set(result "")
  set(all TRUE)
  foreach(item IN LISTS libraries)
    if(item MATCHES "^/.*\\.so(\\.[0-9.]+)?$")
      tirefit_archive_of("${item}" archive)
      if(archive STREQUAL "")
        set(all FALSE)
      else()
        set(item "${archive}")
      endif()
    endif()
    list(APPEND result "${item}")
  endforeach()
  set(${out} "${result}" PARENT_SCOPE)
  set(${ok} ${all} PARENT_SCOPE)
endfunction()

# The locations an imported target has, one per configuration.
function(tirefit_locations_of target out)
  set(properties IMPORTED_LOCATION)
  get_target_property(configurations ${target} IMPORTED_CONFIGURATIONS)
  if(configurations)
    foreach(configuration IN LISTS configurations)
      list(APPEND properties IMPORTED_LOCATION_${configuration})
    endforeach()
  endif()
  set(${out} "${properties}" PARENT_SCOPE)
endfunction()

# For each location of `targets` (those that exist): with `use` true,
# points it at the archive beside it; else appends it to the variable
# named by `missing_var` where it has no archive.
function(tirefit_archive_locations targets use missing_var)
  set(missing "${${missing_var}}")
  foreach(target IN LISTS targets)
    if(NOT TARGET ${target})
      continue()
    endif()
    tirefit_locations_of(${target} properties)
    foreach(property IN LISTS properties)
      get_target_property(location ${target} ${property})
      if(location)
        tirefit_archive_of("${location}" archive)
        if(use)
          set_target_properties(${target} PROPERTIES ${property} "${archive}")
        elseif(archive STREQUAL "")
          string(APPEND missing " ${location}")
        endif()
      endif()
    endforeach()
  endforeach()
  set(${missing_var} "${missing}" PARENT_SCOPE)
endfunction()

function(tirefit_link_solver_archives)
  set(imported SuiteSparse::CHOLMOD SuiteSparse::SPQR SuiteSparse::AMD SuiteSparse::CAMD
    SuiteSparse::CCOLAMD SuiteSparse::COLAMD SuiteSparse::Config CXSparse::CXSparse)
  set(lists BLAS::BLAS LAPACK::LAPACK Ceres::ceres)
  set(why "")
  # What the shared libraries had linked themselves: the Fortran runtime
  # (LAPACK), OpenMP and METIS (CHOLMOD).
  set(runtime "")
  foreach(name libgfortran.a libquadmath.a libgomp.a)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${name}
      OUTPUT_VARIABLE path OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT IS_ABSOLUTE "${path}" OR NOT EXISTS "${path}")
      string(APPEND why " ${name}")
    endif()
    list(APPEND runtime "${path}")
  endforeach()
  find_library(TIREFIT_METIS_LIBRARY metis)
  if(NOT TIREFIT_METIS_LIBRARY)
    string(APPEND why " libmetis.so (libmetis-dev)")
  endif()
  tirefit_archive_locations("${imported}" FALSE why)
  foreach(target IN LISTS lists)
    get_target_property(libraries ${target} INTERFACE_LINK_LIBRARIES)
    tirefit_archives_in("${libraries}" archives ok)
    if(NOT ok)
      string(APPEND why " ${target}'s libraries")
    endif()
  endforeach()
  if(NOT why STREQUAL "")
    message(STATUS "Ceres' solver libraries stay shared (no archive of:${why})")
    return()
  endif()
  tirefit_archive_locations("${imported}" TRUE why)
  foreach(target IN LISTS lists)
    get_target_property(libraries ${target} INTERFACE_LINK_LIBRARIES)
    tirefit_archives_in("${libraries}" archives ok)
    if(target STREQUAL "Ceres::ceres")
      list(APPEND archives "${TIREFIT_METIS_LIBRARY}" ${runtime} Threads::Threads)
    endif()
    set_target_properties(${target} PROPERTIES INTERFACE_LINK_LIBRARIES "${archives}")
  endforeach()
  message(STATUS "Ceres' solver libraries linked from their static archives")
endfunction()

function(tirefit_link_logging_archives)
  set(why "")
  foreach(target glog::glog gflags unwind::unwind)
    if(NOT TARGET ${target})
      string(APPEND why " ${target}")
    endif()
  endforeach()
  tirefit_archive_locations("glog::glog;gflags" FALSE why)
  if(NOT why STREQUAL "")
    message(STATUS "glog and gflags stay shared (no archive of:${why})")
    return()
  endif()
  tirefit_archive_locations("glog::glog;gflags" TRUE why)
  # What the shared glog had linked itself: libunwind for its stack traces.
  set_property(TARGET glog::glog APPEND PROPERTY INTERFACE_LINK_LIBRARIES unwind::unwind)
  # zlib's archive for lib/'s find_package(ZLIB) (CMake 3.24 and later).
  find_library(TIREFIT_ZLIB_ARCHIVE libz.a)
  if(TIREFIT_ZLIB_ARCHIVE)
    set(ZLIB_USE_STATIC_LIBS ON PARENT_SCOPE)
  endif()
  message(STATUS "glog, gflags and zlib linked from their static archives")
endfunction()
