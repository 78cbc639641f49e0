add_executable(meshfree_tests
  test_main.cpp
  core/weights/test_kernels.cpp
  core/nodes/test_node_set.cpp
  core/nodes/test_poisson_fill.cpp
  core/geometry/test_domain.cpp
  core/geometry/test_shapes_3d.cpp
  core/geometry/test_triangle_surface.cpp
  core/parallel/test_node_partition.cpp
  core/parallel/test_grid_block.cpp
  core/parallel/test_mpi_start_reason.cpp
  core/nodes/test_neighbour_search.cpp
  core/weights/test_gsph_exactness.cpp
  core/weights/test_rbf.cpp
  core/operators/test_stability.cpp
  core/weights/test_gsph_scattered.cpp
  core/weights/test_gsph_cubic_gradient.cpp
  core/weights/test_fourth_order_laplacian.cpp
  core/weights/test_variable_h.cpp
  core/weights/test_kernel_shape.cpp
  core/boundary/test_boundary_conditions.cpp
  core/time/test_time_integrator.cpp
  core/time/test_imex_integrator.cpp
  core/solvers/test_linear_solver.cpp
  core/solvers/test_newton_solver.cpp
  core/solvers/test_petsc_matrix.cpp
  core/time/test_steady_state_extrapolation.cpp
  core/common/test_progress_display.cpp
  core/flow/test_pressure_projection.cpp
  core/flow/test_incompressible_flow.cpp
  core/flow/test_steady_flow_system.cpp
  core/flow/test_outflow.cpp
  output/test_vtk_writer.cpp
  output/test_output_lock.cpp
  output/test_node_array_file.cpp
  problems/test_derivative_study.cpp
  problems/test_heat.cpp
  problems/test_burgers3d.cpp
  problems/test_burgers1d.cpp
  problems/test_poiseuille.cpp
  problems/test_cavity.cpp
  problems/test_corner_stokes_flow.cpp
  problems/test_natural_convection.cpp
  problems/test_reference_table.cpp
  problems/test_steady_newton.cpp
  problems/test_imex_cases.cpp
  problems/test_burgers2d.cpp
  problems/test_restart.cpp
  problems/test_shedding.cpp
  problems/test_flow_fallback.cpp
  problems/test_flow_march_stability.cpp
  adapt/test_domain_nodes.cpp
  adapt/test_dyadic_line.cpp
  adapt/test_graded_layouts.cpp
  adapt/test_node_layouts.cpp
  adapt/test_delaunay_nodes.cpp
  adapt/test_spacing_layout.cpp
  adapt/test_solution_transfer.cpp
)
find_package(LAPACK REQUIRED)  # the stability tests' eigenvalues (tests/support/laplacian_spectrum)
target_link_libraries(meshfree_tests PRIVATE meshfree_problems Catch2::Catch2
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOXML LAPACK::LAPACK)
target_include_directories(meshfree_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(meshfree_tests PRIVATE
  MESHFREE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MESHFREE_TEST_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch")
# Labels: `ctest -L quick` is the developer's loop (the Catch2 cases tagged [quick] and the
# single-invocation command-line checks, 17 s on 2 cores); the full suite is the rest.
# Threads and MPI processes wait without spinning in the tests: ctest -j2 runs two tests on two
# cores, each with two OpenMP threads or two or three MPI processes, where libgomp's spinning at
# its barriers and Open MPI's busy polling burn the time of the thread or process they wait for.
# The mpirun jobs name Open MPI's on-node messaging layer (ob1), which it picks on one machine
# after loading the interconnect layers first (a run without mpirun names it itself).
# (docs/testing.md has the measurements behind these settings.)
set(meshfree_test_environment OMP_WAIT_POLICY=PASSIVE OMPI_MCA_mpi_yield_when_idle=1
  OMPI_MCA_pml=ob1)
# The Catch2 cases run in groups, one process per group, since each process starts MPI and
# PETSc (a third of a second before the first case runs). Every case
# carries its layer's tag ([core], [problems], [adapt], [output]); a layer's [quick] cases are
# one group (label quick), its other cases one group per named area, slowest first, each
# excluding the areas before it, and one group for the rest, so that a case runs exactly once
# and ctest -j2 spreads the slow areas.
# An empty group fails (-w NoTests), and unit.every_case_has_a_layer fails on an untagged case.
function(meshfree_unit_groups layer)  # [REST] [AREAS area...]: REST adds the rest group
  cmake_parse_arguments(PARSE_ARGV 1 group "REST" "" "AREAS")
  add_test(NAME unit.${layer}.quick COMMAND meshfree_tests -w NoTests "[${layer}][quick]")
  set_tests_properties(unit.${layer}.quick PROPERTIES LABELS "unit;quick")
  set(before "")
  foreach(area ${group_AREAS})
    add_test(NAME unit.${layer}.${area}
      COMMAND meshfree_tests -w NoTests "[${layer}]~[quick][${area}]${before}")
    string(APPEND before "~[${area}]")
  endforeach()
  if(group_REST)
    add_test(NAME unit.${layer}.rest
      COMMAND meshfree_tests -w NoTests "[${layer}]~[quick]${before}")
  endif()
endfunction()
meshfree_unit_groups(core REST AREAS gsph-scattered stability partition)
meshfree_unit_groups(problems REST AREAS cavity burgers3d-adaptive burgers2d newton)
meshfree_unit_groups(adapt REST)
meshfree_unit_groups(output)
add_test(NAME unit.every_case_has_a_layer
  COMMAND bash -c "! $0 '~[core]~[problems]~[adapt]~[output]' --list-test-names-only | grep ."
    $<TARGET_FILE:meshfree_tests>)
set_tests_properties(unit.every_case_has_a_layer PROPERTIES LABELS "unit;quick")
set_tests_properties(unit.problems.cavity unit.problems.burgers3d-adaptive unit.core.stability
  unit.core.gsph-scattered PROPERTIES COST 40)

# Command-line contract: bad input exits with code 2 and a message naming the parameter.
function(meshfree_cli_test name code regex)
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:meshfree> -DCODE=${code} "-DREGEX=${regex}"
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/scratch/cli_${name} "-DARGS=${ARGN}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_exit.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS "cli;quick")
endfunction()
meshfree_cli_test(zero_n 2 "--n = 0" derivative-study --n 0)
meshfree_cli_test(negative_n 2 "--n = -5" derivative-study --n -5)
meshfree_cli_test(small_kappa 2 "--kappa = 0.5.*support radius too small" derivative-study --n 11 --methods gsph-W4 --kappa 0.5)
meshfree_cli_test(small_rbf_support 2 "support radius too small" derivative-study --n 11 --methods rbf-0.5dx)
meshfree_cli_test(unknown_kernel 2 "--methods entry gsph-W7" derivative-study --n 11 --methods gsph-W7)
meshfree_cli_test(unknown_form 2 "--gsph-form = diagonal" derivative-study --n 11 --gsph-form diagonal)
meshfree_cli_test(not_a_number 2 "--n" derivative-study --n eleven)
meshfree_cli_test(help 0 "derivative-study" --help)
meshfree_cli_test(case_help 0 "--methods.*--kappa.*--out" derivative-study --help)
meshfree_cli_test(heat_zero_n 2 "--n = 0" heat --n 0)
meshfree_cli_test(heat_unknown_kernel 2 "--kernel = W7: must be one of W3, W4, W5" heat --n 11 --kernel W7)
meshfree_cli_test(heat_unknown_method 2 "--method = fem" heat --n 11 --method fem)
meshfree_cli_test(heat_bad_scheme 2 "--scheme = rk9" heat --n 11 --scheme rk9)
meshfree_cli_test(heat_bad_times 2 "--times = 0.05,0.01: the entry 0.01 must be" heat --n 11 --times 0.05,0.01)
meshfree_cli_test(burgers_bad_nu 2 "--nu = -1" burgers3d --n 11 --nu -1)
meshfree_cli_test(burgers_euler 2 "--scheme = euler" burgers3d --n 7 --scheme euler)
meshfree_cli_test(heat_imex_needs_dt 2 "--dt = 0 with --scheme = imex-ars443.*give the step" heat --n 11 --scheme imex-ars443)
meshfree_cli_test(natconv_imex_march 2 "--scheme = imex-ars443.*temperature" natconv --solver march --n 17 --scheme imex-ars443)
meshfree_cli_test(imex_bad_petsc_option 2 "imex_ solver were rejected" burgers3d --n 7 --scheme imex-ars443 -imex_pc_type nonsense)
meshfree_cli_test(imex_bad_sparsify 2 "-imex_sparsify = -1.*to 1000" burgers3d --n 7 --scheme imex-ars343 -imex_sparsify -1)
meshfree_cli_test(adapt_interval_tiny 2 "--adapt-interval = 1e-300.*at most 1,000,000" burgers1d-adaptive --adapt-interval 1e-300)
meshfree_cli_test(heat_dt_tiny 2 "--dt = 0.000000.*more than --max-steps" heat --n 11 --dt 1e-300)
meshfree_cli_test(max_steps_zero 2 "--max-steps = 0" heat --n 11 --max-steps 0)
meshfree_cli_test(cavity_max_time_inf 2 "--max-time = inf" cavity --solver march --n 17 --max-time inf)
meshfree_cli_test(heat_error_beyond_range 3 "max error against the series solution at t = 0.01.* more than half the solution.s range" heat --n 11 --times 0.01 --kappa 5 --gsph-laplacian taylor)
meshfree_cli_test(heat_beyond_maximum_principle 3 "T at node.*outside .-1, 1. by more.*maximum principle" heat --n 11 --dt 0.02 --times 0.5)
meshfree_cli_test(burgers1d_beyond_maximum_principle 3 "field u at node.*outside .-1, 1. by more.*maximum principle" burgers1d-adaptive --n0 33 --max-levels 2 --dt 1 --adapt-interval 0.1 --times 0.1,0.2,0.5)
meshfree_cli_test(version 0 "meshfree 0.1.0" --version)
meshfree_cli_test(unknown_subcommand 2 "unknown subcommand .frobnicate.; the cases are derivative-study, heat" frobnicate)
meshfree_cli_test(times_empty_entry 2 "--times entry .. in .0.01,,0.02." heat --n 11 --times 0.01,,0.02)
meshfree_cli_test(times_hex 2 "--times entry .0x1." heat --n 11 --times 0x1)
meshfree_cli_test(burgers2d_sph 2 "--method = sph: burgers2d-adaptive" burgers2d-adaptive --method sph)
meshfree_cli_test(cavity_tiny_lid 2 "--lid-velocity = .*magnitude in" cavity --lid-velocity -1e-300)
meshfree_cli_test(out_not_writable 2 "--out = /proc/self.*cannot be written" heat --n 11 --out /proc/self)
meshfree_cli_test(poiseuille_bad_pressure 2 "--pressure = bogus" poiseuille --n 11 --pressure bogus)
meshfree_cli_test(cavity_bad_re 2 "--re = -5" cavity --re -5)
meshfree_cli_test(cavity_bad_corner 2 "--corner-singularity = maybe: must be none or subtract" cavity --corner-singularity maybe)
meshfree_cli_test(cavity_bad_wall_pressure 2 "--wall-pressure = maybe" cavity --wall-pressure maybe)
meshfree_cli_test(cavity_bad_step_limit 2 "--step-limit = fast: must be auto, local or lid" cavity --step-limit fast)
meshfree_cli_test(cavity_bad_max_iterations 2 "--max-iterations = 0" cavity --solver march --pressure iterate --max-iterations 0)
meshfree_cli_test(natconv_bad_ra 2 "--ra = 0" natconv --ra 0)
meshfree_cli_test(natconv_even_n 2 "--n = 32.*odd" natconv --n 32)
meshfree_cli_test(natconv_bad_grading 2 "--grading" natconv --grading tanh)
meshfree_cli_test(burgers1d_bad_levels 2 "--max-levels = 30" burgers1d-adaptive --max-levels 30)
meshfree_cli_test(burgers2d_bad_levels 2 "--max-levels = 9" burgers2d-adaptive --max-levels 9)
meshfree_cli_test(bad_kernel_shape 2 "--kernel-shape = round: must be axes or isotropic" heat --n 11 --kernel-shape round)
meshfree_cli_test(heat_bad_layout 2 "--layout" heat --n 11 --layout random)
meshfree_cli_test(burgers1d_bad_indicator 2 "--indicator = gradient: must be second-derivative or scaled-second-derivative" burgers1d-adaptive --indicator gradient)
meshfree_cli_test(cavity_bad_solver 2 "--solver = steady: must be newton or march" cavity --solver steady)
meshfree_cli_test(natconv_bad_newton_tol 2 "--newton-tol = -1" natconv --newton-tol -1)
meshfree_cli_test(cavity_bad_petsc_option 2 "PETSc options.*rejected" cavity --n 17 --re 100 --no-vtk -ksp_type nosuchkrylov)
meshfree_cli_test(cavity_newton_fails 3 "cavity newton 17\\^2: Newton did not reach the target 1000" cavity --n 17 --re 1000 --newton-coarsest 0 --continuation-start 1000 --newton-max-iterations 1 --max-solves 2 --no-vtk)
meshfree_cli_test(rbf_fd_bad_max_size 2 "--rbf-fd-max-size = 1" cavity --method rbf-fd --rbf-fd-max-size 1)
# A converged solve that is no cavity flow fails: the paper's MQ-RBF (2 dx support) on the graded
# 33^2 couples pressure to velocity too weakly (docs/methods.md) and Newton converges (residual
# 1e-13) to a field 3.07 times faster than the lid.
meshfree_cli_test(cavity_faster_than_lid 3 "max \\|v\\| is 3\\.0.*times the lid speed" cavity --n 33 --re 100 --grading chebyshev --method rbf --no-vtk)

# A command-line check made by a script of cli/ on the meshfree executable, in its own scratch
# folder (its arguments: the executable, the folder, then ARGN).
function(meshfree_script_test name script)
  add_test(NAME cli.${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/${script} $<TARGET_FILE:meshfree>
      ${CMAKE_CURRENT_BINARY_DIR}/scratch/${name} ${ARGN})
endfunction()

# A diverging run (dt far beyond the stability limit) stops with exit code 3 and keeps its output.
function(meshfree_diverge_test case)
  add_test(NAME cli.${case}_diverges
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:meshfree> -DCASE=${case}
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/scratch/diverge_${case} "-DARGS=${case};${ARGN}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_diverged.cmake)
  set_tests_properties(cli.${case}_diverges PROPERTIES LABELS "cli;quick")
endfunction()
meshfree_diverge_test(heat --n 11 --dt 0.05 --times 0.05,0.5,1)
meshfree_diverge_test(burgers3d --n 11 --nu 0.25 --dt 1 --times 0.05,5,10)
# GSPH-W4 at its former default kappa 1.25 is unstable beside the walls (its advection operator,
# tests/core/operators/test_stability.cpp): a real divergence.
meshfree_diverge_test(natconv --n 17 --kernel W4 --kappa 1.25 --gsph-laplacian taylor --solver march --vtk-interval 0.01)
meshfree_script_test(sigterm_stops_cleanly expect_interrupted.sh)
meshfree_script_test(sigterm_in_start_up expect_start_up_signals.sh)
meshfree_script_test(write_failure_is_a_failure expect_write_failure.sh)
# Adaptive growth bounded by the machine's memory; SIGTERM honoured inside adaptation passes,
# whose checkpoint restarts to the uninterrupted run's numbers.
meshfree_script_test(adaptive_bounds expect_adaptive_bounds.sh)
meshfree_script_test(config_file_repeats_a_run expect_config_rerun.sh)
# Under a file-size limit a serial run starts (no MPI store in files) and a write beyond it fails.
meshfree_script_test(file_size_limit expect_file_size_limit.sh)
# MPI that cannot start in a serial run: exit 1 and one line saying why.
meshfree_script_test(mpi_start_failure expect_mpi_start_failure.sh)
# Nodes for a user's geometry: quality, parts, cells inside the domain, determinism, bad input.
meshfree_script_test(nodes expect_nodes.sh)
# Steady flow on a geometry file: plane Poiseuille exact (forces, probes), bad input.
meshfree_script_test(flow expect_flow.sh)
# The flow's solve -> estimate -> refine cycles on the DFG channel: nodes, drag, the bound.
meshfree_script_test(flow_adaptive expect_flow_adaptive.sh)
# The unsteady flow: Poiseuille exact through the march, DFG 2D-2 stable, SIGTERM, bad input.
meshfree_script_test(flow_unsteady expect_flow_unsteady.sh)
# Serial runs side by side start MPI and write checkpoints without stepping on each other.
meshfree_script_test(concurrent_runs expect_concurrent_runs.sh)
# A run's private MPI session folder is gone however the run ends; no TMPDIR: one line, exit 1.
meshfree_script_test(session_folder expect_session_folder.sh)
# A failure outside the solve phase (the first frame) still records "failed" in summary.json.
meshfree_script_test(failed_summary expect_failed_summary.sh)
# Numbers are decimal, the periodic channel takes its smallest sizes, a
# broken reference table and a size beyond the machine's memory are bad input.
meshfree_cli_test(hex_integer 2 "--n: '0x10' is not a decimal integer" heat --n 0x10)
meshfree_cli_test(hex_real 2 "--dt: '0x1p-3' is not a decimal number" heat --n 11 --dt 0x1p-3)
meshfree_cli_test(bad_vtk_cells 2 "--vtk-cells = mesh: must be delaunay or vertex" heat --n 11 --times 0.01 --vtk-cells mesh)
# An option the chosen solver or method does not use is refused, not dropped; so is a
# parser error, in the same form as every bad input.
meshfree_cli_test(newton_option_with_march 2 "--newton-tol = 0.5: applies only with --solver newton" cavity --n 13 --re 100 --solver march --newton-tol 0.5)
meshfree_cli_test(iterate_option_with_direct 2 "--gamma = 0.5: applies only with --pressure iterate" poiseuille --n 9 --re 100 --pressure direct --gamma 0.5)
meshfree_cli_test(kernel_with_rbf_fd 2 "--kernel = W5: applies only with --method gsph or sph" cavity --n 13 --re 100 --method rbf-fd --kernel W5)
meshfree_cli_test(option_given_twice 2 "--n = 11, 13: given 2 times" heat --n 11 --n 13)
meshfree_cli_test(unknown_argument 2 "invalid arguments .*--bogus.*: not options of meshfree heat" heat --n 11 --bogus 3)
# Found by validation/fuzz_inputs.py: a flag given a number beyond 64 bits (CLI11's std::stoll)
# was a failed run (exit 3); it is bad input.
meshfree_cli_test(flag_huge_value 2 "invalid value in the options: the parser's conversion" heat --n 11 --times 0.001 --no-vtk=99999999999999999999)
meshfree_cli_test(no_case 2 "no case given: run meshfree <case> .options., the cases are derivative-study, heat")
meshfree_cli_test(poiseuille_smallest 0 "max .u - u_exact. / u_max = [0-9.]+e-1[0-9]" poiseuille --n 7 --re 100)
meshfree_cli_test(poiseuille_n8 0 "max .u - u_exact. / u_max" poiseuille --n 8 --re 100 --method rbf-fd)
meshfree_cli_test(cavity_memory_estimate 2 "--n = 1025: the run needs an estimated [0-9.]+ GB" cavity --n 1025)
meshfree_cli_test(burgers3d_memory_estimate 2 "--n = 201: the run needs an estimated [0-9.]+ GB" burgers3d --n 201 --method rbf-fd)
meshfree_cli_test(dt_never_taken 0 "--dt = 1 was never taken.*longest step was 0.1" burgers1d-adaptive --n0 17 --max-levels 1 --dt 1 --adapt-interval 0.1 --times 0.1,0.2 --scheme imex-ars443)
add_test(NAME cli.garbage_reference_table
  COMMAND bash -c "rm -rf $0 && mkdir -p $0 && cp ${PROJECT_SOURCE_DIR}/problems/reference/*.csv $0/ && sed -i '5s/.*/0.5,abc,0.5,0.1/' $0/ghia1982_re100.csv && $1 cavity --re 100 --n 17 --reference-dir $0 --out $0/run 2>&1 | grep -q \"ghia1982_re100.csv line 5: 'abc' is not a finite decimal number\"; r=(\${PIPESTATUS[@]}); test \${r[0]} -eq 2 -a \${r[1]} -eq 0"
    ${CMAKE_CURRENT_BINARY_DIR}/scratch/cli_badref $<TARGET_FILE:meshfree>)
# Checkpoint/restart: kill -9 at a random moment and restart gives the uninterrupted
# run's files byte for byte; SIGTERM stops with a checkpoint; a changed parameter is refused.
function(meshfree_restart_test case changed)
  add_test(NAME cli.restart_${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_restart.sh $<TARGET_FILE:meshfree>
      ${CMAKE_CURRENT_BINARY_DIR}/scratch/restart_${case} "${changed}" ${case} ${ARGN})
endfunction()
meshfree_restart_test(heat "--scheme rk4" --n 61 --method rbf-fd --times 0.02,0.05,0.1 --checkpoint-interval 0.01)
meshfree_restart_test(cavity "--safety 0.5" --re 400 --n 41 --solver march --vtk-interval 5 --checkpoint-interval 3)
meshfree_restart_test(burgers1d-adaptive "--threshold 10" --times 0.2,0.5 --checkpoint-interval 0.1)
meshfree_restart_test(flow "--hyperviscosity 0.1" --geometry ${PROJECT_SOURCE_DIR}/examples/geometry/dfg2d_re100.toml
  --force-part cylinder --reference-speed 1 --reference-length 0.1 --probes 0.15,0.2,0.25,0.2
  --t-end 0.12 --frames 4 --scheme rk3 --checkpoint-interval 0.03)
meshfree_restart_test(burgers2d-adaptive "--threshold 10" --n0 17 --max-levels 3 --times 0.2,0.4 --checkpoint-interval 0.1)
meshfree_restart_test(burgers3d-adaptive "--threshold 10" --n0 9 --max-levels 2 --times 0.05,0.1 --checkpoint-interval 0.025)
meshfree_restart_test(burgers3d "--nu 0.1" --n 21 --method rbf-fd --times 0.1,0.2 --checkpoint-interval 0.05)
meshfree_cli_test(flow_imex_checkpoint 2 "--checkpoint-interval = 0.05 with --scheme = imex-ars343: the flow.s checkpoints restart bit for bit with --scheme rk3 or rk4 only" flow --geometry ${PROJECT_SOURCE_DIR}/examples/geometry/channel_flow.toml --nu 0.1 --t-end 0.1 --checkpoint-interval 0.05)
meshfree_cli_test(restart_missing 2 "--restart = .*no checkpoint" heat --n 11 --times 0.01 --restart /nonexistent)
meshfree_cli_test(restart_newton 2 "--checkpoint-interval = 1: must be 0 with --solver newton" cavity --n 17 --checkpoint-interval 1)
meshfree_cli_test(checkpoint_interval_negative 2 "--checkpoint-interval = -1" heat --n 11 --times 0.01 --checkpoint-interval -1)
meshfree_restart_test(poiseuille "--outputs 5" --re 100 --n 21 --checkpoint-interval 0.5)
meshfree_restart_test(natconv "--safety 0.5" --ra 1e4 --n 41 --kernel W3 --solver march --vtk-interval 0.05 --checkpoint-interval 0.05)
# 511 bad inputs over every case and option (tests/cli/bad_inputs.txt), one ctest per case.
foreach(case derivative-study heat burgers3d burgers1d-adaptive burgers2d-adaptive burgers3d-adaptive poiseuille cavity natconv flow)
  add_test(NAME cli.bad_inputs_${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_bad_inputs.sh $<TARGET_FILE:meshfree>
      ${CMAKE_CURRENT_BINARY_DIR}/scratch/bad_inputs_${case} ${case})
endforeach()
add_test(NAME cli.full_disk_is_a_failure
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_full_disk.sh $<TARGET_FILE:meshfree>
    ${CMAKE_CURRENT_BINARY_DIR}/scratch/full_disk/mnt)
set_tests_properties(cli.full_disk_is_a_failure PROPERTIES SKIP_RETURN_CODE 77)
# The same with two threads on a node set above the parallel threshold (8192 rows): static
# schedules, so the restart is still bit for bit.
add_test(NAME cli.restart_heat_two_threads
  COMMAND ${CMAKE_COMMAND} -E env THREADS=2 bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_restart.sh $<TARGET_FILE:meshfree>
    ${CMAKE_CURRENT_BINARY_DIR}/scratch/restart_heat_two_threads "--scheme rk4" heat --n 81 --method rbf-fd --times 0.02,0.04
    --checkpoint-interval 0.005)
# The Newton solves of the cavity and natconv on 2 and 3 processes equal the 1-process ones.
# Every piece of every parallel VTK frame carries the arrays its .pvtu declares (VTK's reader).
meshfree_script_test(pvtu_pieces expect_pvtu_pieces.sh)
meshfree_script_test(distributed_steady expect_distributed_steady.sh)
# The steady flow on a geometry (DFG 2D-1, Poiseuille) on 2 and 3 processes equals the 1-process run.
meshfree_script_test(distributed_flow expect_distributed_flow.sh)
# Burgers3d on 2 processes (mpirun) equals the 1-process run; bad input exits 2 on both.
meshfree_script_test(distributed_burgers3d expect_distributed.sh)
# The source layers: no include goes upward, the layers below parallel/ use no PETSc or MPI.
add_test(NAME layers.no_upward_include
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_layers.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layers.no_upward_include cli.sigterm_stops_cleanly
  cli.write_failure_is_a_failure cli.file_size_limit cli.mpi_start_failure cli.nodes cli.flow cli.failed_summary cli.garbage_reference_table
  PROPERTIES LABELS "cli;quick")
# The code style (.clang-format): every source formatted, lines within 100 characters.
add_test(NAME format.clang_format
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format.clang_format PROPERTIES LABELS "quick" SKIP_RETURN_CODE 77)
# The parallel layer's own tests, started directly (one process) and by mpirun on 3 processes.
add_executable(meshfree_mpi_tests test_main.cpp core/parallel/test_ghosted_fields.cpp)
target_link_libraries(meshfree_mpi_tests PRIVATE meshfree_core Catch2::Catch2)
add_test(NAME mpi.ghosted_fields_1 COMMAND meshfree_mpi_tests)
add_test(NAME mpi.ghosted_fields_3
  COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    OMP_NUM_THREADS=1 mpirun --oversubscribe -np 3 $<TARGET_FILE:meshfree_mpi_tests>)
set_tests_properties(mpi.ghosted_fields_1 mpi.ghosted_fields_3 PROPERTIES LABELS "unit;quick" TIMEOUT 120)
# The longest tests first (ctest's order on a fresh build, before it has timings of its own), so
# that the two cores finish together. The MPI jobs' waiting processes poll, and beside a test
# that computes they crawl: the two distributed scripts start first, beside each other, and
# pvtu_pieces runs alone (docs/testing.md has the measurements).
set_tests_properties(cli.distributed_burgers3d cli.distributed_steady cli.distributed_flow PROPERTIES COST 100)
set_tests_properties(cli.pvtu_pieces PROPERTIES COST 110 RUN_SERIAL TRUE)
set_tests_properties(cli.adaptive_bounds PROPERTIES COST 30)
set_tests_properties(cli.restart_burgers3d-adaptive cli.restart_heat_two_threads cli.restart_heat
  cli.restart_poiseuille cli.restart_burgers3d cli.restart_cavity PROPERTIES COST 20)

add_subdirectory(library)
if(MESHFREE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
get_property(meshfree_script_tests DIRECTORY PROPERTY TESTS)
set_property(TEST ${meshfree_script_tests} APPEND PROPERTY ENVIRONMENT ${meshfree_test_environment})
