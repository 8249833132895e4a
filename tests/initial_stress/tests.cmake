# --- initial stress as a field: sigma0 that varies along the fault ----------------------
# TPV3 at 200 m with sigma_xy0 = 70 MPa on |x| <= 6 km, falling linearly to
# 50 MPa at 8 km (below tau_r = f_d 120 MPa = 63 MPa from 6.7 km), 50 beyond:
# the rupture must stop between x1 = 6.7 km (the end of the positive stress
# drop) and a0 = 8.84 km (the static stress intensity of the crack is zero
# there; arrest_check.py computes it from the profile). Measured: slip >= D_c
# out to 7.8 km on both sides; the energy budget (with sigma0 per point)
# closes to 1.2e-5. The `file' model on a 2 km grid of the same piecewise
# linear profile gives the same rupture times (worst difference 0 s) and
# final slip (3e-17).
set(ARREST ${TPV3_PRM} --set "Mesh/Rectangle/Fault element size=200"
  --set "Postprocessors/List of postprocessors=fault, energy budget"
  --set "Mesh/Rectangle/S0 half-length=18000" --set "Mesh/Rectangle/S0 half-width=6000"
  --set "Time/End time=10")
set(ARREST_KNOTS "0:81.6e6,1500:81.6e6,1500:70e6,6000:70e6,8000:50e6,40000:50e6")
set(ARREST_CHECK ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/arrest_check.py)
fracas_run(initial_stress/arrest-function-run output-arrest-function ${FRACAS} ${ARREST}
  --set "Initial stress/Model=function" --set "Initial stress/function/sigma_xx=-120e6"
  --set "Initial stress/function/sigma_yy=-120e6"
  --set "Initial stress/function/sigma_xy=70e6 - 10e6 * min(max(abs(x) - X1, 0), 2000) / 1000"
  --set "Scene/Constants=X1=6000" --output output-arrest-function)
fracas_check(initial_stress/arrest-within-static-bound initial_stress/arrest-function-run ${ARREST_CHECK}
  output-arrest-function --knots ${ARREST_KNOTS} --residual 63e6 --dc 0.4)
fracas_check(initial_stress/arrest-energy-budget initial_stress/arrest-function-run ${BUDGET}
  output-arrest-function --max-rel-residual 1e-4 --positive ER,EG_on,EH_on)
# The check fails on the uniform TPV3 (the rupture runs to the barrier at 15 km;
# slip >= D_c out to 14.8 km).
fracas_must_fail(initial_stress/arrest-check-fails-on-uniform-stress fault/tpv3-200m-1-rank
  "right: slip >= D_c out to 14800 m" ${ARREST_CHECK} output-tpv3-200m-1 --knots ${ARREST_KNOTS}
  --residual 63e6 --dc 0.4)
fracas_run(initial_stress/arrest-file-run output-arrest-file ${FRACAS} ${ARREST}
  --set "Initial stress/Model=file"
  --set "Initial stress/file/File name=${CMAKE_CURRENT_LIST_DIR}/taper-grid.txt" --output output-arrest-file)
fracas_check(initial_stress/file-equals-function "initial_stress/arrest-function-run;initial_stress/arrest-file-run"
  ${CHECK} same-csv --atol 1e-9 output-arrest-function/fault/rupture_time.csv output-arrest-file/fault/rupture_time.csv)
# Bad input ends with a message naming the parameter.
fracas_test(initial_stress/bad-expression ${CHECK} expect-error
  --pattern "Initial stress/function/sigma_xy = <70e6 \\* q> does not parse" -- ${FRACAS} --validate ${TPV3_PRM}
  --set "Initial stress/Model=function" --set "Initial stress/function/sigma_xy=70e6 * q")
fracas_test(initial_stress/missing-file ${CHECK} expect-error
  --pattern "Initial stress/file/File name = no-such-grid.txt: cannot be read" -- ${FRACAS} --validate ${TPV3_PRM}
  --set "Initial stress/Model=file" --set "Initial stress/file/File name=no-such-grid.txt")
fracas_test(initial_stress/not-a-grid ${CHECK} expect-error
  --pattern "Initial stress/file/File name = .*: 3 points are not a full grid of the 2 x and 2 y values" -- ${FRACAS}
  --validate ${TPV3_PRM} --set "Initial stress/Model=file"
  --set "Initial stress/file/File name=${CMAKE_CURRENT_LIST_DIR}/not-a-grid.txt")
