# fracas tests, by area. Each tests/<area>/tests.cmake registers its area's
# tests (named <area>/...) beside the .prm files, checkers and expected
# values they use; tests/tools/ holds the checkers every area calls
# (check.py and its perturbations, the energy budget's check), tests/scenes/
# the scenes several areas run, tests/data/ the independent reference data.
# Kinds of test, one function each (below): a plain test (fracas_test), a run
# whose output later tests read (fracas_run), a check of such runs
# (fracas_check), and a check that must fail for a named reason
# (fracas_must_fail). Every test runs in this directory's build folder.

# Debian's python3 (the checkers need only its standard library).
find_program(Python3_EXECUTABLE python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT Python3_EXECUTABLE)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
endif()

set(TOOLS ${CMAKE_CURRENT_SOURCE_DIR}/tools)
set(SCENES ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
set(CHECK ${Python3_EXECUTABLE} ${TOOLS}/check.py)
set(PERTURB ${Python3_EXECUTABLE} ${TOOLS}/perturb_output.py)
set(BUDGET ${Python3_EXECUTABLE} ${TOOLS}/energy_budget_check.py)
set(FRACAS $<TARGET_FILE:fracas>)
# A small box with a fault (1444 cells), TPV3 for CI, a block of fragments
# (every interface breakable).
set(SMALL ${SCENES}/small.prm)
set(TPV3_PRM ${SCENES}/tpv3-2d-ci.prm)
set(FRAGMENTS ${SCENES}/fragments.prm)
set(MPI2 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_PREFLAGS})
set(MPI3 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3 ${MPIEXEC_PREFLAGS})
set(MPI_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1)

function(fracas_test name)
  add_test(NAME ${name} COMMAND ${ARGN} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${MPI_ENV}" TIMEOUT 600)
endfunction()

# A run that later tests read: its output directory is removed first, so a
# failed run leaves no stale files, and the tests that read it require its
# fixture (ctest does not run them when the run failed).
function(fracas_run name output)
  fracas_test(${name} ${CHECK} run --clean ${output} -- ${ARGN})
  set_tests_properties(${name} PROPERTIES FIXTURES_SETUP ${name})
endfunction()

# A test that reads the output of the runs named after it (their fixtures;
# none for "").
function(fracas_check name runs)
  fracas_test(${name} ${ARGN})
  if(NOT "${runs}" STREQUAL "")
    set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED "${runs}")
  endif()
endfunction()

# A command that must fail (exit code 1, not a crash) with output matching
# the pattern: a check shown to catch the defect it names.
function(fracas_must_fail name runs pattern)
  fracas_check(${name} "${runs}" ${CHECK} expect-failure --pattern ${pattern} -- ${ARGN})
endfunction()

# The order matters only for the variables an area takes from one before it
# (fault's TPV3 runs, read by energy).
foreach(area parameters mesh mpi docs output checkpoint waves unit fault damage energy interfaces initial_stress analyses)
  include(${area}/tests.cmake)
endforeach()

# The long physics runs (each 2-7 minutes on 2 ranks) and the checks that
# read them carry the label `long' (set in their area's file): CI and the
# README's test command leave them out (`ctest -LE long'); `ctest -L long'
# or benchmarks/long-tests/run runs them, and its results hold their last
# outcome.
