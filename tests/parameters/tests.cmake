# --- parameters: defaults, every scene validates, bad input ends with a message -------
set(PRM_DIR ${CMAKE_CURRENT_LIST_DIR})
# The defaults print, and the printed file reads back as valid.
fracas_test(parameters/print-defaults
  ${CMAKE_COMMAND} -DFRACAS=${FRACAS} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/defaults.prm
  -P ${CMAKE_CURRENT_LIST_DIR}/print_and_validate.cmake)

# Every scene users run (each .prm under prm/, found when the test runs)
# passes --validate.
fracas_test(parameters/validate-every-scene ${CMAKE_COMMAND} -DFRACAS=${FRACAS}
  -DPRM_DIR=${PROJECT_SOURCE_DIR}/prm -P ${CMAKE_CURRENT_LIST_DIR}/validate_scenes.cmake)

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
  --validate ${SCENES}/tpv3-2d-ci.prm --set "Interfaces/Points per edge=1"
  --set "Interfaces/slip weakening/Traction=elastic loading")
bad_input(fault-bad-friction "Static friction = <.*> does not parse: .*Missing parenthesis"
  --validate ${SCENES}/tpv3-2d-ci.prm
  --set "Interfaces/slip weakening/Static friction=if(abs(x) < 1, 0.6")
# A scene with the glue law's old key (`Coupling', a deprecated alias of
# `Glue law') still validates.
fracas_test(parameters/deprecated-coupling-key ${FRACAS} --validate ${PRM_DIR}/deprecated_coupling_key.prm)
# The scene's constants come from one provider (base::SceneConstants): a name
# defined twice, or a malformed definition, is an error naming both sources.
bad_input(scene-constant-defined-twice "Initial stress/depth: the constant .R0' is already defined by Scene/Constants"
  --validate ${PROJECT_SOURCE_DIR}/prm/case-study/z2km-S1.0-damage.prm --set "Scene/Constants=R0=5")
bad_input(scene-constant-malformed "Scene/Constants: <X1> is not .name = value'"
  --validate ${SMALL} --set "Scene/Constants=X1")
# The extrinsic insertion ties intact edges: it needs the tie glue.
bad_input(extrinsic-needs-the-tie "Insertion = extrinsic ties the intact breakable edges: it needs Interfaces/Glue law = tie"
  ${PROJECT_SOURCE_DIR}/tests/damage/mode-one-plate.prm --set "Interfaces/cohesive/Insertion=extrinsic"
  --set "Time/End time=0")
# Springs too soft for the compliance correction (factor 0.5: their
# compliance exceeds the cells'): refused at set-up, naming the key.
bad_input(correction-of-too-soft-springs "Interfaces/Correct spring compliance: the springs on the edges of a cell"
  ${SMALL} --set "Interfaces/penalty/Penalty factor=0.5" --set "Interfaces/Correct spring compliance=true"
  --set "Time/End time=0")
