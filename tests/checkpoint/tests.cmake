# --- checkpoint and restart -----------------------------------------------------------
# A run restarted from a checkpoint (HDF5, base/checkpoint.h) in its own output
# directory ends with every output file the same bytes as the run that did not
# stop: TPV3 (fault, stations, energy, VTU) stopped by an earlier End time and
# continued, a damage run (fractures, statistics, the energy budget's
# accumulators) the same way, and one stopped by SIGTERM at a step of its own
# choosing. A checkpoint of another rank count, mesh or parameter set, a
# truncated one and a file that is not one are refused by name.
set(RESTART ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/restart_check.py)
set(RESTART_TPV3 ${MPI2} ${FRACAS} ${SCENES}/tpv3-2d-ci.prm
  --set "Mesh/Rectangle/Fault element size=200" --set "Output/Interval=0.5"
  --set "Postprocessors/List of postprocessors=energy, fault, stations, visualization")
set(RESTART_DAMAGE ${MPI2} ${FRACAS} ${FRAGMENTS}
  --set "Postprocessors/List of postprocessors=energy, energy budget, fractures, fracture statistics, visualization"
  --set "Postprocessors/fracture statistics/Profile positions=100, 200"
  --set "Postprocessors/fracture statistics/Profile half-width=50")
fracas_test(checkpoint/tpv3-restart-same-bytes ${RESTART} --work restart-tpv3 --interval 3
  --stop-set "Time/End time=5" --min-files 20 -- ${RESTART_TPV3})
# The glue tied exactly (no state of its own; the dashpot clusters rebuilt at
# set-up), on one rank.
fracas_test(checkpoint/tie-restart-same-bytes ${RESTART} --work restart-tie --interval 3
  --stop-set "Time/End time=5" --min-files 20 -- ${FRACAS} ${SCENES}/tpv3-2d-ci.prm
  --set "Mesh/Rectangle/Fault element size=200" --set "Output/Interval=0.5"
  --set "Postprocessors/List of postprocessors=energy, fault, stations, visualization"
  --set "Interfaces/Glue law=tie")
# The extrinsic insertion (its released ties rebuilt at the restart from
# the failed edges and, between ghosts, from the released-edge flags), on 2
# ranks.
fracas_test(checkpoint/extrinsic-restart-same-bytes ${RESTART} --work restart-extrinsic --interval 0.07
  --stop-set "Time/End time=0.11" --min-files 10 -- ${MPI2} ${FRACAS} ${FRAGMENTS}
  --set "Postprocessors/List of postprocessors=energy, energy budget, fractures, fracture statistics, visualization"
  --set "Postprocessors/fracture statistics/Profile positions=100, 200"
  --set "Postprocessors/fracture statistics/Profile half-width=50"
  --set "Interfaces/Glue law=tie" --set "Interfaces/cohesive/Insertion=extrinsic")
fracas_test(checkpoint/damage-restart-same-bytes ${RESTART} --work restart-damage --interval 0.07
  --stop-set "Time/End time=0.11" --min-files 10 -- ${RESTART_DAMAGE})
fracas_test(checkpoint/sigterm-restart-same-bytes ${RESTART} --work restart-sigterm --signal --after 10
  --min-files 10 -- ${RESTART_DAMAGE} --set "Output/Interval=0.02" --set "Time/End time=2")
fracas_test(checkpoint/refused-restarts ${RESTART} --work restart-refused --refusals --interval 3
  --stop-set "Time/End time=4" --changed "Interfaces/slip weakening/Dynamic friction=0.5"
  --other-mesh "Mesh/Rectangle/Fault element size=250" -- ${RESTART_TPV3})
set_tests_properties(checkpoint/tpv3-restart-same-bytes checkpoint/damage-restart-same-bytes
  checkpoint/sigterm-restart-same-bytes checkpoint/refused-restarts checkpoint/extrinsic-restart-same-bytes
  PROPERTIES PROCESSORS 2)
