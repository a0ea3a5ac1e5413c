# experiments: the benchmark executable (the scenes and plot scripts need no build)
add_executable(fipsph_bench benchmark/fipsph_bench.cpp)
target_link_libraries(fipsph_bench PRIVATE fipsph_app)
target_compile_options(fipsph_bench PRIVATE ${FIPSPH_WARNINGS})
target_compile_definitions(fipsph_bench PRIVATE FIPSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Component benchmarks (not tests: they assert nothing and take minutes)
add_executable(fipsph_solver_bench benchmark/solver_bench.cpp)
target_link_libraries(fipsph_solver_bench PRIVATE fipsph_sph_ppe_fixture fipsph_solvers)
target_compile_options(fipsph_solver_bench PRIVATE ${FIPSPH_WARNINGS})
add_executable(fipsph_vtu_bench benchmark/vtu_write_bench.cpp)
target_link_libraries(fipsph_vtu_bench PRIVATE fipsph_io)
target_compile_options(fipsph_vtu_bench PRIVATE ${FIPSPH_WARNINGS})

# The PPE solvers on the SPH test matrix distributed over MPI ranks (run it with mpiexec).
add_executable(fipsph_distributed_solver_bench benchmark/distributed_solver_bench.cpp)
target_link_libraries(fipsph_distributed_solver_bench PRIVATE fipsph_sph_ppe_fixture fipsph_solvers fipsph_parallel MPI::MPI_CXX)
target_compile_options(fipsph_distributed_solver_bench PRIVATE ${FIPSPH_WARNINGS})
