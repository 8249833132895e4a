# Benchmarks are scripts, benchmarks/<name>/run [BUILD_DIR], that print their
# figures last as `figure: value unit' lines. `cmake --build build --target
# benchmarks' runs them all (minutes; not part of ctest).
add_custom_target(benchmarks
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kernel-throughput/run ${CMAKE_BINARY_DIR}
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/step-bound/run ${CMAKE_BINARY_DIR}
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/step-options/run ${CMAKE_BINARY_DIR}
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/extrinsic-insertion/run ${CMAKE_BINARY_DIR}
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/accuracy-of-coupling/run ${CMAKE_BINARY_DIR}
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/accuracy-vs-cost/run ${CMAKE_BINARY_DIR}
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/supershear-transition/run ${CMAKE_BINARY_DIR}
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/case-study-scenes/run ${CMAKE_BINARY_DIR}
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/damage-zone/run ${CMAKE_BINARY_DIR}
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/energy-budget/run ${CMAKE_BINARY_DIR}
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mesh-dependency/run ${CMAKE_BINARY_DIR}
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/damping-study/run ${CMAKE_BINARY_DIR} --stage all
  DEPENDS fracas
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  USES_TERMINAL)
