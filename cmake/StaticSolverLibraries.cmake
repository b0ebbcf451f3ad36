# Debian's Ceres is a static archive that carries, as shared libraries, the
# back ends of its sparse and LAPACK solvers: SuiteSparse, CXSparse and
# ATLAS, which bring gfortran, quadmath, OpenMP and METIS: 16 of the 28
# libraries a tirefit process loaded. tirefit never calls them (its fits
# use DENSE_QR or DENSE_NORMAL_CHOLESKY, which are Eigen's), yet loading
# and relocating them was 2.3 ms of every process on the AMD VM, 100 page
# faults of 363 (docs/performance.md). Linked from their static archives
# instead, their code sits untouched in the executable and costs nothing.
#
# tirefit_link_solver_archives() rewrites, in this directory's imported
# targets only, each such shared library to its static archive beside it,
# and adds what the shared ones had linked themselves. When an archive is
# missing nothing changes. The installed package is unaffected: its users
# find Ceres themselves.

# The static archive beside a shared library path, or "" when there is none.
function(tirefit_archive_of library out)
  set(archive "")
  if(library MATCHES "^(.*)\\.so$")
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
    if(item MATCHES "^/.*\\.so$")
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
  foreach(target IN LISTS imported)
    if(NOT TARGET ${target})
      continue()
    endif()
    get_target_property(location ${target} IMPORTED_LOCATION)
    tirefit_archive_of("${location}" archive)
    if(archive STREQUAL "")
      string(APPEND why " ${target}")
    endif()
  endforeach()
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
  foreach(target IN LISTS imported)
    if(TARGET ${target})
      get_target_property(location ${target} IMPORTED_LOCATION)
      tirefit_archive_of("${location}" archive)
      set_target_properties(${target} PROPERTIES IMPORTED_LOCATION "${archive}")
    endif()
  endforeach()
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
