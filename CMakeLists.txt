cmake_minimum_required(VERSION 3.13.4)

# Release by default (deal.II's macro would pick Debug for a DebugRelease install).
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Release or Debug")
endif()

find_package(deal.II 9.4.0 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
deal_ii_initialize_cached_variables()

project(fracas LANGUAGES CXX)
find_package(MPI REQUIRED COMPONENTS CXX)

option(FRACAS_DEBUG_INFO "Compile with debug information (-g); off saves compile time and memory" OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Flags that come after deal.II's own (which contain -g). Every per-step file
# (the cell kernel in the plain library, the interface laws in the deal.II
# one) is compiled with the same optimisation.
set(FRACAS_WARNING_FLAGS -Wall -Wextra)
if(NOT FRACAS_DEBUG_INFO)
  list(APPEND FRACAS_WARNING_FLAGS -g0)
endif()
set(FRACAS_EXTRA_FLAGS ${FRACAS_WARNING_FLAGS} -O3 -march=x86-64-v2)

# Sources that do not include deal.II (the laws, the kernels, the mesh checks)
# go into a plain C++ library: it compiles in seconds, and the unit tests of
# the laws link against it alone.
file(GLOB_RECURSE FRACAS_ALL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/*.cc)
list(FILTER FRACAS_ALL_SOURCES EXCLUDE REGEX "/source/main\\.cc$")
set(FRACAS_PLAIN_SOURCES)
set(FRACAS_DEALII_SOURCES)
foreach(source ${FRACAS_ALL_SOURCES})
  file(STRINGS ${source} dealii_includes REGEX "#include <deal\\.II/")
  if(dealii_includes)
    list(APPEND FRACAS_DEALII_SOURCES ${source})
  else()
    list(APPEND FRACAS_PLAIN_SOURCES ${source})
  endif()
endforeach()

add_library(fracas_plain STATIC ${FRACAS_PLAIN_SOURCES})
target_include_directories(fracas_plain PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_compile_features(fracas_plain PUBLIC cxx_std_17)
target_link_libraries(fracas_plain PUBLIC MPI::MPI_CXX)
set_target_properties(fracas_plain PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(fracas_plain PRIVATE ${FRACAS_EXTRA_FLAGS})

# The application library: every deal.II source but main.cc. Shared, so that
# the plugins' static registration objects are never dropped by the linker.
add_library(fracas_lib SHARED ${FRACAS_DEALII_SOURCES})
target_include_directories(fracas_lib PUBLIC ${CMAKE_SOURCE_DIR}/include)
deal_ii_setup_target(fracas_lib)
target_link_libraries(fracas_lib fracas_plain)
# Checkpoints are HDF5 files (source/base/checkpoint.cc), written with the
# HDF5 that deal.II is built with (Debian: the Open MPI build): its include
# directory and library come with deal_ii_setup_target.
target_compile_options(fracas_lib PRIVATE ${FRACAS_EXTRA_FLAGS})
set_target_properties(fracas_lib PROPERTIES OUTPUT_NAME fracas)

add_executable(fracas ${CMAKE_SOURCE_DIR}/source/main.cc)
deal_ii_setup_target(fracas)
target_link_libraries(fracas fracas_lib)
target_compile_options(fracas PRIVATE ${FRACAS_EXTRA_FLAGS})

enable_testing()
add_subdirectory(tests)
add_subdirectory(benchmarks)
