# The MPI test launches `crater study run` under mpiexec with 2 ranks and compares with 1 rank.
target_compile_definitions(test_mpi PRIVATE CRATER_MPIEXEC="${MPIEXEC_EXECUTABLE}"
  CRATER_ANALYTIC_MODEL="$<TARGET_FILE:crater_analytic_model>")
add_dependencies(test_mpi crater_analytic_model)
