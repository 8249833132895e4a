# --- mesh: generated and read meshes, fault and S_0 tags, topology --------------------
fracas_test(mesh/fault-and-s0 ${CHECK} mesh --fault-length 4000 --
  ${FRACAS} ${SMALL} --set "Time/End time=0" --output output-mesh)
# Same geometry, 5 % smaller elements: another topology (for mesh-dependency checks).
fracas_test(mesh/topology-differs ${CHECK} topology-differs --
  ${FRACAS} ${SMALL} --set "Time/End time=0" --output output-mesh-a --next
  ${FRACAS} ${SMALL} --set "Time/End time=0" --set "Mesh/Rectangle/Fault element size=95"
  --set "Mesh/Rectangle/Far element size=380" --output output-mesh-b)
# A user's .msh file with physical groups (made here from the .geo with gmsh).
find_program(GMSH_EXECUTABLE gmsh REQUIRED)
fracas_test(mesh/read-msh-file ${CMAKE_COMMAND} -DGMSH=${GMSH_EXECUTABLE}
  -DGEO=${CMAKE_CURRENT_LIST_DIR}/box_with_fault.geo -DMSH=${CMAKE_CURRENT_BINARY_DIR}/box_with_fault.msh
  -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${TOOLS}/check.py -DFRACAS=${FRACAS} -DSMALL=${SMALL}
  -DEXPECTED=${CMAKE_CURRENT_LIST_DIR}/read-msh-file.expected
  -P ${CMAKE_CURRENT_LIST_DIR}/read_msh_file.cmake)

# A generated mesh saved with Mesh/Save mesh as reads back with the same topology.
fracas_test(mesh/save-and-read-back ${CHECK} topology-same --
  ${FRACAS} ${SMALL} --set "Time/End time=0" --set "Mesh/Save mesh as=saved.msh" --output output-save --next
  ${FRACAS} ${SMALL} --set "Time/End time=0" --set Mesh/Source=file --set "Mesh/File name=saved.msh"
  --output output-read-back)
