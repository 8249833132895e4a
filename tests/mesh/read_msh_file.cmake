# Mesh a .geo with gmsh, read the .msh into fracas, check the figures.
execute_process(COMMAND ${GMSH} -2 ${GEO} -o ${MSH} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gmsh failed on ${GEO}")
endif()
execute_process(COMMAND ${CHECK} figures --expected ${EXPECTED} --select "^(Mesh:|Mesh check|Interfaces)" --rtol 1e-9
  -- ${FRACAS} ${SMALL} --set Mesh/Source=file --set "Mesh/File name=${MSH}" --set "Time/End time=0"
  --output output-read-msh RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "figures of the read mesh differ")
endif()
