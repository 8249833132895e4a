# fracas tests: small .prm runs checked by check.py (Python standard library),
# each figure held to a stated tolerance.
# Debian's python3 (check.py needs only its standard library).
find_program(Python3_EXECUTABLE python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT Python3_EXECUTABLE)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
endif()

set(CHECK ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check.py)
set(BUDGET ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/energy_budget_check.py)
set(FRACAS $<TARGET_FILE:fracas>)
set(SMALL ${CMAKE_CURRENT_SOURCE_DIR}/small.prm)
set(PRM_DIR ${CMAKE_CURRENT_SOURCE_DIR}/parameters)
set(MPI2 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_PREFLAGS})
set(MPI_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1)

function(fracas_test name)
  add_test(NAME ${name} COMMAND ${ARGN} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${MPI_ENV}" TIMEOUT 600)
endfunction()

# A run that later tests read: its output directory is removed first, so a
# failed run leaves no stale files, and the tests that read it require its
# fixture (ctest does not run them when the run failed).
function(fracas_run name output)
  fracas_test(${name} ${CHECK} run --clean ${output} -- ${ARGN})
  set_tests_properties(${name} PROPERTIES FIXTURES_SETUP ${name})
endfunction()
# A test that reads the output of the runs named after it (their fixtures).
function(fracas_check name runs)
  fracas_test(${name} ${ARGN})
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED "${runs}")
endfunction()

# --- parameters -------------------------------------------------------------
# The defaults print, and the printed file reads back as valid.
fracas_test(parameters/print-defaults
  ${CMAKE_COMMAND} -DFRACAS=${FRACAS} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/defaults.prm
  -P ${CMAKE_CURRENT_SOURCE_DIR}/print_and_validate.cmake)

# Every scene users run (each .prm under prm/, found when the test runs)
# passes --validate.
fracas_test(parameters/validate-every-scene ${CMAKE_COMMAND} -DFRACAS=${FRACAS}
  -DPRM_DIR=${PROJECT_SOURCE_DIR}/prm -P ${CMAKE_CURRENT_SOURCE_DIR}/validate_scenes.cmake)

# Each bad input ends with exit code 1 and a message naming the parameter.
function(bad_input name pattern)
  fracas_test(parameters/${name} ${CHECK} expect-error --pattern ${pattern} -- ${FRACAS} ${ARGN})
endfunction()
# Each pattern names the reason of the rejection, not only the echo of the input.
bad_input(unknown-key "No entry with name <Fault lenght> was declared" --validate ${PRM_DIR}/unknown_key.prm)
bad_input(malformed-value "four km for the entry named Fault length does not match the given pattern: .Double"
  --validate ${PRM_DIR}/malformed_value.prm)
bad_input(out-of-range "1.5 for the entry named CFL number does not match the given pattern: .Double 1e-06...1 "
  --validate ${PRM_DIR}/out_of_range.prm)
bad_input(unknown-subsection "no such subsection to be entered: Meshing" --validate ${PRM_DIR}/unknown_subsection.prm)
bad_input(missing-end "unequal numbers of 'subsection' and 'end'" --validate ${PRM_DIR}/missing_end.prm)
bad_input(missing-file "Cannot open the parameter file" --validate ${PRM_DIR}/no_such_file.prm)
bad_input(set-unknown-key "=1: .*ask for entry <End tme> you have not yet declared" --validate ${SMALL}
  --set "Time/End tme=1")
bad_input(set-out-of-range "=3: The string <3> does not match the given pattern <.Integer range 1...2"
  --validate ${SMALL} --set "Interfaces/Points per edge=3")
bad_input(set-bad-selection "=sphere: The string <sphere> does not match the given pattern <.Selection rectangle.file"
  --validate ${SMALL} --set "Mesh/Source=sphere")
bad_input(set-malformed "--set expects \"Section/Sub/key=value\", got" --validate ${SMALL} --set "Time/End time")
# --validate also checks what a postprocessor needs (before, these failed
# only at run time, after the mesh was built).
bad_input(validate-fault-output-without-fault-law "`fault' needs Interfaces/Fault law"
  --validate ${SMALL} --set "Postprocessors/List of postprocessors=fault")
bad_input(validate-fractures-without-breakable-law "`fractures' needs Interfaces/Breakable law"
  --validate ${SMALL} --set "Postprocessors/List of postprocessors=energy, fractures")
bad_input(unknown-postprocessor "=visualisation: The string <visualisation> does not match the given pattern <.MultipleSelection"
  --validate ${SMALL} --set "Postprocessors/List of postprocessors=visualisation")
bad_input(negative-density "=-2700: The string <-2700> does not match the given pattern <.Double 0.001"
  --validate ${SMALL} --set "Material/Density=-2700")
bad_input(fault-too-long "Fault length = 9000 m: the fault must end inside the domain"
  --validate ${SMALL} --set "Mesh/Rectangle/Fault length=9000")
bad_input(far-size-below-fault-size "Far element size = 50 m: must be at least the Fault element size"
  --validate ${SMALL} --set "Mesh/Rectangle/Far element size=50")
bad_input(s0-half-given "S0 half-width: both > 0, or both 0"
  --validate ${SMALL} --set "Mesh/Rectangle/S0 half-length=0")
bad_input(wave-speeds "P-wave speed = 3000 m/s: must exceed sqrt.4/3. . S-wave speed"
  --validate ${SMALL} --set "Material/P-wave speed=3000")
bad_input(bad-function "Initial conditions/Velocity/Function expression = <.*> does not parse: .*Missing parenthesis"
  --validate ${SMALL} --set "Initial conditions/Velocity/Function expression=exp(-x^2$<SEMICOLON> 0")
bad_input(mesh-file-missing "Mesh/File name: cannot open <no_such_mesh.msh>" ${SMALL} --set Mesh/Source=file
  --set "Mesh/File name=no_such_mesh.msh" --output output-bad-mesh)
# A NaN stops the run: an initial velocity that is NaN in one quadrant ends
# at step 0 with exit code 1 and a message naming the field and where (1 and
# 2 ranks; std::max-style reductions would have dropped the NaN).
bad_input(nan-initial-velocity "diverged before t = 0 s .step 0.*non-finite velocity in the cell at"
  ${SMALL} --set "Initial conditions/Velocity/Function expression=if(x > 0 & y > 0, sqrt(-1), 0)$<SEMICOLON> 0"
  --output output-nan-velocity)
fracas_test(parameters/nan-initial-velocity-2-ranks ${CHECK} expect-error
  --pattern "with a non-finite velocity in the cell at" -- ${MPI2} ${FRACAS} ${SMALL}
  --set "Initial conditions/Velocity/Function expression=if(x > 0 & y > 0, sqrt(-1), 0)$<SEMICOLON> 0"
  --output output-nan-velocity-2)
set_tests_properties(parameters/nan-initial-velocity-2-ranks PROPERTIES PROCESSORS 2)
bad_input(dt-above-bound "Time/Time step = 0.01 s is above the stable bound" ${SMALL} --set "Time/Time step=0.01"
  --output output-bad-dt)
bad_input(unknown-option "Unknown option.*frobnicate" ${SMALL} --frobnicate)
bad_input(fault-one-point "Points per edge = 1 with Interfaces/Fault law = slip weakening on edge points .Traction = elastic loading.: the fault needs 2"
  --validate ${CMAKE_CURRENT_SOURCE_DIR}/tpv3-2d-ci.prm --set "Interfaces/Points per edge=1"
  --set "Interfaces/slip weakening/Traction=elastic loading")
bad_input(fault-bad-friction "Static friction = <.*> does not parse: .*Missing parenthesis"
  --validate ${CMAKE_CURRENT_SOURCE_DIR}/tpv3-2d-ci.prm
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
fracas_run(mpi/run-1-rank output-ranks-1 ${FRACAS} ${SMALL} --output output-ranks-1)
fracas_run(mpi/run-2-ranks output-ranks-2 ${MPI2} ${FRACAS} ${SMALL} --output output-ranks-2)
set_tests_properties(mpi/run-2-ranks PROPERTIES PROCESSORS 2)
fracas_check(mpi/same-result-1-and-2-ranks "mpi/run-1-rank;mpi/run-2-ranks" ${CHECK} same-statistics
  --columns kinetic_energy,strain_energy,interface_energy,max_speed --rtol 1e-10
  output-ranks-1 output-ranks-2)

# A damage run is the same bit for bit on 1, 2 and 3 ranks: the fragments
# block (every interface breakable: 1370 fractures, cohesion, friction and
# contact), its fractures.csv and statistics.csv byte-identical. The
# interfaces are ordered canonically (class, Morton key of the edge centre
# on the whole mesh's box, global cell indices), so every cell adds up its
# interfaces' forces in the same order on any partition; before, the local
# order made rank 1's cells differ by 1e-18 in the first step and the
# networks drift apart (slip 3e-5 m apart here, 2119 against 2035 fractures
# on the band-limited case). A damaged copy of the fractures must differ.
set(MPI3 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3 ${MPIEXEC_PREFLAGS})
fracas_run(mpi/damage-1-rank output-damage-ranks-1 ${FRACAS} ${CMAKE_CURRENT_SOURCE_DIR}/damage/fragments.prm
  --output output-damage-ranks-1)
fracas_run(mpi/damage-2-ranks output-damage-ranks-2 ${MPI2} ${FRACAS} ${CMAKE_CURRENT_SOURCE_DIR}/damage/fragments.prm
  --output output-damage-ranks-2)
fracas_run(mpi/damage-3-ranks output-damage-ranks-3 ${MPI3} ${FRACAS} ${CMAKE_CURRENT_SOURCE_DIR}/damage/fragments.prm
  --output output-damage-ranks-3)
set_tests_properties(mpi/damage-2-ranks PROPERTIES PROCESSORS 2)
set_tests_properties(mpi/damage-3-ranks PROPERTIES PROCESSORS 2)
# (The statistics are sums over the ranks, whose order follows the
# partition: their energies agree to 1e-12, not bit for bit.)
foreach(ranks 2 3)
  set(pair "mpi/damage-1-rank;mpi/damage-${ranks}-ranks")
  fracas_check(mpi/damage-fractures-1-and-${ranks}-ranks-identical "${pair}" ${CHECK} same-bytes
    output-damage-ranks-1/fractures.csv output-damage-ranks-${ranks}/fractures.csv)
  fracas_check(mpi/damage-energies-1-and-${ranks}-ranks "${pair}" ${CHECK} same-statistics
    --columns kinetic_energy,strain_energy,interface_energy,breakable_mode_two --rtol 1e-12
    output-damage-ranks-1 output-damage-ranks-${ranks})
endforeach()
fracas_check(mpi/damage-fractures-perturbed-differ mpi/damage-1-rank ${CHECK} expect-failure --pattern "identical"
  -- ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/perturb_output.py output-damage-ranks-1 perturbed-damage-ranks scale-column fractures.csv:slip 1.0000001
  --next ${CHECK} same-bytes output-damage-ranks-1/fractures.csv perturbed-damage-ranks/fractures.csv)

# A NaN in a middle row of the statistics fails the checks that read them
# (std::max-style reductions would keep the other rows' value).
set(PERTURB ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/perturb_output.py)
fracas_check(mpi/same-statistics-fails-on-nan-row mpi/run-1-rank ${CHECK} expect-failure
  --pattern "finite in both runs" -- ${PERTURB} output-ranks-1 perturbed-nan-row nan-row statistics.csv:kinetic_energy
  --next ${CHECK} same-statistics --columns kinetic_energy,max_speed --rtol 1e-10 output-ranks-1 perturbed-nan-row)
fracas_check(mpi/column-bound-fails-on-nan-row mpi/run-1-rank ${CHECK} expect-failure
  --pattern "max_speed: .* rows, 1 not finite" -- ${PERTURB} output-ranks-1 perturbed-nan-speed nan-row
  statistics.csv:max_speed --next ${CHECK} column-bound --columns max_speed --use-max --rtol 1e12 perturbed-nan-speed)

# --- claims ---------------------------------------------------------------------
# Every figure README.md quotes with a `<!-- figure: BENCH/NAME -->` mark is
# the value in benchmarks/BENCH/results/figures.txt, rounded as printed
# (tests/claims_check.py); a README number that differs, or a mark whose
# file or figure is gone, fails. A copy of README.md with one figure changed
# must fail.
set(CLAIMS ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/claims_check.py ${PROJECT_SOURCE_DIR})
fracas_test(docs/readme-figures-match-results ${CLAIMS} ${PROJECT_SOURCE_DIR}/README.md
  ${PROJECT_SOURCE_DIR}/prm/README.md)
fracas_test(docs/changed-readme-figure-fails ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR}/README.md
  -DCOPY=${CMAKE_CURRENT_BINARY_DIR}/README-changed.md -P ${CMAKE_CURRENT_SOURCE_DIR}/change_a_figure.cmake)
fracas_test(docs/changed-readme-figure-check ${CHECK} expect-failure --pattern "says .* is" --
  ${CLAIMS} ${CMAKE_CURRENT_BINARY_DIR}/README-changed.md)
set_tests_properties(docs/changed-readme-figure-fails PROPERTIES FIXTURES_SETUP docs/changed-readme)
set_tests_properties(docs/changed-readme-figure-check PROPERTIES FIXTURES_REQUIRED docs/changed-readme)

# --- output --------------------------------------------------------------------
fracas_test(output/vtu-pvtu-pvd-1-rank ${CHECK} output --dir output-vtu-1 --cells 1444 --steps 6 --ranks 1 --
  ${FRACAS} ${SMALL} --output output-vtu-1)
fracas_test(output/vtu-pvtu-pvd-2-ranks ${CHECK} output --dir output-vtu-2 --cells 1444 --steps 6 --ranks 2 --
  ${MPI2} ${FRACAS} ${SMALL} --output output-vtu-2)
set_tests_properties(output/vtu-pvtu-pvd-2-ranks PROPERTIES PROCESSORS 2)
# Output that survives a kill: SIGTERM (a scheduler's warning) stops the run
# at a step every rank agrees on, with that step's output and the end-of-run
# files, and a message naming the step (exit 143); every file is written to
# a temporary and renamed (CSV rows appended with one write each), so even
# SIGKILL while the run writes at every step leaves only files that parse:
# whole numeric CSV rows of the header's width, PVDs that list only whole
# PVTUs and VTUs. TPV3 at 200 m on 2 ranks (fault, stations, visualization,
# energy) and the fragments block (fractures); truncated copies of the files
# must fail.
fracas_test(output/killed-run-files-parse ${CHECK} killed-run-parses --dir output-killed --steps 20
  --min-files 4 --timeout 300 -- ${MPI2} ${FRACAS} ${CMAKE_CURRENT_SOURCE_DIR}/tpv3-2d-ci.prm
  --set "Mesh/Rectangle/Fault element size=200" --set "Output/Interval=1e-9"
  --set "Postprocessors/List of postprocessors=energy, fault, stations, visualization" --output output-killed)
set_tests_properties(output/killed-run-files-parse PROPERTIES PROCESSORS 2 FIXTURES_SETUP output/killed-run-files-parse)
fracas_test(output/killed-damage-run-files-parse ${CHECK} killed-run-parses --dir output-killed-damage --steps 20
  --min-files 1 --timeout 300 -- ${FRACAS} ${CMAKE_CURRENT_SOURCE_DIR}/damage/fragments.prm --set "Output/Interval=1e-9"
  --set "Postprocessors/List of postprocessors=energy, fractures, visualization" --output output-killed-damage)
fracas_test(output/sigkilled-damage-run-files-parse ${CHECK} killed-run-parses --signal KILL
  --dir output-sigkilled-damage --steps 20 --min-files 1 --timeout 300 -- ${FRACAS}
  ${CMAKE_CURRENT_SOURCE_DIR}/damage/fragments.prm --set "Output/Interval=1e-9"
  --set "Postprocessors/List of postprocessors=energy, fractures, visualization" --output output-sigkilled-damage)
foreach(file stations/stations.csv fault/receivers.csv vtu/solution_00010.1.vtu solution.pvd)
  string(REPLACE "/" "-" tag ${file})
  fracas_check(output/truncated-${tag}-fails-to-parse output/killed-run-files-parse ${CHECK} expect-failure
    --pattern "whole|parses" -- ${PERTURB} output-killed truncated-${tag} truncate ${file}
    --next ${CHECK} outputs-parse truncated-${tag})
endforeach()

# --- checkpoint and restart --------------------------------------------------------
# A run restarted from a checkpoint (HDF5, base/checkpoint.h) in its own output
# directory ends with every output file the same bytes as the run that did not
# stop: TPV3 (fault, stations, energy, VTU) stopped by an earlier End time and
# continued, a damage run (fractures, statistics, the energy budget's
# accumulators) the same way, and one stopped by SIGTERM at a step of its own
# choosing. A checkpoint of another rank count, mesh or parameter set, a
# truncated one and a file that is not one are refused by name.
set(RESTART ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/restart_check.py)
set(RESTART_TPV3 ${MPI2} ${FRACAS} ${CMAKE_CURRENT_SOURCE_DIR}/tpv3-2d-ci.prm
  --set "Mesh/Rectangle/Fault element size=200" --set "Output/Interval=0.5"
  --set "Postprocessors/List of postprocessors=energy, fault, stations, visualization")
set(RESTART_DAMAGE ${MPI2} ${FRACAS} ${CMAKE_CURRENT_SOURCE_DIR}/damage/fragments.prm
  --set "Postprocessors/List of postprocessors=energy, energy budget, fractures, fracture statistics, visualization"
  --set "Postprocessors/fracture statistics/Profile positions=100, 200"
  --set "Postprocessors/fracture statistics/Profile half-width=50")
fracas_test(checkpoint/tpv3-restart-same-bytes ${RESTART} --work restart-tpv3 --interval 3
  --stop-set "Time/End time=5" --min-files 20 -- ${RESTART_TPV3})
fracas_test(checkpoint/damage-restart-same-bytes ${RESTART} --work restart-damage --interval 0.07
  --stop-set "Time/End time=0.11" --min-files 10 -- ${RESTART_DAMAGE})
fracas_test(checkpoint/sigterm-restart-same-bytes ${RESTART} --work restart-sigterm --signal --after 10
  --min-files 10 -- ${RESTART_DAMAGE} --set "Output/Interval=0.02" --set "Time/End time=2")
fracas_test(checkpoint/refused-restarts ${RESTART} --work restart-refused --refusals --interval 3
  --stop-set "Time/End time=4" --changed "Interfaces/slip weakening/Dynamic friction=0.5"
  --other-mesh "Mesh/Rectangle/Fault element size=250" -- ${RESTART_TPV3})
set_tests_properties(checkpoint/tpv3-restart-same-bytes checkpoint/damage-restart-same-bytes
  checkpoint/sigterm-restart-same-bytes checkpoint/refused-restarts PROPERTIES PROCESSORS 2)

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
  fracas_run(mpi/stations-1-rank-${tag} output-stations-1-${tag} ${FRACAS} ${args}
    --output output-stations-1-${tag})
  fracas_run(mpi/stations-2-ranks-${tag} output-stations-2-${tag} ${MPI2} ${FRACAS} ${args}
    --output output-stations-2-${tag})
  set_tests_properties(mpi/stations-2-ranks-${tag} PROPERTIES PROCESSORS 2)
  fracas_check(mpi/same-stations-${tag} "mpi/stations-1-rank-${tag};mpi/stations-2-ranks-${tag}"
    ${CHECK} same-csv --rtol 1e-10
    output-stations-1-${tag}/stations/stations.csv output-stations-2-${tag}/stations/stations.csv)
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
  # The same with the interface dashpot (beta = 3) and a Kelvin-Voigt band
  # added (their work on the cells is in the balance: measured 5e-6 and 2e-5
  # on small.prm).
  fracas_test(waves/energy-balance-${tag}-dashpot-kelvin-voigt ${CMAKE_COMMAND} -DFRACAS=${FRACAS}
    -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${CMAKE_CURRENT_SOURCE_DIR}/check.py
    -DPRM=${WAVES}/energy-balance.prm -DOUT=output-energy-balance-${tag}-dashpot -DCOUPLING=${coupling}
    "-DEXTRA=--set$<SEMICOLON>Interfaces/Dashpot fraction=3$<SEMICOLON>--set$<SEMICOLON>Damping/Kelvin-Voigt time=if(abs(y) < 500, 0.2, 0)"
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
add_executable(laws_test ${CMAKE_CURRENT_SOURCE_DIR}/unit/laws_test.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/unit/state_archive_test.cc)
target_link_libraries(laws_test fracas_plain GTest::gtest GTest::gtest_main)
target_compile_options(laws_test PRIVATE ${FRACAS_WARNING_FLAGS} -O1)
gtest_discover_tests(laws_test TEST_PREFIX "laws/")

# --- main fault: TPV3-2D against SEM2DPACK ------------------------------------------
# The reference is tests/data/tpv3-2d (copied into the repository, see its README).
set(TPV3_REFERENCE ${CMAKE_CURRENT_SOURCE_DIR}/data/tpv3-2d)
set(TPV3_PRM ${CMAKE_CURRENT_SOURCE_DIR}/tpv3-2d-ci.prm)
set(COMPARE ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tpv3_compare.py)
# h = 100 m on the fault, SIPG bulk, split-node fault (one point per fault
# vertex), 2 ranks, ~8 s. Compared over the propagation stretch 1.5 < |x| <
# 15 km. Measured (issue 8): rupture-time RMS interpolated 0.36 / 0.40 %
# (x > 0 / x < 0), t_slip_rate 0.47 / 0.51 %, at the own points 0.35 / 0.40 %,
# zigzag 2.2 / 2.3 ms, symmetry 0.0028 s; stations 3-12 km: slip-rate RMS
# <= 6.5 %, slip RMS <= 2.3 %, peak slip rate -2.1 / +4.1 / +10.1 / +5.4 %.
# Off-fault stations (3, 0.5), (6, 2), (12, 1), (12, 4) km: velocity RMS
# misfit <= 11.0 % of the trace's peak, content above 4 Hz 0.54-7.5 x the
# reference's (this CI mesh grows beyond 1 km from the fault and has no
# damping: high-frequency grid noise near the fault, filtering far from it;
# see benchmarks/accuracy-vs-cost for the damping study).
# The limits are about 20 % above (so that a slip rate 20 % too low fails).
set(TPV3_LIMITS --x-min-km 1.5 --max-rupture-rms 0.48 --max-rate-time-rms 0.62 --max-points-rms 0.48
  --max-zigzag 0.003 --max-symmetry-rms 0.0035 --max-rate-rms 7.8 --max-slip-rms 2.75 --max-peak-rate-error 12
  --offfault --max-offfault-rms 13.2 --max-hf-factor 9.1)
fracas_run(fault/tpv3-2d-run output-tpv3-2d ${MPI2} ${FRACAS} ${TPV3_PRM} --output output-tpv3-2d)
set_tests_properties(fault/tpv3-2d-run PROPERTIES PROCESSORS 2)
fracas_check(fault/tpv3-2d fault/tpv3-2d-run ${COMPARE} output-tpv3-2d ${TPV3_REFERENCE} ${TPV3_LIMITS})

# The comparison fails on a defect: each perturbed copy of the run must make
# it fail with exit code 1 and the named FAIL line (not a crash).
set(PERTURB ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/perturb_output.py output-tpv3-2d)
function(tpv3_must_fail name reason)
  fracas_check(fault/tpv3-2d-fails-${name} fault/tpv3-2d-run ${CHECK} expect-failure --pattern ${reason}
    -- ${ARGN})
endfunction()
tpv3_must_fail(on-arrest-at-13km "t_peak_strength on x>0, reference nodes.*without a value"
  ${PERTURB} perturbed-arrest arrest 13000 --next ${COMPARE} perturbed-arrest ${TPV3_REFERENCE} ${TPV3_LIMITS})
tpv3_must_fail(on-slip-rate-0.8 "peak slip-rate error"
  ${PERTURB} perturbed-rate scale-slip-rate 0.8 --next ${COMPARE} perturbed-rate ${TPV3_REFERENCE} ${TPV3_LIMITS})
tpv3_must_fail(on-missing-offfault-station "missing file .*stations.csv"
  ${PERTURB} perturbed-offfault drop-file stations/stations.csv --next ${COMPARE} perturbed-offfault
  ${TPV3_REFERENCE} ${TPV3_LIMITS})
tpv3_must_fail(on-missing-station "station 9 km: 0 rows"
  ${PERTURB} perturbed-station drop-receiver 9000 --next ${COMPARE} perturbed-station ${TPV3_REFERENCE} ${TPV3_LIMITS})
tpv3_must_fail(on-missing-reference-station "missing file .*station_x09km.csv"
  ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/perturb_output.py ${TPV3_REFERENCE} perturbed-reference
  drop-file station_x09km.csv --next ${COMPARE} output-tpv3-2d perturbed-reference ${TPV3_LIMITS})

# TPV3 at 200 m (no damping), 12 s, on 1 and 2 ranks: the same rupture times
# to 1e-9 s; the energy balance closes (residual measured 7.3e-5, the
# leapfrog's O(dt^2) term at the split-node fault's 3x larger step); the
# frictional work at every point that slid beyond D_c equals the
# slip-weakening integral (measured worst 4.9e-5 over 149 points).
set(TPV3_200 ${TPV3_PRM} --set "Mesh/Rectangle/Fault element size=200"
  --set "Postprocessors/List of postprocessors=fault, energy, energy budget"
  --set "Mesh/Rectangle/S0 half-length=18000" --set "Mesh/Rectangle/S0 half-width=6000")
fracas_run(fault/tpv3-200m-1-rank output-tpv3-200m-1 ${FRACAS} ${TPV3_200} --output output-tpv3-200m-1)
fracas_run(fault/tpv3-200m-2-ranks output-tpv3-200m-2 ${MPI2} ${FRACAS} ${TPV3_200} --output output-tpv3-200m-2)
set_tests_properties(fault/tpv3-200m-2-ranks PROPERTIES PROCESSORS 2)
fracas_check(fault/tpv3-200m-same-rupture-times-1-and-2-ranks "fault/tpv3-200m-1-rank;fault/tpv3-200m-2-ranks"
  ${CHECK} same-csv --atol 1e-9
  output-tpv3-200m-1/fault/rupture_time.csv output-tpv3-200m-2/fault/rupture_time.csv)
fracas_check(fault/energy-balance-with-rupture fault/tpv3-200m-1-rank ${CHECK} column-bound
  --columns energy_balance_residual --abs --use-max --rtol 1e-4 output-tpv3-200m-1)
fracas_check(fault/frictional-work fault/tpv3-200m-2-ranks ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/frictional_work_check.py output-tpv3-200m-2 --static 0.677 --dynamic 0.525
  --critical-slip 0.4 --normal-stress=-120e6 --rtol 0.01 --min-points 140)
# The check itself: it passes a correct law and fails a sign error, an energy source, half the work.
fracas_test(unit/frictional-work-check ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/unit/frictional_work_check_test.py -v)

# Lengths in units of R_0 of the depth model (2 km, S = 1: R_0 = 1194 m), and
# the depth model's figures (sigma0, D_c, R_0, L_c, C_II^p).
fracas_test(fault/depth-model-r0-units ${CHECK} figures --expected ${CMAKE_CURRENT_SOURCE_DIR}/mesh/depth-r0.expected
  --select "^(Mesh:|Mesh check: fault|Interfaces|Initial stress|Depth model)" --rtol 1e-6 --atol 1e-9
  -- ${FRACAS} ${CMAKE_CURRENT_SOURCE_DIR}/depth-r0.prm --output output-depth-r0)

# The paper's nucleation at 2 km, S = 0.7 (h = 0.2 R_0): the weak patch and
# the smooth weak patch (L = 3000 m > the Griffith length 2486 m; as in an
# independent spectral-element run, a patch of that length is marginal: the
# step patch grows slowly and runs away after ~4.5 s) both nucleate and the
# rupture runs away. Both fronts are bracketed at two times within 10 % of
# the positions measured in issue 8 (step: 3820 / 7282 m at 6 / 7 s; smooth:
# 4298 / 8118 m at 4 / 5 s; the fronts move in steps of one element, 239 m),
# and their mean speed over the second before the first bracket, while the
# crack is still a few L_c long, is below c_s = 3333 m/s (measured 1910 /
# 2149 m/s).
set(NUCLEATION_END_weak-patch 7)
set(NUCLEATION_FRONTS_weak-patch "6:3820,7:7282")
set(NUCLEATION_SUBSHEAR_weak-patch "5:6")
set(NUCLEATION_END_smooth-weak-patch 5)
set(NUCLEATION_FRONTS_smooth-weak-patch "4:4298,5:8118")
set(NUCLEATION_SUBSHEAR_smooth-weak-patch "3:4")
foreach(model "weak patch" "smooth weak patch")
  string(REPLACE " " "-" tag ${model})
  fracas_test(fault/nucleation-${tag} ${CMAKE_COMMAND} -DFRACAS=${FRACAS}
    -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${CMAKE_CURRENT_SOURCE_DIR}/check.py
    -DPRM=${CMAKE_CURRENT_SOURCE_DIR}/nucleation-2km-S0.7.prm -DOUT=output-nucleation-${tag}
    "-DCOUPLING=interior penalty"
    "-DEXTRA=--set$<SEMICOLON>Mesh/Rectangle/Fault element size=0.2$<SEMICOLON>--set$<SEMICOLON>Time/End time=${NUCLEATION_END_${tag}}$<SEMICOLON>--set$<SEMICOLON>Output/Interval=0.5$<SEMICOLON>--set$<SEMICOLON>Interfaces/slip weakening/Nucleation/Model=${model}$<SEMICOLON>--set$<SEMICOLON>Interfaces/slip weakening/Nucleation/${model}/Length=3000"
    "-DCHECK_ARGS=front$<SEMICOLON>--at$<SEMICOLON>${NUCLEATION_FRONTS_${tag}}$<SEMICOLON>--rtol$<SEMICOLON>0.1$<SEMICOLON>--below-speed$<SEMICOLON>3333$<SEMICOLON>--over$<SEMICOLON>${NUCLEATION_SUBSHEAR_${tag}}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)
endforeach()

# Progress lines are flushed as they are written: the first reaches a pipe
# (block-buffered, as a log file under nohup is) while the run still goes.
fracas_test(output/progress-lines-flushed ${CHECK} live-progress --timeout 60 --
  ${FRACAS} ${SMALL} --set "Time/End time=1000" --set "Output/Interval=0.5" --output output-progress)

# --- off-fault damage: the cohesive law on breakable interfaces ------------------
# Plates whose interfaces on the line y = 0 are breakable: pulled apart in
# mode I, sheared in mode II under 20 MPa compression, until they break. Exact
# answers: every breakable interface broken, the mode's cohesive work G x the
# broken length (measured 1e-15 relative), in mode II the friction's fracture
# energy 1/2 (f_s - f_d) |sigma_n| D_c x length and the heat f_d |sigma_n| x
# the measured slip (measured 4e-4); the viscous work is reported apart.
set(DAMAGE ${CMAKE_CURRENT_SOURCE_DIR}/damage)
fracas_run(damage/mode-one-plate-run output-mode-one ${FRACAS} ${DAMAGE}/mode-one-plate.prm --output output-mode-one)
fracas_check(damage/mode-one-plate damage/mode-one-plate-run ${CHECK} damage-plate --plate-mode one
  --fracture-energy 1e4 output-mode-one)
fracas_run(damage/mode-two-plate-run output-mode-two ${FRACAS} ${DAMAGE}/mode-two-plate.prm --output output-mode-two)
fracas_check(damage/mode-two-plate damage/mode-two-plate-run ${CHECK} damage-plate --plate-mode two
  --fracture-energy 1e4 --sigma 20e6 --fs 0.6 --fd 0.2 --dc 1e-3 output-mode-two)

# Rate-limited cohesion (Interfaces/cohesive/Damage delay = tau_c = 2 ms):
# the mode I plate's points, read at every output (0.5 ms) from the
# fractures VTU series, never damage faster than (1 - D) / tau_c allows
# (measured: worst excess 4.9e-8 of 1 - D, 1736 point-output pairs, D up to
# 0.9996); the paper's instantaneous law on the same plate breaks points in
# one output and must fail the same check.
set(RATE_LIMIT ${Python3_EXECUTABLE} ${DAMAGE}/rate_limit_check.py)
fracas_run(damage/rate-limited-plate-run output-rate-limited ${FRACAS} ${DAMAGE}/mode-one-plate.prm
  --set "Interfaces/cohesive/Damage delay=0.002" --set "Output/Interval=0.0005" --output output-rate-limited)
fracas_check(damage/rate-limited-plate damage/rate-limited-plate-run ${RATE_LIMIT} output-rate-limited --tau 0.002)
fracas_run(damage/instantaneous-plate-run output-instantaneous ${FRACAS} ${DAMAGE}/mode-one-plate.prm
  --set "Output/Interval=0.0005" --output output-instantaneous)
fracas_check(damage/instantaneous-plate-fails-rate-limit damage/instantaneous-plate-run ${CHECK} expect-failure
  --pattern "D grew faster than" -- ${RATE_LIMIT} output-instantaneous --tau 0.002)

# The 2 km, S = 1.0 case study at low resolution (h = 0.1 R_0, 35 R_0 / c_s,
# damping 0.3, the 4 R_0 band, the Delaunay mesh and vertex jitter 0.25 as in
# the case study; ~4-5 min each on 2 ranks): with damage the fractures are on the extensional side (measured
# share 1.000; bound 0.8), its twin with the cohesion raised to 1e12 Pa
# activates none, and the damage run is slower over 10-20 R_0 on both sides
# (measured 0.870 / 0.846 against 0.897 / 0.898 c_s).
set(LOW_RESOLUTION ${DAMAGE}/low-resolution-2km.prm)
fracas_run(damage/low-resolution-2km-run output-low-resolution-2km ${MPI2} ${FRACAS} ${LOW_RESOLUTION}
  --set "Postprocessors/List of postprocessors=fault, fractures, fracture statistics"
  --output output-low-resolution-2km)
fracas_run(damage/low-resolution-2km-twin-run output-low-resolution-2km-twin ${MPI2} ${FRACAS} ${LOW_RESOLUTION}
  --set "Interfaces/cohesive/Tensile strength=1e12" --set "Interfaces/cohesive/Shear strength=1e12"
  --set "Postprocessors/List of postprocessors=fault, fractures, fracture statistics"
  --output output-low-resolution-2km-twin)
set_tests_properties(damage/low-resolution-2km-run damage/low-resolution-2km-twin-run PROPERTIES PROCESSORS 2)
fracas_check(damage/low-resolution-2km "damage/low-resolution-2km-run;damage/low-resolution-2km-twin-run"
  ${CHECK} damage-case --min-share 0.8 --over 10:20 --r0 1193.8 --cs 3333.33
  output-low-resolution-2km output-low-resolution-2km-twin)
# The case study's S = 0.7 twin (low resolution: the same mesh, damping and
# classes, the cohesion at 1e12 Pa; the S = 0.7 scenes' 1.2 L_c patch; to
# 15 R_0 / c_s) turns supershear before 10 R_0 on both sides.
fracas_run(damage/low-resolution-S0.7-twin-run output-low-resolution-S0.7-twin ${MPI2} ${FRACAS} ${LOW_RESOLUTION}
  --set "Interfaces/cohesive/Tensile strength=1e12" --set "Interfaces/cohesive/Shear strength=1e12"
  --set "Initial stress/depth/S ratio=0.7" --set "Interfaces/slip weakening/Nucleation/weak patch/Length=1.2*Lc"
  --set "Time/End time=15*R0/cs" --set "Postprocessors/List of postprocessors=fault"
  --output output-low-resolution-S0.7-twin)
set_tests_properties(damage/low-resolution-S0.7-twin-run PROPERTIES PROCESSORS 2)
fracas_check(damage/low-resolution-S0.7-twin-supershear damage/low-resolution-S0.7-twin-run
  ${Python3_EXECUTABLE} ${DAMAGE}/transition_check.py ${PROJECT_SOURCE_DIR}/contrib/rupture_velocity.py
  output-low-resolution-S0.7-twin --r0 1193.8 --cs 3333.33 --before 10)

# Mesh dependency: the same case on a second Delaunay mesh (fault element
# size 0.095 R_0, 5 % apart: another topology): type fractions within 0.1,
# orientation histograms within an L1 distance of 0.15, extensional share and
# damage-zone width within 20 %. The width is the along-fault one
# (contrib/damage_zone_width.py): the mean over both tips and 5 <= |x| < 20 R_0
# of the farthest extensional-side fracture per 0.5 R_0 column (60 columns);
# the check also requires the two widths' combined standard error (from each
# run's tip difference) below the tolerance, and at most 15 % of the columns
# within 0.1 R_0 of the band's edge (else the band sets the width). The
# single-column widths at 5, 10, 20 R_0 are printed, not judged: each is one
# sample of an envelope whose two tips differ by factors 2-4.
fracas_run(damage/low-resolution-2km-other-mesh-run output-low-resolution-2km-other-mesh ${MPI2} ${FRACAS}
  ${LOW_RESOLUTION} --set "Mesh/Rectangle/Fault element size=0.095"
  --set "Postprocessors/List of postprocessors=fault, fractures, fracture statistics"
  --output output-low-resolution-2km-other-mesh)
set_tests_properties(damage/low-resolution-2km-other-mesh-run PROPERTIES PROCESSORS 2)
set(MESH_DEPENDENCY ${CHECK} mesh-dependency --rtol 0.2 --atol 0.15 --r0 1193.8 --along 5:20)
fracas_check(damage/mesh-dependency "damage/low-resolution-2km-run;damage/low-resolution-2km-other-mesh-run"
  ${MESH_DEPENDENCY} --band 4775.2 --band-margin 119.4
  output-low-resolution-2km output-low-resolution-2km-other-mesh)
# contrib/damage_zone_width.py (the envelope sampled over a window and both
# tips, the along-fault width, its error, the columns at the band edge) on a
# network with a known envelope.
fracas_test(damage/damage-zone-width-script ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/damage_zone_width_check.py ${PROJECT_SOURCE_DIR}/contrib/damage_zone_width.py)
# A network that outgrows its band (the same case with a 1 R_0 band, to
# 28 R_0 / c_s; ~50 s on 2 ranks; measured 16 of the 36 columns over
# 3-12 R_0 within 0.1 R_0 of the edge) compared with itself, everything
# equal, must fail on the band edge.
fracas_run(damage/band-limited-run output-band-limited ${MPI2} ${FRACAS} ${LOW_RESOLUTION}
  --set "Time/End time=28*R0/cs" --set "Mesh/Rectangle/Band half-width=1"
  --set "Interfaces/Breakable region=abs(y) < 1*R0 & abs(x) < 28*R0"
  --output output-band-limited)
set_tests_properties(damage/band-limited-run PROPERTIES PROCESSORS 2)
fracas_check(damage/mesh-dependency-fails-at-band-edge damage/band-limited-run ${CHECK} expect-failure
  --pattern "columns end within .* of the breakable band's edge" --
  ${MESH_DEPENDENCY} --along 3:12 --band 1193.8 --band-margin 119.4 output-band-limited output-band-limited)

# The energy budget of the band-limited run (V_0 = S_0, 56 x 10 R_0; the
# accounting costs 1.7 x, so it runs on the cheaper run): it closes
# (measured 1.0e-7 relative; bound 1 %); it dissipates off the fault
# (E_G^off / E_G^on = 0.020), its pure-mode broken fractures G x length
# (tensile +0.87 %, 28 fractures; shear +0.040 %, 504; bound 2 %), the mixed-mode ones at least G
# (1.00-1.37 G, 1.145 G in all: the law's D = sqrt(D_I^2 + D_II^2)). (The twin's budget, exactly
# nothing off the fault, is no longer checked: it doubled the twin's cost;
# the TPV3 budget checks E_G^off = E_H^off = 0 without breakable interfaces.)
fracas_check(damage/band-limited-energy-budget damage/band-limited-run ${BUDGET}
  output-band-limited --max-rel-residual 0.01 --positive EG_off,EH_off --cohesive 1e4,1e4)

# The no-damage twin's classes: glue (Breakable law = none, the
# case study's no-damage scenes) and breakable interfaces that cannot break
# (cohesion 1e12 Pa, the damage scene's classes) are the same springs and
# dashpot, so the two twins' rupture times agree to rounding (measured
# 1e-9 s, the file's precision, at 301 points; bound 1e-8 s) and their final
# slip to 1e-6. Softer cohesive springs (elastic loading factor 50 for 100)
# must fail the comparison. h = 0.2 R_0, 12 R_0 / c_s, no bulk damping,
# dashpot beta = 3.
set(TWIN_CLASSES ${LOW_RESOLUTION} --set "Mesh/Rectangle/Fault element size=0.2" --set "Time/End time=12*R0/cs"
  --set "Mesh/Rectangle/Band half-width=2" --set "Interfaces/Breakable region=abs(y) < 2*R0 & abs(x) < 28*R0"
  --set "Postprocessors/List of postprocessors=fault" --set "Damping/Viscous fraction=0"
  --set "Interfaces/Dashpot fraction=3")
set(UNBREAKABLE --set "Interfaces/cohesive/Tensile strength=1e12" --set "Interfaces/cohesive/Shear strength=1e12")
fracas_run(damage/twin-glue-run output-twin-glue ${FRACAS} ${TWIN_CLASSES} --set "Interfaces/Breakable law=none"
  --output output-twin-glue)
fracas_run(damage/twin-unbreakable-run output-twin-unbreakable ${FRACAS} ${TWIN_CLASSES} ${UNBREAKABLE}
  --output output-twin-unbreakable)
fracas_run(damage/twin-unbreakable-soft-run output-twin-unbreakable-soft ${FRACAS} ${TWIN_CLASSES} ${UNBREAKABLE}
  --set "Interfaces/cohesive/Elastic loading factor=50" --output output-twin-unbreakable-soft)
set(TWINS "damage/twin-glue-run;damage/twin-unbreakable-run")
fracas_check(damage/twin-glue-equals-unbreakable-rupture-times "${TWINS}" ${CHECK} same-csv --atol 1e-8
  output-twin-glue/fault/rupture_time.csv output-twin-unbreakable/fault/rupture_time.csv)
fracas_check(damage/twin-glue-equals-unbreakable-slip "${TWINS}" ${CHECK} same-csv --rtol 1e-6
  output-twin-glue/fault/final_slip.csv output-twin-unbreakable/fault/final_slip.csv)
fracas_check(damage/twin-softer-springs-differ "damage/twin-glue-run;damage/twin-unbreakable-soft-run"
  ${CHECK} expect-failure --pattern "all values agree" -- ${CHECK} same-csv --atol 1e-8
  output-twin-glue/fault/rupture_time.csv output-twin-unbreakable-soft/fault/rupture_time.csv)

# Hard cases stay finite (each ~10 s): the low-resolution case at h = 0.2 R_0
# (breakable band 2 R_0) over 20 R_0 / c_s with S = 1.5 and 2.0 and a step nucleation patch (the
# paper's failure case), stiff contact (1000 E / h), dt at 0.99 of the bound,
# 1 point per edge, S = 0.7 (supershear) with damage; and a block where every
# interface breaks (fragments in contact, interpenetration below 5 mm = 1e-4 h;
# measured 0.7 mm). Each prints the largest particle speed and energy residual.
set(HARD ${LOW_RESOLUTION} --set "Mesh/Rectangle/Fault element size=0.2" --set "Time/End time=20*R0/cs"
  --set "Mesh/Rectangle/Band half-width=2" --set "Interfaces/Breakable region=abs(y) < 2*R0 & abs(x) < 28*R0"
  --set "Postprocessors/List of postprocessors=energy, fractures")
function(hard_case name)
  fracas_run(damage/hard-${name}-run output-hard-${name} ${FRACAS} ${ARGN} --output output-hard-${name})
  # 20 R_0 / c_s at 2 km: the run must get there (the guard stops a run whose
  # fields turn non-finite, so its exit code 0 says they stayed finite).
  fracas_check(damage/hard-${name} damage/hard-${name}-run ${CHECK} finite-run --max-speed 100 --rtol 1e-3
    --end-time 7.1628 output-hard-${name})
endfunction()
hard_case(S1.5-step ${HARD} --set "Initial stress/depth/S ratio=1.5")
hard_case(S2.0-step ${HARD} --set "Initial stress/depth/S ratio=2.0")
hard_case(stiff-contact ${HARD} --set "Interfaces/cohesive/Elastic loading factor=1000")
hard_case(cfl-0.99 ${HARD} --set "Time/CFL number=0.99")
hard_case(one-point-per-edge ${HARD} --set "Interfaces/Points per edge=1")
hard_case(S0.7-supershear ${HARD} --set "Initial stress/depth/S ratio=0.7"
  --set "Interfaces/slip weakening/Nucleation/weak patch/Length=1.2*Lc")
fracas_run(damage/hard-fragments-run output-hard-fragments ${FRACAS} ${DAMAGE}/fragments.prm --output output-hard-fragments)
fracas_check(damage/hard-fragments damage/hard-fragments-run ${CHECK} finite-run --end-time 0.2 --max-speed 200
  --rtol 1e-3 --max-interpenetration 5e-3 output-hard-fragments)

# --- the energy budget (postprocessor `energy budget`, energy.csv) --------------
# energy_budget_check.py recomputes the balance from the terms (not from the
# code's residual column) and checks each term against an exact value where
# there is one.
set(BOX ${CMAKE_CURRENT_SOURCE_DIR}/energy/pulse-box.prm)
set(INNER_S0 --set "Mesh/Rectangle/S0 half-length=1000" --set "Mesh/Rectangle/S0 half-width=800")
# A closed box (free sides, uniform sigma0, a velocity pulse), V_0 the whole
# box: residual measured 2.2e-5 of the input (bound 1e-4). Then one effect at
# a time, each adding its term (bound 1e-4 on each; measured): an S_0 inside
# the box, E_R (2.9e-6); damping 0.1, E_viscous (5.8e-6); absorbing sides,
# E_absorbed (4.7e-8); a Ricker point force inside S_0, E_source (4.4e-6).
function(budget_effect name checks)
  fracas_run(energy/${name}-run output-energy-${name} ${FRACAS} ${BOX} ${ARGN} --output output-energy-${name})
  fracas_check(energy/${name} energy/${name}-run ${BUDGET} output-energy-${name} --max-rel-residual 1e-4
    ${checks})
endfunction()
budget_effect(closed-box "--zero;ER,E_absorbed,E_viscous,E_source")
budget_effect(inner-s0 "--positive;ER" ${INNER_S0})
budget_effect(damping "--positive;ER,E_viscous" ${INNER_S0} --set "Damping/Viscous fraction=0.1")
budget_effect(absorbing "--positive;E_absorbed" --set "Boundary conditions/Left=absorbing"
  --set "Boundary conditions/Right=absorbing" --set "Boundary conditions/Top=absorbing"
  --set "Boundary conditions/Bottom=absorbing")
# The point source's E_source is also recomputed from its time function and
# the velocity a station at the source point records every step (the code
# sums F . v at mid-steps; the station's trapezoid differs by O(dt^2)).
budget_effect(point-source "--positive;ER,E_source;--source-work;1e9,1e9,4,0.3" ${INNER_S0}
  --set "Sources/Point force/Enable=true"
  --set "Sources/Point force/x=-300" --set "Sources/Point force/y=200" --set "Sources/Point force/Fx=1e9"
  --set "Sources/Point force/Fy=1e9" --set "Sources/Point force/Peak frequency=4" --set "Sources/Point force/Delay=0.3"
  --set "Postprocessors/List of postprocessors=energy budget, stations" --set "Postprocessors/stations/Points=-300, 200"
  --set "Postprocessors/stations/Every n steps=1")
fracas_check(energy/fails-on-source-work-doubled energy/point-source-run ${CHECK} expect-failure
  --pattern "E_source equals the Ricker" -- ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/perturb_output.py output-energy-point-source perturbed-source
  scale-column energy.csv:E_source 2 --next ${BUDGET} perturbed-source --source-work 1e9,1e9,4,0.3)
# E_K from data the code did not sum: the velocity field of the VTU output
# (float32), the cells of V_0 by centroid, the lumped mass rho A / 3: it must
# equal the EK column at every output time within 1e-5 of its largest value
# (whole box; V_0 = the inner S_0), and a 1 % error in EK must fail.
budget_effect(closed-box-vtu "--kinetic-from-vtu;2670" --set "Postprocessors/List of postprocessors=energy budget, visualization")
budget_effect(inner-s0-vtu "--kinetic-from-vtu;2670;--volume;1000,800" ${INNER_S0}
  --set "Postprocessors/List of postprocessors=energy budget, visualization")
fracas_check(energy/fails-on-kinetic-energy-off-by-1-percent energy/inner-s0-vtu-run ${CHECK} expect-failure
  --pattern "EK equals the VTU" -- ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/perturb_output.py output-energy-inner-s0-vtu perturbed-kinetic
  scale-column energy.csv:EK 1.01 --next ${BUDGET} perturbed-kinetic --kinetic-from-vtu 2670 --volume 1000,800)
# The interface dashpot (Interfaces/Dashpot fraction = 3) on the glue, and on
# intact breakable points (a band of the box breakable at strengths it never
# reaches): E_dashpot > 0, and the balance closes with it (measured 1.7e-6;
# the breakable points give the glue's numbers to 1e-15).
budget_effect(dashpot "--positive;ER,E_dashpot" ${INNER_S0} --set "Interfaces/Dashpot fraction=3")
# SEM2DPACK's Kelvin-Voigt damping (tau = 0.2 of the cells' stable step, in
# a band): its dissipation is E_viscous, and the balance closes with it.
budget_effect(kelvin-voigt "--positive;ER,E_viscous" ${INNER_S0}
  --set "Damping/Kelvin-Voigt time=if(abs(y) < 400, 0.2, 0)")
budget_effect(dashpot-breakable "--positive;ER,E_dashpot" ${INNER_S0} --set "Interfaces/Dashpot fraction=3"
  --set "Interfaces/Breakable law=cohesive" --set "Interfaces/Breakable region=abs(y) < 300"
  --set "Interfaces/cohesive/Shear strength=1e9" --set "Interfaces/cohesive/Static friction=0.6"
  --set "Interfaces/cohesive/Dynamic friction=0.2" --set "Interfaces/cohesive/Critical slip distance=1e-3")
fracas_check(energy/fails-without-dashpot-term energy/dashpot-run ${CHECK} expect-failure
  --pattern "relative residual .* in every row" -- ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/perturb_output.py output-energy-dashpot perturbed-dashpot
  scale-column energy.csv:E_dashpot 0 --next ${BUDGET} perturbed-dashpot --max-rel-residual 1e-4)
# The check fails when a term is missing or has the wrong sign.
fracas_check(energy/fails-without-viscous-term energy/damping-run ${CHECK} expect-failure
  --pattern "relative residual .* in every row" -- ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/perturb_output.py output-energy-damping perturbed-viscous
  scale-column energy.csv:E_viscous 0 --next ${BUDGET} perturbed-viscous --max-rel-residual 1e-4)

# TPV3 at 200 m (the runs above; S_0 = 36 x 12 km around the fault, which is
# locked where S_0 crosses it): the balance closes (measured 2.5e-5 relative,
# bound 1 %; with the nucleation patch's overstress as an input, E_nucleation
# = (tau0_patch - sigma0 . n) x slip); E_G^on = 1/2 (tau_p - tau_r) D_c x the
# length that slid beyond D_c (measured +0.067 %) and E_H^on = tau_r x the
# integral of the final slip (-0.093 %), bounds 2 %, each fault vertex one
# point for both faces (traction at split nodes), so each face pair counts
# once; nothing off the fault. 1 and 2 ranks: the same budget to 1e-10.
set(TPV3_ENERGY --fault-energy --strength-drop 18.24e6 --critical-slip 0.4 --residual-traction 63e6)
fracas_check(fault/tpv3-200m-energy-budget fault/tpv3-200m-1-rank ${BUDGET} output-tpv3-200m-1
  --max-rel-residual 0.01 --positive ER,EG_on,EH_on,E_nucleation --zero EG_off,EH_off,E_viscous ${TPV3_ENERGY})
fracas_check(fault/tpv3-200m-energy-budget-1-and-2-ranks "fault/tpv3-200m-1-rank;fault/tpv3-200m-2-ranks"
  ${BUDGET} output-tpv3-200m-2 --same-as output-tpv3-200m-1 --rtol-same 1e-10)
# ... and fails on the bugs users of rupture codes report: half the fracture
# energy, the heat's sign, a term counted twice on one of the runs.
function(budget_must_fail name pattern run column factor)
  fracas_check(energy/fails-on-${name} "${run}" ${CHECK} expect-failure --pattern ${pattern} --
    ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/perturb_output.py output-tpv3-200m-1 perturbed-${name}
    scale-column energy.csv:${column} ${factor} --next ${BUDGET} perturbed-${name} ${ARGN})
endfunction()
budget_must_fail(half-fracture-energy "EG_on within 2 %" fault/tpv3-200m-1-rank EG_on 0.5 ${TPV3_ENERGY})
budget_must_fail(heat-sign "relative residual .* in every row" fault/tpv3-200m-1-rank EH_on -1 --max-rel-residual 0.01)
budget_must_fail(radiated-twice "every term the same within" "fault/tpv3-200m-1-rank;fault/tpv3-200m-2-ranks"
  ER 2 --same-as output-tpv3-200m-2)
# S_0 across the sliding fault (x = +-10 km): at the crossing vertex the
# split nodes tie copies inside and outside V_0; the tie's and the traction's
# work there crosses S_0 (measured residual 2.2e-6; counting the vertex as
# half inside without it left 7.7e-3, so the bound 1e-4 catches that).
fracas_run(energy/tpv3-s0-across-fault-run output-energy-tpv3-crossing ${FRACAS} ${TPV3_PRM}
  --set "Mesh/Rectangle/Fault element size=200" --set "Postprocessors/List of postprocessors=fault, energy budget"
  --set "Mesh/Rectangle/S0 half-length=10000" --set "Mesh/Rectangle/S0 half-width=6000"
  --output output-energy-tpv3-crossing)
fracas_check(energy/tpv3-s0-across-fault energy/tpv3-s0-across-fault-run ${BUDGET} output-energy-tpv3-crossing
  --max-rel-residual 1e-4 --positive ER,EG_on,EH_on)

# --- interface damping (Interfaces/Dashpot fraction) ----------------------------
# One interface between two triangles, its spring mode (period measured from
# the undamped run's jump, 3.33 ms, 61 samples): at beta = 3 its amplitude
# after 5 periods is below 1 % of the undamped run's first-period amplitude
# (measured 9.3e-4; beta = 1: 0.11, 2: 0.012); undamped it stays (1.03) and
# the same check must fail. A plane S wave packet at 10 cells per wavelength
# keeps its amplitude within 1 % of the undamped run's after 20 wavelengths
# (measured -0.35 %); Munjiza's bulk damping at 0.1 eta_crit loses 98 % and
# must fail the same check.
set(INTERFACES ${CMAKE_CURRENT_SOURCE_DIR}/interfaces)
set(DASHPOT_CHECK ${Python3_EXECUTABLE} ${INTERFACES}/dashpot_check.py)
set(SPRING_MODE ${FRACAS} ${INTERFACES}/spring-mode.prm --set "Mesh/File name=${INTERFACES}/two-cells.msh"
  --set "Time/CFL number=0.05" --set "Time/End time=0.04")
fracas_run(interfaces/spring-mode-undamped-run output-spring-mode-0 ${SPRING_MODE} --output output-spring-mode-0)
fracas_run(interfaces/spring-mode-damped-run output-spring-mode-3 ${SPRING_MODE}
  --set "Interfaces/Dashpot fraction=3" --output output-spring-mode-3)
fracas_check(interfaces/dashpot-damps-spring-mode
  "interfaces/spring-mode-undamped-run;interfaces/spring-mode-damped-run"
  ${DASHPOT_CHECK} spring-mode output-spring-mode-3 --reference output-spring-mode-0 --periods 5 --max-ratio 0.01)
fracas_check(interfaces/undamped-spring-mode-fails interfaces/spring-mode-undamped-run ${CHECK} expect-failure
  --pattern "spring mode's amplitude after .* periods" --
  ${DASHPOT_CHECK} spring-mode output-spring-mode-0 --reference output-spring-mode-0 --periods 5 --max-ratio 0.01)
set(PLANE_S_LONG ${FRACAS} ${INTERFACES}/plane-s-20-wavelengths.prm)
fracas_run(interfaces/plane-s-undamped-run output-plane-s-long-0 ${PLANE_S_LONG} --output output-plane-s-long-0)
fracas_run(interfaces/plane-s-dashpot-run output-plane-s-long-3 ${PLANE_S_LONG}
  --set "Interfaces/Dashpot fraction=3" --output output-plane-s-long-3)
fracas_run(interfaces/plane-s-bulk-damped-run output-plane-s-long-bulk ${PLANE_S_LONG}
  --set "Damping/Viscous fraction=0.1" --output output-plane-s-long-bulk)
fracas_check(interfaces/dashpot-spares-plane-s-wave
  "interfaces/plane-s-undamped-run;interfaces/plane-s-dashpot-run"
  ${DASHPOT_CHECK} plane-wave output-plane-s-long-3 --reference output-plane-s-long-0 --station 0 --max-loss 0.01)
fracas_check(interfaces/bulk-damping-fails-plane-s-wave
  "interfaces/plane-s-undamped-run;interfaces/plane-s-bulk-damped-run" ${CHECK} expect-failure
  --pattern "peak .u_y. within 1 %" --
  ${DASHPOT_CHECK} plane-wave output-plane-s-long-bulk --reference output-plane-s-long-0 --station 0 --max-loss 0.01)

# --- suite time -------------------------------------------------------------------
# The long physics runs (each 2-7 minutes on 2 ranks, together about 20 of
# the suite's minutes) and the checks that read them carry the label `long':
# CI and the README's test command leave them out (`ctest -LE long', about
# 8 minutes on 2 cores); `ctest -L long' or benchmarks/long-tests/run runs
# them, and its results hold their last outcome.
set_tests_properties(
  damage/low-resolution-2km-run damage/low-resolution-2km-twin-run damage/low-resolution-2km
  damage/low-resolution-2km-other-mesh-run damage/mesh-dependency
  damage/band-limited-run damage/mesh-dependency-fails-at-band-edge damage/band-limited-energy-budget
  PROPERTIES LABELS long)

