# --- output: VTU/PVTU/PVD, files that survive a kill, progress lines ------------------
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
  --min-files 4 --timeout 300 -- ${MPI2} ${FRACAS} ${SCENES}/tpv3-2d-ci.prm
  --set "Mesh/Rectangle/Fault element size=200" --set "Output/Interval=1e-9"
  --set "Postprocessors/List of postprocessors=energy, fault, stations, visualization" --output output-killed)
set_tests_properties(output/killed-run-files-parse PROPERTIES PROCESSORS 2 FIXTURES_SETUP output/killed-run-files-parse)
fracas_test(output/killed-damage-run-files-parse ${CHECK} killed-run-parses --dir output-killed-damage --steps 20
  --min-files 1 --timeout 300 -- ${FRACAS} ${FRAGMENTS} --set "Output/Interval=1e-9"
  --set "Postprocessors/List of postprocessors=energy, fractures, visualization" --output output-killed-damage)
fracas_test(output/sigkilled-damage-run-files-parse ${CHECK} killed-run-parses --signal KILL
  --dir output-sigkilled-damage --steps 20 --min-files 1 --timeout 300 -- ${FRACAS}
  ${FRAGMENTS} --set "Output/Interval=1e-9"
  --set "Postprocessors/List of postprocessors=energy, fractures, visualization" --output output-sigkilled-damage)
foreach(file stations/stations.csv fault/receivers.csv vtu/solution_00010.1.vtu solution.pvd)
  string(REPLACE "/" "-" tag ${file})
  fracas_must_fail(output/truncated-${tag}-fails-to-parse output/killed-run-files-parse "whole|parses" ${PERTURB} output-killed truncated-${tag} truncate ${file}
    --next ${CHECK} outputs-parse truncated-${tag})
endforeach()

# Progress lines are flushed as they are written: the first reaches a pipe
# (block-buffered, as a log file under nohup is) while the run still goes.
fracas_test(output/progress-lines-flushed ${CHECK} live-progress --timeout 60 --
  ${FRACAS} ${SMALL} --set "Time/End time=1000" --set "Output/Interval=0.5" --output output-progress)
# Stations along a line (Postprocessors/stations/Lines), with the
# acceleration F / m: 9 stations at y = -500 m in the closed pulse box; the
# recorded acceleration equals the central difference of the recorded
# velocity within 2 % of its largest value (measured 0.8 %; the leapfrog's
# O(dt^2)), and 5 % more acceleration fails. At a sampling interval of
# 0.01 s, 51 records to 0.5 s, each the first step at or after a multiple.
set(PULSE_BOX ${CMAKE_CURRENT_LIST_DIR}/../energy/pulse-box.prm)
set(STATION_LINE --set "Postprocessors/List of postprocessors=stations"
  --set "Postprocessors/stations/Lines=-1000, -500, 1000, -500, 250" --set "Time/End time=0.5")
fracas_run(output/station-line-run output-station-line ${FRACAS} ${PULSE_BOX} ${STATION_LINE}
  --set "Postprocessors/stations/Record acceleration=true" --output output-station-line)
fracas_check(output/station-line-acceleration output/station-line-run ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_LIST_DIR}/stations_check.py output-station-line --line=-1000,-500,1000,-500,250 --acceleration)
fracas_must_fail(output/station-acceleration-5-percent-high-fails output/station-line-run "central difference"
  ${PERTURB} output-station-line perturbed-station-line scale-column stations/stations.csv:ax 1.05 --next
  ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/stations_check.py perturbed-station-line
  --line=-1000,-500,1000,-500,250 --acceleration)
fracas_run(output/station-line-interval-run output-station-interval ${FRACAS} ${PULSE_BOX} ${STATION_LINE}
  --set "Postprocessors/stations/Sampling interval=0.01" --output output-station-interval)
fracas_check(output/station-line-sampling-interval output/station-line-interval-run ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_LIST_DIR}/stations_check.py output-station-interval --line=-1000,-500,1000,-500,250
  --interval 0.01 --end-time 0.5)
