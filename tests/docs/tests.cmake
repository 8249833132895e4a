# --- claims: README figures equal their results files ---------------------------------
# Every figure README.md quotes with a `<!-- figure: BENCH/NAME -->` mark is
# the value in benchmarks/BENCH/results/figures.txt, rounded as printed
# (tests/docs/claims_check.py); a README number that differs, or a mark whose
# file or figure is gone, fails. A copy of README.md with one figure changed
# must fail.
set(CLAIMS ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/claims_check.py ${PROJECT_SOURCE_DIR})
fracas_test(docs/readme-figures-match-results ${CLAIMS} ${PROJECT_SOURCE_DIR}/README.md
  ${PROJECT_SOURCE_DIR}/prm/README.md ${PROJECT_SOURCE_DIR}/doc/case-study.md)
fracas_test(docs/changed-readme-figure-fails ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR}/README.md
  -DCOPY=${CMAKE_CURRENT_BINARY_DIR}/README-changed.md -P ${CMAKE_CURRENT_LIST_DIR}/change_a_figure.cmake)
fracas_must_fail(docs/changed-readme-figure-check "" "says .* is"
  ${CLAIMS} ${CMAKE_CURRENT_BINARY_DIR}/README-changed.md)
set_tests_properties(docs/changed-readme-figure-fails PROPERTIES FIXTURES_SETUP docs/changed-readme)
set_tests_properties(docs/changed-readme-figure-check PROPERTIES FIXTURES_REQUIRED docs/changed-readme)

# The include graph of include/fracas/ has no arrow up its floors
# (contrib/include_graph.py: a contract includes only data, the parts only
# what is below them; every header on a floor).
fracas_test(docs/include-graph-floors ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/contrib/include_graph.py
  ${PROJECT_SOURCE_DIR} --check)
