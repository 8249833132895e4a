# --- elastodynamic core: plane waves, absorbing boundaries, energy --------------------
set(WAVES ${CMAKE_CURRENT_LIST_DIR})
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
  --set "Interfaces/Glue law=interior penalty")
plane_wave_test(plane-s-interior-penalty plane-s.prm 3464 1.8 last "0.0233423,0.00535769,0.00150239"
  --set "Interfaces/Glue law=interior penalty")
plane_wave_test(plane-p-penalty-1000 plane-p.prm 6000 1.0 first "0.02566,0.0108962,0.00661427"
  --set "Interfaces/penalty/Penalty factor=1000")
plane_wave_test(plane-s-penalty-1000 plane-s.prm 3464 1.0 first "0.0205902,0.00515135,0.00379896"
  --set "Interfaces/penalty/Penalty factor=1000")
# The penalty joint at factor 10 with its compliance corrected (each cell
# stiffened by its half of its edges' springs, Interfaces/Correct spring
# compliance): it converges (order ~1.2-2) instead of stalling at the 5 %
# speed error the uncorrected factor 10 has (0.28 relative error at every h,
# benchmarks/accuracy-of-coupling), at the steps of factor 10.
plane_wave_test(plane-p-penalty-10-corrected plane-p.prm 6000 1.0 first "0.0236814,0.010199,0.00461204"
  --set "Interfaces/penalty/Penalty factor=10" --set "Interfaces/Correct spring compliance=true")
plane_wave_test(plane-s-penalty-10-corrected plane-s.prm 3464 1.0 first "0.0181501,0.00495699,0.00211157"
  --set "Interfaces/penalty/Penalty factor=10" --set "Interfaces/Correct spring compliance=true")
# The glue tied exactly (Glue law = tie: conforming P1 in the bulk, no spring
# compliance, the step of the cells and of the fixed sides' penalty): the
# smallest errors at the finest h (S 0.00072 against SIPG's 0.0015 and factor
# 1000's 0.0038), order ~2 (S: 3.1 on the first pair, 1.6 on the last).
plane_wave_test(plane-p-tie plane-p.prm 6000 1.8 last "0.0215375,0.00629137,0.00163733"
  --set "Interfaces/Glue law=tie")
plane_wave_test(plane-s-tie plane-s.prm 3464 1.8 first "0.018145,0.00217598,0.000716343"
  --set "Interfaces/Glue law=tie")

# Absorbing boundaries: a normally incident plane P pulse leaves < 1 % of its
# energy behind, the cylindrical waves of a point source < 5 % of the largest energy.
foreach(coupling penalty "interior penalty")
  string(REPLACE " " "-" tag ${coupling})
  fracas_test(waves/absorbing-plane-p-${tag} ${CMAKE_COMMAND} -DFRACAS=${FRACAS}
    -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${TOOLS}/check.py
    -DPRM=${WAVES}/absorbing-plane-p.prm -DOUT=output-absorbing-p-${tag} -DCOUPLING=${coupling}
    "-DCHECK_ARGS=column-bound$<SEMICOLON>--columns$<SEMICOLON>total_energy$<SEMICOLON>--reference$<SEMICOLON>total_energy$<SEMICOLON>--rtol$<SEMICOLON>0.01"
    -P ${TOOLS}/run_and_check.cmake)
endforeach()
fracas_test(waves/absorbing-point-source ${CMAKE_COMMAND} -DFRACAS=${FRACAS}
  -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${TOOLS}/check.py
  -DPRM=${WAVES}/absorbing-point-source.prm -DOUT=output-absorbing-point -DCOUPLING=interior\ penalty
  "-DCHECK_ARGS=column-bound$<SEMICOLON>--columns$<SEMICOLON>total_energy$<SEMICOLON>--reference$<SEMICOLON>total_energy$<SEMICOLON>--reference-max$<SEMICOLON>--rtol$<SEMICOLON>0.05"
  -P ${TOOLS}/run_and_check.cmake)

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
    -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${TOOLS}/check.py
    -DPRM=${SMALL} -DOUT=output-energy-${tag} -DCOUPLING=${coupling}
    "-DEXTRA=--set$<SEMICOLON>Time/End time=${end}$<SEMICOLON>--set$<SEMICOLON>Output/Interval=0.05$<SEMICOLON>--set$<SEMICOLON>Postprocessors/List of postprocessors=energy"
    "-DCHECK_ARGS=energy-drift$<SEMICOLON>--steps$<SEMICOLON>10000$<SEMICOLON>--rtol$<SEMICOLON>1e-3"
    -P ${TOOLS}/run_and_check.cmake)
endforeach()

# At rest under a non-zero initial stress: stays at rest.
fracas_test(waves/rest-under-initial-stress ${CMAKE_COMMAND} -DFRACAS=${FRACAS}
  -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${TOOLS}/check.py
  -DPRM=${WAVES}/rest.prm -DOUT=output-rest -DCOUPLING=penalty
  "-DCHECK_ARGS=column-bound$<SEMICOLON>--columns$<SEMICOLON>max_speed$<SEMICOLON>--use-max$<SEMICOLON>--rtol$<SEMICOLON>1e-12"
  -P ${TOOLS}/run_and_check.cmake)

# A run at 0.99 of the stable bound stays finite (2000 steps, energy bounded).
foreach(coupling penalty "interior penalty")
  string(REPLACE " " "-" tag ${coupling})
  set(end ${END_2000_${tag}})
  fracas_test(waves/cfl-0.99-${tag} ${CMAKE_COMMAND} -DFRACAS=${FRACAS}
    -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${TOOLS}/check.py
    -DPRM=${SMALL} -DOUT=output-cfl-${tag} -DCOUPLING=${coupling}
    "-DEXTRA=--set$<SEMICOLON>Time/CFL number=0.99$<SEMICOLON>--set$<SEMICOLON>Time/End time=${end}$<SEMICOLON>--set$<SEMICOLON>Postprocessors/List of postprocessors=energy"
    "-DCHECK_ARGS=energy-drift$<SEMICOLON>--steps$<SEMICOLON>2000$<SEMICOLON>--rtol$<SEMICOLON>1e-2"
    -P ${TOOLS}/run_and_check.cmake)
endforeach()

# Energy balance with damping, absorbing sides and a point force: the
# relative residual stays below 1e-3 (the leapfrog's bounded O(dt^2) term:
# 3e-5 with the penalty step, 6e-4 with the 4x larger SIPG step).
foreach(coupling penalty "interior penalty")
  string(REPLACE " " "-" tag ${coupling})
  fracas_test(waves/energy-balance-${tag} ${CMAKE_COMMAND} -DFRACAS=${FRACAS}
    -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${TOOLS}/check.py
    -DPRM=${WAVES}/energy-balance.prm -DOUT=output-energy-balance-${tag} -DCOUPLING=${coupling}
    "-DCHECK_ARGS=column-bound$<SEMICOLON>--columns$<SEMICOLON>energy_balance_residual$<SEMICOLON>--abs$<SEMICOLON>--use-max$<SEMICOLON>--rtol$<SEMICOLON>1e-3"
    -P ${TOOLS}/run_and_check.cmake)
  # The same with the interface dashpot (beta = 3) and a Kelvin-Voigt band
  # added (their work on the cells is in the balance: measured 5e-6 and 2e-5
  # on small.prm).
  fracas_test(waves/energy-balance-${tag}-dashpot-kelvin-voigt ${CMAKE_COMMAND} -DFRACAS=${FRACAS}
    -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${TOOLS}/check.py
    -DPRM=${WAVES}/energy-balance.prm -DOUT=output-energy-balance-${tag}-dashpot -DCOUPLING=${coupling}
    "-DEXTRA=--set$<SEMICOLON>Interfaces/Dashpot fraction=3$<SEMICOLON>--set$<SEMICOLON>Damping/Kelvin-Voigt time=if(abs(y) < 500, 0.2, 0)"
    "-DCHECK_ARGS=column-bound$<SEMICOLON>--columns$<SEMICOLON>energy_balance_residual$<SEMICOLON>--abs$<SEMICOLON>--use-max$<SEMICOLON>--rtol$<SEMICOLON>1e-3"
    -P ${TOOLS}/run_and_check.cmake)
endforeach()
