# fracas tests: small .prm runs checked by check.py (Python standard library),
# each figure held to a stated tolerance.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(CHECK ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check.py)
set(FRACAS $<TARGET_FILE:fracas>)
set(SMALL ${CMAKE_CURRENT_SOURCE_DIR}/small.prm)
set(PRM_DIR ${CMAKE_CURRENT_SOURCE_DIR}/parameters)
set(MPI2 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_PREFLAGS})
set(MPI_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1)

function(fracas_test name)
  add_test(NAME ${name} COMMAND ${ARGN} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${MPI_ENV}" TIMEOUT 600)
endfunction()

# --- parameters -------------------------------------------------------------
# The defaults print, and the printed file reads back as valid.
fracas_test(parameters/print-defaults
  ${CMAKE_COMMAND} -DFRACAS=${FRACAS} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/defaults.prm
  -P ${CMAKE_CURRENT_SOURCE_DIR}/print_and_validate.cmake)

# Each bad input ends with exit code 1 and a message naming the parameter.
function(bad_input name pattern)
  fracas_test(parameters/${name} ${CHECK} expect-error --pattern ${pattern} -- ${FRACAS} ${ARGN})
endfunction()
bad_input(unknown-key "Fault lenght" --validate ${PRM_DIR}/unknown_key.prm)
bad_input(malformed-value "four km.*Fault length" --validate ${PRM_DIR}/malformed_value.prm)
bad_input(out-of-range "CFL number" --validate ${PRM_DIR}/out_of_range.prm)
bad_input(unknown-subsection "Meshing" --validate ${PRM_DIR}/unknown_subsection.prm)
bad_input(missing-end "subsection" --validate ${PRM_DIR}/missing_end.prm)
bad_input(missing-file "Cannot open" --validate ${PRM_DIR}/no_such_file.prm)
bad_input(set-unknown-key "End tme" --validate ${SMALL} --set "Time/End tme=1")
bad_input(set-out-of-range "Points per edge" --validate ${SMALL} --set "Interfaces/Points per edge=3")
bad_input(set-bad-selection "Source.*sphere" --validate ${SMALL} --set "Mesh/Source=sphere")
bad_input(set-malformed "--set expects" --validate ${SMALL} --set "Time/End time")
bad_input(unknown-postprocessor "List of postprocessors"
  --validate ${SMALL} --set "Postprocessors/List of postprocessors=visualisation")
bad_input(negative-density "Density" --validate ${SMALL} --set "Material/Density=-2700")
bad_input(fault-too-long "Fault length" --validate ${SMALL} --set "Mesh/Rectangle/Fault length=9000")
bad_input(far-size-below-fault-size "Far element size"
  --validate ${SMALL} --set "Mesh/Rectangle/Far element size=50")
bad_input(s0-half-given "S0 half-length" --validate ${SMALL} --set "Mesh/Rectangle/S0 half-length=0")
bad_input(wave-speeds "P-wave speed" --validate ${SMALL} --set "Material/P-wave speed=3000")
bad_input(bad-function "Initial conditions/Velocity/Function expression"
  --validate ${SMALL} --set "Initial conditions/Velocity/Function expression=exp(-x^2$<SEMICOLON> 0")
bad_input(mesh-file-missing "File name" ${SMALL} --set Mesh/Source=file
  --set "Mesh/File name=no_such_mesh.msh" --output output-bad-mesh)
bad_input(dt-above-bound "Time step.*stable bound" ${SMALL} --set "Time/Time step=0.01"
  --output output-bad-dt)
bad_input(unknown-option "Unknown option" ${SMALL} --frobnicate)

# --- mesh ----------------------------------------------------------------------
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
  -DGEO=${CMAKE_CURRENT_SOURCE_DIR}/data/box_with_fault.geo -DMSH=${CMAKE_CURRENT_BINARY_DIR}/box_with_fault.msh
  -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${CMAKE_CURRENT_SOURCE_DIR}/check.py -DFRACAS=${FRACAS} -DSMALL=${SMALL}
  -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/mesh/read-msh-file.expected
  -P ${CMAKE_CURRENT_SOURCE_DIR}/read_msh_file.cmake)

# --- MPI -----------------------------------------------------------------------
fracas_test(mpi/partition-2-ranks ${CHECK} partition --area 32e6 --
  ${MPI2} ${FRACAS} ${SMALL} --set "Time/End time=0" --output output-partition)
set_tests_properties(mpi/partition-2-ranks PROPERTIES PROCESSORS 2)
fracas_test(mpi/run-1-rank ${FRACAS} ${SMALL} --output output-ranks-1)
fracas_test(mpi/run-2-ranks ${MPI2} ${FRACAS} ${SMALL} --output output-ranks-2)
set_tests_properties(mpi/run-2-ranks PROPERTIES PROCESSORS 2)
fracas_test(mpi/same-result-1-and-2-ranks ${CHECK} same-statistics
  --columns kinetic_energy,strain_energy,interface_energy,max_speed --rtol 1e-10
  output-ranks-1 output-ranks-2)
set_tests_properties(mpi/same-result-1-and-2-ranks PROPERTIES DEPENDS "mpi/run-1-rank;mpi/run-2-ranks")

# --- output --------------------------------------------------------------------
fracas_test(output/vtu-pvtu-pvd-1-rank ${CHECK} output --dir output-vtu-1 --cells 1444 --steps 6 --ranks 1 --
  ${FRACAS} ${SMALL} --output output-vtu-1)
fracas_test(output/vtu-pvtu-pvd-2-ranks ${CHECK} output --dir output-vtu-2 --cells 1444 --steps 6 --ranks 2 --
  ${MPI2} ${FRACAS} ${SMALL} --output output-vtu-2)
set_tests_properties(output/vtu-pvtu-pvd-2-ranks PROPERTIES PROCESSORS 2)
