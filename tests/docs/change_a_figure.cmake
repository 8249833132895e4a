# Copies SOURCE (a README) to COPY with the last digit of every marked
# figure replaced by the first one's + 1 (388 s -> 389 s), for a ctest that
# must see tests/docs/claims_check.py fail on it.
file(READ ${SOURCE} text)
string(REGEX MATCH "([0-9])(<!-- figure:)" found "${text}")
if(NOT found)
  message(FATAL_ERROR "no marked figure in ${SOURCE}")
endif()
math(EXPR changed "(${CMAKE_MATCH_1} + 1) % 10")
string(REGEX REPLACE "[0-9](<!-- figure:)" "${changed}\\1" text "${text}")
file(WRITE ${COPY} "${text}")
