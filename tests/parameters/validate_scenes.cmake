# Runs `fracas --validate` on every .prm under PRM_DIR (found when the test
# runs, so a new scene is covered by itself); fails if one is invalid or
# none is found. Usage: cmake -DFRACAS=... -DPRM_DIR=... -P validate_scenes.cmake
file(GLOB_RECURSE scenes "${PRM_DIR}/*.prm")
list(LENGTH scenes count)
if(count EQUAL 0)
  message(FATAL_ERROR "no .prm file under ${PRM_DIR}")
endif()
set(failed 0)
foreach(scene ${scenes})
  execute_process(COMMAND ${FRACAS} --validate ${scene}
    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message("FAIL: ${scene}: ${err}")
    math(EXPR failed "${failed} + 1")
  endif()
endforeach()
message("${count} scenes validated, ${failed} invalid")
if(failed GREATER 0)
  message(FATAL_ERROR "${failed} of ${count} scenes do not validate")
endif()
