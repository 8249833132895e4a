# --- interface damping (Interfaces/Dashpot fraction) ----------------------------------
# One interface between two triangles, its spring mode (period measured from
# the undamped run's jump, 3.33 ms, 61 samples): at beta = 3 its amplitude
# after 5 periods is below 1 % of the undamped run's first-period amplitude
# (measured 9.3e-4; beta = 1: 0.11, 2: 0.012); undamped it stays (1.03) and
# the same check must fail. A plane S wave packet at 10 cells per wavelength
# keeps its amplitude within 1 % of the undamped run's after 20 wavelengths
# (measured -0.35 %); Munjiza's bulk damping at 0.1 eta_crit loses 98 % and
# must fail the same check.
set(INTERFACES ${CMAKE_CURRENT_LIST_DIR})
set(DASHPOT_CHECK ${Python3_EXECUTABLE} ${INTERFACES}/dashpot_check.py)
set(SPRING_MODE ${FRACAS} ${INTERFACES}/spring-mode.prm --set "Mesh/File name=${INTERFACES}/two-cells.msh"
  --set "Time/CFL number=0.05" --set "Time/End time=0.04")
fracas_run(interfaces/spring-mode-undamped-run output-spring-mode-0 ${SPRING_MODE} --output output-spring-mode-0)
fracas_run(interfaces/spring-mode-damped-run output-spring-mode-3 ${SPRING_MODE}
  --set "Interfaces/Dashpot fraction=3" --output output-spring-mode-3)
fracas_check(interfaces/dashpot-damps-spring-mode
  "interfaces/spring-mode-undamped-run;interfaces/spring-mode-damped-run"
  ${DASHPOT_CHECK} spring-mode output-spring-mode-3 --reference output-spring-mode-0 --periods 5 --max-ratio 0.01)
fracas_must_fail(interfaces/undamped-spring-mode-fails interfaces/spring-mode-undamped-run "spring mode's amplitude after .* periods"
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
fracas_must_fail(interfaces/bulk-damping-fails-plane-s-wave "interfaces/plane-s-undamped-run;interfaces/plane-s-bulk-damped-run" "peak .u_y. within 1 %"
  ${DASHPOT_CHECK} plane-wave output-plane-s-long-bulk --reference output-plane-s-long-0 --station 0 --max-loss 0.01)

# The capped spring (source/interfaces/capped_spring.cc, the worked example of
# a law in one file): the mode I plate with it as the breakable law runs to
# its end with finite fields and a closed energy balance (no dissipation);
# the fracture output, which reads the damage it does not provide, is
# refused at --validate with the field named.
set(CAPPED --set "Interfaces/Breakable law=capped spring")
fracas_run(interfaces/capped-spring-plate-run output-capped-spring ${FRACAS}
  ${CMAKE_CURRENT_SOURCE_DIR}/damage/mode-one-plate.prm ${CAPPED}
  --set "Postprocessors/List of postprocessors=energy" --output output-capped-spring)
fracas_check(interfaces/capped-spring-plate interfaces/capped-spring-plate-run ${CHECK} finite-run
  --max-speed 100 --rtol 1e-3 --end-time 0.03 output-capped-spring)
fracas_test(interfaces/capped-spring-refused-by-fractures ${CHECK} expect-error
  --pattern "`fractures' needs the field `damage' of Interfaces/Breakable law = capped spring"
  -- ${FRACAS} --validate ${CMAKE_CURRENT_SOURCE_DIR}/damage/mode-one-plate.prm ${CAPPED})
