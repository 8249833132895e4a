# --- the energy budget (postprocessor `energy budget`, energy.csv) --------------------
# energy_budget_check.py recomputes the balance from the terms (not from the
# code's residual column) and checks each term against an exact value where
# there is one.
set(BOX ${CMAKE_CURRENT_LIST_DIR}/pulse-box.prm)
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
# The glue tied (Glue law = tie): the S_0 work through tied edges is the tie
# force on the inside copies (NodeTies::inside_tie_force). At CFL 0.1 the
# residual is 4.5e-5 (measured). At the default CFL the tie's step is 13 x the
# penalty's, and the leapfrog's O(dt^2) residual grows with it: 2.9e-3 with
# S_0, 9.2e-3 in the closed box without it (4.1e-4 at CFL 0.3: the square
# of the step).
budget_effect(tie-inner-s0 "--positive;ER" ${INNER_S0} --set "Interfaces/Glue law=tie"
  --set "Time/CFL number=0.1")
# The same on 2 ranks (S_0 edges between two ghosts share their vertex's tie
# force too): measured 4.5e-5, as on one rank.
fracas_run(energy/tie-inner-s0-2-ranks-run output-energy-tie-inner-s0-2 ${MPI2} ${FRACAS} ${BOX} ${INNER_S0}
  --set "Interfaces/Glue law=tie" --set "Time/CFL number=0.1" --output output-energy-tie-inner-s0-2)
set_tests_properties(energy/tie-inner-s0-2-ranks-run PROPERTIES PROCESSORS 2)
fracas_check(energy/tie-inner-s0-2-ranks energy/tie-inner-s0-2-ranks-run ${BUDGET} output-energy-tie-inner-s0-2
  --max-rel-residual 1e-4 --positive ER)
# The extrinsic insertion (every edge breakable, tied until its cells'
# stress reaches the strength; a pulse breaks about 1170 edges): the S_0
# edges of the breakable class are tied too, and the work through them is
# their share of the tie force as for the glue (core::TieSurface). Measured
# 5.8e-6 on 1 rank, 4.9e-6 on 2; with the breakable S_0 edges' traction
# left out (before session 17) 1.6.
set(EXTRINSIC_BOX ${INNER_S0} --set "Interfaces/Glue law=tie" --set "Time/CFL number=0.1"
  --set "Interfaces/Breakable law=cohesive" --set "Interfaces/Breakable region=1"
  --set "Interfaces/cohesive/Insertion=extrinsic" --set "Interfaces/cohesive/Shear strength=19e6"
  --set "Interfaces/cohesive/Critical slip distance=0.01" --set "Interfaces/cohesive/Static friction=0.1"
  --set "Interfaces/cohesive/Dynamic friction=0.05")
budget_effect(extrinsic-inner-s0 "--positive;EG_off" ${EXTRINSIC_BOX})
fracas_run(energy/extrinsic-inner-s0-2-ranks-run output-energy-extrinsic-inner-s0-2 ${MPI2} ${FRACAS} ${BOX}
  ${EXTRINSIC_BOX} --output output-energy-extrinsic-inner-s0-2)
set_tests_properties(energy/extrinsic-inner-s0-2-ranks-run PROPERTIES PROCESSORS 2)
fracas_check(energy/extrinsic-inner-s0-2-ranks energy/extrinsic-inner-s0-2-ranks-run ${BUDGET}
  output-energy-extrinsic-inner-s0-2 --max-rel-residual 1e-4 --positive EG_off)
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
fracas_must_fail(energy/fails-on-source-work-doubled energy/point-source-run "E_source equals the Ricker" ${Python3_EXECUTABLE}
  ${TOOLS}/perturb_output.py output-energy-point-source perturbed-source
  scale-column energy.csv:E_source 2 --next ${BUDGET} perturbed-source --source-work 1e9,1e9,4,0.3)
# E_K from data the code did not sum: the velocity field of the VTU output
# (float32), the cells of V_0 by centroid, the lumped mass rho A / 3: it must
# equal the EK column at every output time within 1e-5 of its largest value
# (whole box; V_0 = the inner S_0), and a 1 % error in EK must fail.
budget_effect(closed-box-vtu "--kinetic-from-vtu;2670" --set "Postprocessors/List of postprocessors=energy budget, visualization")
budget_effect(inner-s0-vtu "--kinetic-from-vtu;2670;--volume;1000,800" ${INNER_S0}
  --set "Postprocessors/List of postprocessors=energy budget, visualization")
fracas_must_fail(energy/fails-on-kinetic-energy-off-by-1-percent energy/inner-s0-vtu-run "EK equals the VTU" ${Python3_EXECUTABLE}
  ${TOOLS}/perturb_output.py output-energy-inner-s0-vtu perturbed-kinetic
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
fracas_must_fail(energy/fails-without-dashpot-term energy/dashpot-run "relative residual .* in every row" ${Python3_EXECUTABLE}
  ${TOOLS}/perturb_output.py output-energy-dashpot perturbed-dashpot
  scale-column energy.csv:E_dashpot 0 --next ${BUDGET} perturbed-dashpot --max-rel-residual 1e-4)
# The check fails when a term is missing or has the wrong sign.
fracas_must_fail(energy/fails-without-viscous-term energy/damping-run "relative residual .* in every row" ${Python3_EXECUTABLE}
  ${TOOLS}/perturb_output.py output-energy-damping perturbed-viscous
  scale-column energy.csv:E_viscous 0 --next ${BUDGET} perturbed-viscous --max-rel-residual 1e-4)

# ... and fails on the bugs users of rupture codes report: half the fracture
# energy, the heat's sign, a term counted twice on one of the runs.
function(budget_must_fail name pattern run column factor)
  fracas_must_fail(energy/fails-on-${name} "${run}" ${pattern}
    ${PERTURB} output-tpv3-200m-1 perturbed-${name}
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
