# --- off-fault damage: the cohesive law on breakable interfaces -----------------------
# Plates whose interfaces on the line y = 0 are breakable: pulled apart in
# mode I, sheared in mode II under 20 MPa compression, until they break. Exact
# answers: every breakable interface broken, the mode's cohesive work G x the
# broken length (measured 1e-15 relative), in mode II the friction's fracture
# energy 1/2 (f_s - f_d) |sigma_n| D_c x length and the heat f_d |sigma_n| x
# the measured slip (measured 4e-4); the viscous work is reported apart.
set(DAMAGE ${CMAKE_CURRENT_LIST_DIR})
fracas_run(damage/mode-one-plate-run output-mode-one ${FRACAS} ${DAMAGE}/mode-one-plate.prm --output output-mode-one)
fracas_check(damage/mode-one-plate damage/mode-one-plate-run ${CHECK} damage-plate --plate-mode one
  --fracture-energy 1e4 output-mode-one)
# The same plate with the law inserted at the peak (Insertion = extrinsic:
# intact edges tied until the mean cell stress reaches C_I^p): every edge
# breaks, the mode I work is G_IC x length, and nothing else works on the
# interfaces (the intrinsic law adds its loading's 4/3 C_I^p^2 / k_n, 4 %).
set(EXTRINSIC --set "Interfaces/Glue law=tie" --set "Interfaces/cohesive/Insertion=extrinsic")
fracas_run(damage/mode-one-plate-extrinsic-run output-mode-one-extrinsic ${FRACAS} ${DAMAGE}/mode-one-plate.prm
  ${EXTRINSIC} --output output-mode-one-extrinsic)
fracas_check(damage/mode-one-plate-extrinsic damage/mode-one-plate-extrinsic-run ${CHECK} damage-plate
  --plate-mode one --fracture-energy 1e4 --extrinsic output-mode-one-extrinsic)
# On 2 ranks (the released edges shared with the ranks that ghost them).
fracas_run(damage/mode-one-plate-extrinsic-2-ranks-run output-mode-one-extrinsic-2 ${MPI2} ${FRACAS}
  ${DAMAGE}/mode-one-plate.prm ${EXTRINSIC} --output output-mode-one-extrinsic-2)
set_tests_properties(damage/mode-one-plate-extrinsic-2-ranks-run PROPERTIES PROCESSORS 2)
fracas_check(damage/mode-one-plate-extrinsic-2-ranks damage/mode-one-plate-extrinsic-2-ranks-run ${CHECK}
  damage-plate --plate-mode one --fracture-energy 1e4 --extrinsic output-mode-one-extrinsic-2)
# ... and the check can fail: the intrinsic plate's loading energy.
fracas_must_fail(damage/mode-one-plate-intrinsic-has-loading-energy damage/mode-one-plate-run
  "no loading energy" ${CHECK} damage-plate --plate-mode one --fracture-energy 1e4 --extrinsic output-mode-one)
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
fracas_must_fail(damage/instantaneous-plate-fails-rate-limit damage/instantaneous-plate-run "D grew faster than" ${RATE_LIMIT} output-instantaneous --tau 0.002)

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
# The same on the case study's own scene and numerics
# (prm/case-study/z2km-S0.7-no-damage.prm: h = 0.1 R_0, the 4 R_0 band's
# mesh, the interface dashpot beta = 3, no bulk damping), to 16 R_0 / c_s
# (the front reaches 5 R_0 at 12 R_0 / c_s; about 3 minutes on 2 ranks;
# label long). Measured on the full scene: 5.1 / 4.9 R_0
# (benchmarks/case-study-scenes); SEM2DPACK 5.5 R_0.
fracas_run(damage/case-study-S0.7-twin-run output-case-study-S0.7-twin ${MPI2} ${FRACAS}
  ${PROJECT_SOURCE_DIR}/prm/case-study/z2km-S0.7-no-damage.prm --set "Time/End time=16*R0/cs"
  --set "Postprocessors/List of postprocessors=fault" --output output-case-study-S0.7-twin)
set_tests_properties(damage/case-study-S0.7-twin-run PROPERTIES PROCESSORS 2)
fracas_check(damage/case-study-S0.7-twin-supershear damage/case-study-S0.7-twin-run
  ${Python3_EXECUTABLE} ${DAMAGE}/transition_check.py ${PROJECT_SOURCE_DIR}/contrib/rupture_velocity.py
  output-case-study-S0.7-twin --r0 1193.8 --cs 3333.33 --before 10)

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
  ${CMAKE_CURRENT_LIST_DIR}/damage_zone_width_check.py ${PROJECT_SOURCE_DIR}/contrib/damage_zone_width.py)
# A network that outgrows its band (the same case with a 1 R_0 band, to
# 28 R_0 / c_s; ~50 s on 2 ranks; measured 16 of the 36 columns over
# 3-12 R_0 within 0.1 R_0 of the edge) compared with itself, everything
# equal, must fail on the band edge.
fracas_run(damage/band-limited-run output-band-limited ${MPI2} ${FRACAS} ${LOW_RESOLUTION}
  --set "Time/End time=28*R0/cs" --set "Mesh/Rectangle/Band half-width=1"
  --set "Interfaces/Breakable region=abs(y) < 1*R0 & abs(x) < 28*R0"
  --output output-band-limited)
set_tests_properties(damage/band-limited-run PROPERTIES PROCESSORS 2)
# The extrinsic insertion's population does not depend on the failed edges'
# factor: 10 and 30 (no dashpot; ~2 and ~1 min on 2 ranks) within the
# mesh-dependency criteria and with fracture lengths within 15 % (measured
# 3.10e5 / 2.98e5 m, widths 1.149 / 1.089 R_0, tensile 0.538 / 0.464). The
# intrinsic law at factors 30 and 100 (the same scene and glue, by hand)
# fails it: fracture lengths 9.34e5 / 1.67e6 m, more than half the columns
# at the band's edge, orientations 0.19 apart
# (benchmarks/step-options/results/extrinsic.txt).
set(EXTRINSIC_LOW ${MPI2} ${FRACAS} ${LOW_RESOLUTION} --set "Damping/Viscous fraction=0"
  --set "Interfaces/Dashpot fraction=0" --set "Interfaces/cohesive/Damage delay=0.005*R0/cs" ${EXTRINSIC}
  --set "Postprocessors/List of postprocessors=fault, fractures, fracture statistics")
foreach(factor 10 30)
  fracas_run(damage/extrinsic-factor-${factor}-run output-extrinsic-${factor} ${EXTRINSIC_LOW}
    --set "Interfaces/cohesive/Elastic loading factor=${factor}" --output output-extrinsic-${factor})
  set_tests_properties(damage/extrinsic-factor-${factor}-run PROPERTIES PROCESSORS 2 LABELS long)
endforeach()
fracas_check(damage/extrinsic-factor-independence "damage/extrinsic-factor-10-run;damage/extrinsic-factor-30-run"
  ${MESH_DEPENDENCY} --length-rtol 0.15 --band 4775.2 --band-margin 119.4 output-extrinsic-10 output-extrinsic-30)
set_tests_properties(damage/extrinsic-factor-independence PROPERTIES LABELS long)
fracas_must_fail(damage/mesh-dependency-fails-at-band-edge damage/band-limited-run "columns end within .* of the breakable band's edge"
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
fracas_must_fail(damage/twin-softer-springs-differ "damage/twin-glue-run;damage/twin-unbreakable-soft-run" "all values agree" ${CHECK} same-csv --atol 1e-8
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
fracas_run(damage/hard-fragments-run output-hard-fragments ${FRACAS} ${FRAGMENTS} --output output-hard-fragments)
fracas_check(damage/hard-fragments damage/hard-fragments-run ${CHECK} finite-run --end-time 0.2 --max-speed 200
  --rtol 1e-3 --max-interpenetration 5e-3 output-hard-fragments)

# The long runs and their checks (label `long', left out of CI: see
# tests/CMakeLists.txt).
set_tests_properties(
  damage/low-resolution-2km-run damage/low-resolution-2km-twin-run damage/low-resolution-2km
  damage/low-resolution-2km-other-mesh-run damage/mesh-dependency
  damage/band-limited-run damage/mesh-dependency-fails-at-band-edge damage/band-limited-energy-budget
  damage/case-study-S0.7-twin-run damage/case-study-S0.7-twin-supershear
  PROPERTIES LABELS long)
