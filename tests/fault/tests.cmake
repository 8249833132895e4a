# --- main fault: TPV3-2D against SEM2DPACK, its energy budget, nucleation -------------
# The reference is tests/data/tpv3-2d (copied into the repository, see its README).
set(TPV3_REFERENCE ${CMAKE_CURRENT_SOURCE_DIR}/data/tpv3-2d)
set(TPV3_PRM ${SCENES}/tpv3-2d-ci.prm)
set(COMPARE ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/tpv3_compare.py)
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

# The same scene with the glue tied exactly (Glue law = tie, 1 rank): the
# stiff limit of the penalty joint at the cells' own step, 1796 steps instead
# of the penalty's 23317 at factor 100 (dt 6.7 ms against 0.51 ms), < 1 s.
# Measured (session 14): rupture-time RMS 0.74 / 0.66 % interpolated and at
# the own points (the conforming limit ruptures early at this h, as factor
# 1000 does: 0.64 %; 0.42 % at 50 m), t_slip_rate 0.41 / 0.35 %, zigzag 2.4 /
# 2.6 ms, symmetry 0.0039 s; stations: slip-rate RMS <= 8.9 %, slip RMS <=
# 2.7 %, peak slip rate -8.0 to -16.6 % (sampled every 6.7 ms); off-fault
# velocity RMS <= 11.0 %, content above 4 Hz 0.084-8.3 x the reference's
# (the conforming mesh filters it at (12, 4) km, where this CI mesh is
# coarse). Limits about 20 % above.
set(TPV3_TIE_LIMITS --x-min-km 1.5 --max-rupture-rms 0.88 --max-rate-time-rms 0.5 --max-points-rms 0.88
  --max-zigzag 0.0031 --max-symmetry-rms 0.0047 --max-rate-rms 10.7 --max-slip-rms 3.2 --max-peak-rate-error 20
  --offfault --max-offfault-rms 13.2 --max-hf-factor 14.2)
fracas_run(fault/tpv3-2d-tie-run output-tpv3-2d-tie ${FRACAS} ${TPV3_PRM} --set "Interfaces/Glue law=tie"
  --output output-tpv3-2d-tie)
fracas_check(fault/tpv3-2d-tie fault/tpv3-2d-tie-run ${COMPARE} output-tpv3-2d-tie ${TPV3_REFERENCE}
  ${TPV3_TIE_LIMITS})
# The same on 2 ranks (vertex ghosts, the raw forces exchanged before the
# tie, clusters summed in global order): the same rupture times as 1 rank
# (measured: identical; the slip rates agree to 1.4e-10 of their largest).
fracas_run(fault/tpv3-2d-tie-2-ranks-run output-tpv3-2d-tie-2 ${MPI2} ${FRACAS} ${TPV3_PRM}
  --set "Interfaces/Glue law=tie" --output output-tpv3-2d-tie-2)
set_tests_properties(fault/tpv3-2d-tie-2-ranks-run PROPERTIES PROCESSORS 2)
fracas_check(fault/tpv3-2d-tie-2-ranks fault/tpv3-2d-tie-2-ranks-run ${COMPARE} output-tpv3-2d-tie-2
  ${TPV3_REFERENCE} ${TPV3_TIE_LIMITS})
fracas_check(fault/tpv3-2d-tie-same-rupture-times-1-and-2-ranks "fault/tpv3-2d-tie-run;fault/tpv3-2d-tie-2-ranks-run"
  ${CHECK} same-csv --atol 1e-9
  output-tpv3-2d-tie/fault/rupture_time.csv output-tpv3-2d-tie-2/fault/rupture_time.csv)

# The comparison fails on a defect: each perturbed copy of the run must make
# it fail with exit code 1 and the named FAIL line (not a crash).
set(TPV3_PERTURB ${PERTURB} output-tpv3-2d)
function(tpv3_must_fail name reason)
  fracas_must_fail(fault/tpv3-2d-fails-${name} fault/tpv3-2d-run ${reason} ${ARGN})
endfunction()
tpv3_must_fail(on-arrest-at-13km "t_peak_strength on x>0, reference nodes.*without a value"
  ${TPV3_PERTURB} perturbed-arrest arrest 13000 --next ${COMPARE} perturbed-arrest ${TPV3_REFERENCE} ${TPV3_LIMITS})
tpv3_must_fail(on-slip-rate-0.8 "peak slip-rate error"
  ${TPV3_PERTURB} perturbed-rate scale-slip-rate 0.8 --next ${COMPARE} perturbed-rate ${TPV3_REFERENCE} ${TPV3_LIMITS})
tpv3_must_fail(on-missing-offfault-station "missing file .*stations.csv"
  ${TPV3_PERTURB} perturbed-offfault drop-file stations/stations.csv --next ${COMPARE} perturbed-offfault
  ${TPV3_REFERENCE} ${TPV3_LIMITS})
tpv3_must_fail(on-missing-station "station 9 km: 0 rows"
  ${TPV3_PERTURB} perturbed-station drop-receiver 9000 --next ${COMPARE} perturbed-station ${TPV3_REFERENCE} ${TPV3_LIMITS})
tpv3_must_fail(on-missing-reference-station "missing file .*station_x09km.csv"
  ${PERTURB} ${TPV3_REFERENCE} perturbed-reference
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
# 3 and 4 ranks (oversubscribed on 2 cores) give the same rupture times as
# 1 rank to 1e-9 s (measured: identical).
foreach(n 3 4)
  fracas_run(fault/tpv3-200m-${n}-ranks output-tpv3-200m-${n} ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${n}
    ${MPIEXEC_PREFLAGS} ${FRACAS} ${TPV3_200} --output output-tpv3-200m-${n})
  set_tests_properties(fault/tpv3-200m-${n}-ranks PROPERTIES PROCESSORS 2)
  fracas_check(fault/tpv3-200m-same-rupture-times-1-and-${n}-ranks "fault/tpv3-200m-1-rank;fault/tpv3-200m-${n}-ranks"
    ${CHECK} same-csv --atol 1e-9
    output-tpv3-200m-1/fault/rupture_time.csv output-tpv3-200m-${n}/fault/rupture_time.csv)
endforeach()
fracas_check(fault/energy-balance-with-rupture fault/tpv3-200m-1-rank ${CHECK} column-bound
  --columns energy_balance_residual --abs --use-max --rtol 1e-4 output-tpv3-200m-1)
fracas_check(fault/frictional-work fault/tpv3-200m-2-ranks ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_LIST_DIR}/frictional_work_check.py output-tpv3-200m-2 --static 0.677 --dynamic 0.525
  --critical-slip 0.4 --normal-stress=-120e6 --rtol 0.01 --min-points 140)

# Lengths in units of R_0 of the depth model (2 km, S = 1: R_0 = 1194 m), and
# the depth model's figures (sigma0, D_c, R_0, L_c, C_II^p).
fracas_test(fault/depth-model-r0-units ${CHECK} figures --expected ${CMAKE_CURRENT_LIST_DIR}/depth-r0.expected
  --select "^(Mesh:|Mesh check: fault|Interfaces|Initial stress|Depth model)" --rtol 1e-6 --atol 1e-9
  -- ${FRACAS} ${CMAKE_CURRENT_LIST_DIR}/depth-r0.prm --output output-depth-r0)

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
    -DCHECK=${Python3_EXECUTABLE}$<SEMICOLON>${TOOLS}/check.py
    -DPRM=${CMAKE_CURRENT_LIST_DIR}/nucleation-2km-S0.7.prm -DOUT=output-nucleation-${tag}
    "-DCOUPLING=interior penalty"
    "-DEXTRA=--set$<SEMICOLON>Mesh/Rectangle/Fault element size=0.2$<SEMICOLON>--set$<SEMICOLON>Time/End time=${NUCLEATION_END_${tag}}$<SEMICOLON>--set$<SEMICOLON>Output/Interval=0.5$<SEMICOLON>--set$<SEMICOLON>Interfaces/slip weakening/Nucleation/Model=${model}$<SEMICOLON>--set$<SEMICOLON>Interfaces/slip weakening/Nucleation/${model}/Length=3000"
    "-DCHECK_ARGS=front$<SEMICOLON>--at$<SEMICOLON>${NUCLEATION_FRONTS_${tag}}$<SEMICOLON>--rtol$<SEMICOLON>0.1$<SEMICOLON>--below-speed$<SEMICOLON>3333$<SEMICOLON>--over$<SEMICOLON>${NUCLEATION_SUBSHEAR_${tag}}"
    -P ${TOOLS}/run_and_check.cmake)
endforeach()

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
