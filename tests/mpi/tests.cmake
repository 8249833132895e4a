# --- MPI: partitions, the same results on 1, 2 and 3 ranks; checks that fail on a NaN row ---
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
fracas_run(mpi/damage-1-rank output-damage-ranks-1 ${FRACAS} ${FRAGMENTS}
  --output output-damage-ranks-1)
fracas_run(mpi/damage-2-ranks output-damage-ranks-2 ${MPI2} ${FRACAS} ${FRAGMENTS}
  --output output-damage-ranks-2)
fracas_run(mpi/damage-3-ranks output-damage-ranks-3 ${MPI3} ${FRACAS} ${FRAGMENTS}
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
fracas_must_fail(mpi/damage-fractures-perturbed-differ mpi/damage-1-rank "identical" ${PERTURB} output-damage-ranks-1 perturbed-damage-ranks scale-column fractures.csv:slip 1.0000001
  --next ${CHECK} same-bytes output-damage-ranks-1/fractures.csv perturbed-damage-ranks/fractures.csv)

# A NaN in a middle row of the statistics fails the checks that read them
# (std::max-style reductions would keep the other rows' value).
fracas_must_fail(mpi/same-statistics-fails-on-nan-row mpi/run-1-rank "finite in both runs" ${PERTURB} output-ranks-1 perturbed-nan-row nan-row statistics.csv:kinetic_energy
  --next ${CHECK} same-statistics --columns kinetic_energy,max_speed --rtol 1e-10 output-ranks-1 perturbed-nan-row)
fracas_must_fail(mpi/column-bound-fails-on-nan-row mpi/run-1-rank "max_speed: .* rows, 1 not finite" ${PERTURB} output-ranks-1 perturbed-nan-speed nan-row
  statistics.csv:max_speed --next ${CHECK} column-bound --columns max_speed --use-max --rtol 1e12 perturbed-nan-speed)

# 1 and 2 ranks give the same receiver time series to 1e-10.
foreach(coupling penalty "interior penalty")
  string(REPLACE " " "-" tag ${coupling})
  set(args ${SMALL} --set "Interfaces/Glue law=${coupling}" --set "Boundary conditions/Right=absorbing"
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
