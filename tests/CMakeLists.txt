# fracas tests: small .prm runs checked by check.py (Python standard library),
# each figure held to a stated tolerance.
# Debian's python3 (check.py needs only its standard library).
find_program(Python3_EXECUTABLE python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT Python3_EXECUTABLE)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
endif()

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
bad_input(fault-one-point "Points per edge = 1" --validate ${CMAKE_CURRENT_SOURCE_DIR}/tpv3-2d-ci.prm
  --set "Interfaces/Points per edge=1")
bad_input(fault-bad-friction "Static friction" --validate ${CMAKE_CURRENT_SOURCE_DIR}/tpv3-2d-ci.prm
  --set "Interfaces/slip weakening/Static friction=if(abs(x) < 1, 0.6")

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

# --- elastodynamic core ----------------------------------------------------------
set(WAVES ${CMAKE_CURRENT_SOURCE_DIR}/waves)
# Plane pulses against d'Alembert at h = 50, 25, 12.5 m: pulse speed within
# 0.5 % of c_p / c_s, the convergence order, and the errors against the values
# stored here (rtol 2 %, so that a change of accuracy shows). SIPG converges at
# order ~2; the penalty joint converges until its compliance (1/factor) sets a
# floor, so its order drops at the finest pair: the test uses factor 1000
# (factor 100 leaves P waves 1 % slow, see benchmarks/accuracy-of-coupling).
# The order is checked on the first pair (50 -> 25 m) for the penalty joint, on
# the last pair for SIPG.
function(plane_wave_test name prm speed min_order pair expected)
  fracas_test(waves/${name} ${CHECK} convergence --dir output-${name} --sizes 50,25,12.5
    --speed ${speed} --max-speed-error 0.005 --min-order ${min_order} --order-pair ${pair}
    --expected-errors ${expected} --rtol 0.02
    -- ${FRACAS} ${WAVES}/${prm} ${ARGN})
endfunction()
plane_wave_test(plane-p-interior-penalty plane-p.prm 6000 1.8 last "0.0289335,0.00763037,0.00196987"
  --set "Interfaces/Coupling=interior penalty")
plane_wave_test(plane-s-interior-penalty plane-s.prm 3464 1.8 last "0.0233423,0.00535769,0.00150239"
  --set "Interfaces/Coupling=interior penalty")
plane_wave_test(plane-p-penalty-1000 plane-p.prm 6000 1.0 first "0.02566,0.0108962,0.00661427"
  --set "Interfaces/penalty/Penalty factor=1000")
plane_wave_test(plane-s-penalty-1000 plane-s.prm 3464 1.0 first "0.0205902,0.00515135,0.00379896"
  --set "Interfaces/penalty/Penalty factor=1000")

# Absorbing boundaries: a normally incident plane P pulse leaves < 1 % of its
# energy behind, the cylindrical waves of a point source < 5 % of the largest energy.
foreach(coupling penalty "interior penalty")
  string(REPLACE " " "-" tag ${coupling})
  fracas_test(waves/absorbing-plane-p-${tag} ${CMAKE_COMMAND} -DFRACAS=${FRACAS}
    -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${CMAKE_CURRENT_SOURCE_DIR}/check.py
    -DPRM=${WAVES}/absorbing-plane-p.prm -DOUT=output-absorbing-p-${tag} -DCOUPLING=${coupling}
    "-DCHECK_ARGS=column-bound$<SEMICOLON>--columns$<SEMICOLON>total_energy$<SEMICOLON>--reference$<SEMICOLON>total_energy$<SEMICOLON>--rtol$<SEMICOLON>0.01"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)
endforeach()
fracas_test(waves/absorbing-point-source ${CMAKE_COMMAND} -DFRACAS=${FRACAS}
  -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${CMAKE_CURRENT_SOURCE_DIR}/check.py
  -DPRM=${WAVES}/absorbing-point-source.prm -DOUT=output-absorbing-point -DCOUPLING=interior\ penalty
  "-DCHECK_ARGS=column-bound$<SEMICOLON>--columns$<SEMICOLON>total_energy$<SEMICOLON>--reference$<SEMICOLON>total_energy$<SEMICOLON>--reference-max$<SEMICOLON>--rtol$<SEMICOLON>0.05"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)

# Closed box, no damping, 10^4 steps: total discrete energy drifts < 1e-3, no trend.
# End times: 10^4 (resp. 2000) steps of the computed time step of small.prm.
set(END_10000_penalty 4.96)
set(END_10000_interior-penalty 22.2)
set(END_2000_penalty 1.09)
set(END_2000_interior-penalty 4.87)
foreach(coupling penalty "interior penalty")
  string(REPLACE " " "-" tag ${coupling})
  set(end ${END_10000_${tag}})
  fracas_test(waves/energy-closed-box-${tag} ${CMAKE_COMMAND} -DFRACAS=${FRACAS}
    -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${CMAKE_CURRENT_SOURCE_DIR}/check.py
    -DPRM=${SMALL} -DOUT=output-energy-${tag} -DCOUPLING=${coupling}
    "-DEXTRA=--set$<SEMICOLON>Time/End time=${end}$<SEMICOLON>--set$<SEMICOLON>Output/Interval=0.05$<SEMICOLON>--set$<SEMICOLON>Postprocessors/List of postprocessors=energy"
    "-DCHECK_ARGS=energy-drift$<SEMICOLON>--steps$<SEMICOLON>10000$<SEMICOLON>--rtol$<SEMICOLON>1e-3"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)
endforeach()

# At rest under a non-zero initial stress: stays at rest.
fracas_test(waves/rest-under-initial-stress ${CMAKE_COMMAND} -DFRACAS=${FRACAS}
  -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${CMAKE_CURRENT_SOURCE_DIR}/check.py
  -DPRM=${WAVES}/rest.prm -DOUT=output-rest -DCOUPLING=penalty
  "-DCHECK_ARGS=column-bound$<SEMICOLON>--columns$<SEMICOLON>max_speed$<SEMICOLON>--use-max$<SEMICOLON>--rtol$<SEMICOLON>1e-12"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)

# A run at 0.99 of the stable bound stays finite (2000 steps, energy bounded).
foreach(coupling penalty "interior penalty")
  string(REPLACE " " "-" tag ${coupling})
  set(end ${END_2000_${tag}})
  fracas_test(waves/cfl-0.99-${tag} ${CMAKE_COMMAND} -DFRACAS=${FRACAS}
    -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${CMAKE_CURRENT_SOURCE_DIR}/check.py
    -DPRM=${SMALL} -DOUT=output-cfl-${tag} -DCOUPLING=${coupling}
    "-DEXTRA=--set$<SEMICOLON>Time/CFL number=0.99$<SEMICOLON>--set$<SEMICOLON>Time/End time=${end}$<SEMICOLON>--set$<SEMICOLON>Postprocessors/List of postprocessors=energy"
    "-DCHECK_ARGS=energy-drift$<SEMICOLON>--steps$<SEMICOLON>2000$<SEMICOLON>--rtol$<SEMICOLON>1e-2"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)
endforeach()

# 1 and 2 ranks give the same receiver time series to 1e-10.
foreach(coupling penalty "interior penalty")
  string(REPLACE " " "-" tag ${coupling})
  set(args ${SMALL} --set "Interfaces/Coupling=${coupling}" --set "Boundary conditions/Right=absorbing"
    --set "Postprocessors/List of postprocessors=stations"
    --set "Postprocessors/stations/Points=300, 200$<SEMICOLON> -1500, -700$<SEMICOLON> 2500, 1500$<SEMICOLON> 0, 0")
  fracas_test(mpi/stations-1-rank-${tag} ${FRACAS} ${args} --output output-stations-1-${tag})
  fracas_test(mpi/stations-2-ranks-${tag} ${MPI2} ${FRACAS} ${args} --output output-stations-2-${tag})
  set_tests_properties(mpi/stations-2-ranks-${tag} PROPERTIES PROCESSORS 2)
  fracas_test(mpi/same-stations-${tag} ${CHECK} same-csv --rtol 1e-10
    output-stations-1-${tag}/stations/stations.csv output-stations-2-${tag}/stations/stations.csv)
  set_tests_properties(mpi/same-stations-${tag} PROPERTIES
    DEPENDS "mpi/stations-1-rank-${tag};mpi/stations-2-ranks-${tag}")
endforeach()

# Energy balance with damping, absorbing sides and a point force: the
# relative residual stays below 1e-3 (the leapfrog's bounded O(dt^2) term:
# 3e-5 with the penalty step, 6e-4 with the 4x larger SIPG step).
foreach(coupling penalty "interior penalty")
  string(REPLACE " " "-" tag ${coupling})
  fracas_test(waves/energy-balance-${tag} ${CMAKE_COMMAND} -DFRACAS=${FRACAS}
    -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${CMAKE_CURRENT_SOURCE_DIR}/check.py
    -DPRM=${WAVES}/energy-balance.prm -DOUT=output-energy-balance-${tag} -DCOUPLING=${coupling}
    "-DCHECK_ARGS=column-bound$<SEMICOLON>--columns$<SEMICOLON>energy_balance_residual$<SEMICOLON>--abs$<SEMICOLON>--use-max$<SEMICOLON>--rtol$<SEMICOLON>1e-3"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)
endforeach()

# A generated mesh saved with Mesh/Save mesh as reads back with the same topology.
fracas_test(mesh/save-and-read-back ${CHECK} topology-same --
  ${FRACAS} ${SMALL} --set "Time/End time=0" --set "Mesh/Save mesh as=saved.msh" --output output-save --next
  ${FRACAS} ${SMALL} --set "Time/End time=0" --set Mesh/Source=file --set "Mesh/File name=saved.msh"
  --output output-read-back)

# --- unit tests of the laws (plain C++ + GoogleTest, no deal.II) -------------------
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(laws_test ${CMAKE_CURRENT_SOURCE_DIR}/unit/laws_test.cc)
target_link_libraries(laws_test fracas_plain GTest::gtest GTest::gtest_main)
target_compile_options(laws_test PRIVATE -O1 ${FRACAS_EXTRA_FLAGS})
gtest_discover_tests(laws_test TEST_PREFIX "laws/")

# --- main fault: TPV3-2D against SEM2DPACK ------------------------------------------
# h = 100 m on the fault, SIPG bulk, penalty fault (elastic loading 100 E/h),
# 2 ranks, ~25 s. Tolerances set from the convergence study of issue 4
# (h = 200 / 100 / 50 m: see the closing note and benchmarks/accuracy-vs-cost):
# the h = 100 m figures were 0.71 % (rupture time RMS, of the mean 2.51 s),
# 6.0 % (slip-rate RMS at 3-12 km, of the peak), 2.8 % (slip RMS, of the final
# slip), 0.013 s (symmetry RMS); the limits are about 20 % above.
set(TPV3_REFERENCE ${CMAKE_SOURCE_DIR}/../shared/reference/tpv3-2d)
fracas_test(fault/tpv3-2d-run ${MPI2} ${FRACAS} ${CMAKE_CURRENT_SOURCE_DIR}/tpv3-2d-ci.prm --output output-tpv3-2d)
set_tests_properties(fault/tpv3-2d-run PROPERTIES PROCESSORS 2)
fracas_test(fault/tpv3-2d ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tpv3_compare.py output-tpv3-2d
  ${TPV3_REFERENCE} --max-rupture-rms 0.85 --max-rate-rms 7.5 --max-slip-rms 3.5 --max-symmetry-rms 0.016)
set_tests_properties(fault/tpv3-2d PROPERTIES DEPENDS fault/tpv3-2d-run)

# Lengths in units of R_0 of the depth model (2 km, S = 1: R_0 = 1194 m), and
# the depth model's figures (sigma0, D_c, R_0, L_c, C_II^p).
fracas_test(fault/depth-model-r0-units ${CHECK} figures --expected ${CMAKE_CURRENT_SOURCE_DIR}/mesh/depth-r0.expected
  --select "^(Mesh:|Mesh check: fault|Interfaces|Initial stress|Depth model)" --rtol 1e-6 --atol 1e-9
  -- ${FRACAS} ${CMAKE_CURRENT_SOURCE_DIR}/depth-r0.prm --output output-depth-r0)

# The energy balance closes with a dynamic rupture: the work of the fault's
# tractions on the cells is accounted (TPV3 at 200 m, 6 s: residual ~6e-6).
fracas_test(fault/energy-balance-with-rupture ${CMAKE_COMMAND} -DFRACAS=${FRACAS}
  -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${CMAKE_CURRENT_SOURCE_DIR}/check.py
  -DPRM=${CMAKE_CURRENT_SOURCE_DIR}/tpv3-2d-ci.prm -DOUT=output-tpv3-energy "-DCOUPLING=interior penalty"
  "-DEXTRA=--set$<SEMICOLON>Mesh/Rectangle/Fault element size=200$<SEMICOLON>--set$<SEMICOLON>Time/End time=6$<SEMICOLON>--set$<SEMICOLON>Postprocessors/List of postprocessors=fault, energy"
  "-DCHECK_ARGS=column-bound$<SEMICOLON>--columns$<SEMICOLON>energy_balance_residual$<SEMICOLON>--abs$<SEMICOLON>--use-max$<SEMICOLON>--rtol$<SEMICOLON>1e-4"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)

# The paper's nucleation at 2 km, S = 0.7 (h = 0.2 R_0, 5 s): the weak patch
# and the smooth weak patch (L = 3000 m > the Griffith length 2486 m) both
# nucleate and the rupture runs away (measured fronts at 5 s: 6.0 and 7.7 km).
foreach(model "weak patch" "smooth weak patch")
  string(REPLACE " " "-" tag ${model})
  fracas_test(fault/nucleation-${tag} ${CMAKE_COMMAND} -DFRACAS=${FRACAS}
    -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${CMAKE_CURRENT_SOURCE_DIR}/check.py
    -DPRM=${CMAKE_SOURCE_DIR}/prm/depth-2km-S0.7-no-damage.prm -DOUT=output-nucleation-${tag}
    "-DCOUPLING=interior penalty"
    "-DEXTRA=--set$<SEMICOLON>Mesh/Rectangle/Fault element size=0.2$<SEMICOLON>--set$<SEMICOLON>Time/End time=5$<SEMICOLON>--set$<SEMICOLON>Interfaces/slip weakening/Nucleation/Model=${model}$<SEMICOLON>--set$<SEMICOLON>Interfaces/slip weakening/Nucleation/${model}/Length=3000"
    "-DCHECK_ARGS=column-bound$<SEMICOLON>--columns$<SEMICOLON>rupture_front_right$<SEMICOLON>--at-least$<SEMICOLON>5000"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)
endforeach()
