# --- unit tests of the laws and the energy ledger (plain C++ + GoogleTest, no deal.II) and of the checkers ---
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(laws_test ${CMAKE_CURRENT_LIST_DIR}/laws_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/state_archive_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/ledger_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/compliance_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/node_ties_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/intact_strength_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/elastic_operator_test.cc
  ${CMAKE_CURRENT_LIST_DIR}/pristine_pair_test.cc)
target_link_libraries(laws_test fracas_plain GTest::gtest GTest::gtest_main)
target_compile_options(laws_test PRIVATE ${FRACAS_WARNING_FLAGS} -O1)
gtest_discover_tests(laws_test TEST_PREFIX "laws/")

# The check itself: it passes a correct law and fails a sign error, an energy source, half the work.
fracas_test(unit/frictional-work-check ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_LIST_DIR}/frictional_work_check_test.py -v)
