# Command-line tests: run the fipsph executable on good and bad scenes and bad options, and
# check exit codes (0 ok, 1 scene/setup error, 2 usage error, 3 run broke), messages, and
# that a failing run leaves an existing output directory untouched. Label: unit.
set(FIPSPH_CLI_SCENES ${CMAKE_CURRENT_SOURCE_DIR}/scenes)

# fipsph_cli_test(<name> <exit code> <regex or ""> [MARKER | FOREIGN] [REJECT <regex>]
#                 [ENV <NAME=value>] ARGS <arg>...)
function(fipsph_cli_test name rc expect)
  cmake_parse_arguments(T "MARKER;FOREIGN" "REJECT;ENV" "ARGS" ${ARGN})
  string(REPLACE ";" "@@" joined "${T_ARGS}")
  set(defs -DFIPSPH=$<TARGET_FILE:fipsph> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cases/${name}
           -DEXPECT_RC=${rc} "-DARGS=${joined}")
  if(NOT expect STREQUAL "")
    list(APPEND defs "-DEXPECT=${expect}")
  endif()
  if(T_REJECT)
    list(APPEND defs "-DREJECT=${T_REJECT}")
  endif()
  if(T_MARKER)
    list(APPEND defs -DMARKER=ON)
  endif()
  if(T_ENV)
    list(APPEND defs "-DSET_ENV=${T_ENV}")
  endif()
  if(T_FOREIGN)
    list(APPEND defs -DFOREIGN=ON)
  endif()
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_case.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS unit)
endfunction()

set(valid ${FIPSPH_CLI_SCENES}/valid_column.yaml)
set(bad ${FIPSPH_CLI_SCENES}/bad_values.yaml)

# Help and version.
fipsph_cli_test(help 0 "Usage:.*fipsph run \\[SCENE\\].*fipsph validate SCENE" ARGS --help)
fipsph_cli_test(run_help 0 "Usage: fipsph run.*--set KEY=VALUE.*--out DIR.*--quiet" ARGS run --help)
fipsph_cli_test(validate_help 0 "Usage: fipsph validate SCENE" ARGS validate --help)
fipsph_cli_test(version 0 "^fipsph [^\n]+\\(git [^\n]+\\)" ARGS --version)

# Usage errors: exit 2 with a message and a hint.
fipsph_cli_test(no_command 2 "no command given.*Try 'fipsph --help'" ARGS)
fipsph_cli_test(unknown_command 2 "unknown command 'frobnicate'.*Try 'fipsph --help'" ARGS frobnicate)
fipsph_cli_test(bad_malloc_policy 2 "FIPSPH_MALLOC_DEFAULT='yes': allowed 0 .* or 1" ENV FIPSPH_MALLOC_DEFAULT=yes ARGS --version)
fipsph_cli_test(glibc_malloc_policy 0 "^fipsph [^\n]+\\(git" ENV FIPSPH_MALLOC_DEFAULT=1 ARGS --version)
fipsph_cli_test(unknown_option 2 "unknown option '--fast' for 'run'.*Try 'fipsph run --help'"
                ARGS run ${valid} --fast)
fipsph_cli_test(out_needs_value 2 "option --out needs a value" ARGS run ${valid} --out)
fipsph_cli_test(set_needs_value 2 "option --set needs a value" ARGS validate ${valid} --set)
fipsph_cli_test(set_without_equals 2 "--set 'time.end' is not KEY=VALUE" ARGS validate ${valid} --set time.end)
fipsph_cli_test(missing_scene_file 2 "scene file 'no_such_scene.yaml' not found.*Try 'fipsph validate --help'"
                ARGS validate no_such_scene.yaml)
fipsph_cli_test(run_missing_scene_file 2 "scene file 'no_such_scene.yaml' not found" MARKER
                ARGS run no_such_scene.yaml --out out)
fipsph_cli_test(validate_needs_scene 2 "validate needs a scene file" ARGS validate)
fipsph_cli_test(two_scenes 2 "expected at most one scene file" ARGS validate ${valid} ${bad})
fipsph_cli_test(out_only_for_run 2 "unknown option '--out' for 'validate'" ARGS validate ${valid} --out x)

# Scene errors: exit 1, every issue with file:line:col, field, value and what is allowed.
fipsph_cli_test(validate_bad_scene 1
                "bad_values.yaml:6:14: field 'fluids\\[0\\].density' = -1000: must be a finite number > 0 \\[kg/m\\^3\\].*bad_values.yaml:7:16: field 'fluids\\[0\\].viscosity' = -1.0e-3.*bad_values.yaml:9:1: field 'tiem': unknown key 'tiem' \\(did you mean 'time'\\?\\).*3 errors in scene"
                ARGS validate ${bad})
fipsph_cli_test(validate_set_unknown_key 1
                "--set fluids.0.densty=1: unknown key 'densty' \\(did you mean 'density'\\?\\)"
                ARGS validate ${valid} --set fluids.0.densty=1)
fipsph_cli_test(validate_set_bad_value 1 "--set time.courant=0.7: must be a finite number in \\(0, 0.5\\]"
                ARGS validate ${valid} --set=time.courant=0.7)
fipsph_cli_test(validate_unknown_model 1 "no_such_model" ARGS validate ${FIPSPH_CLI_SCENES}/unknown_model.yaml)

# Bounded: an alias bomb given through --set is refused as in a scene file (before it expands);
# an index too long to be a number is out of range, not a key.
fipsph_cli_test(set_alias_bomb_refused 1 "with the --set values the scene expands to more than 100000 YAML nodes"
                ARGS validate ${valid} --set "interface.options={a: &a [1,1,1,1,1,1,1,1,1,1], b: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a,*a], c: &c [*b,*b,*b,*b,*b,*b,*b,*b,*b,*b], d: &d [*c,*c,*c,*c,*c,*c,*c,*c,*c,*c], e: &e [*d,*d,*d,*d,*d,*d,*d,*d,*d,*d], f: &f [*e,*e,*e,*e,*e,*e,*e,*e,*e,*e], g: [*f,*f,*f,*f,*f,*f,*f,*f,*f,*f]}")
set_tests_properties(cli.set_alias_bomb_refused PROPERTIES TIMEOUT 10)
fipsph_cli_test(duplicate_wall_refused 1 "walls\\[0\\] and walls\\[1\\] overlap: they put particles 0 d apart"
                ARGS validate ${FIPSPH_CLI_SCENES}/duplicate_wall.yaml)
fipsph_cli_test(set_huge_index_out_of_range 1 "index 99999999999999999999 is out of range: 'fluids' has 1 entry"
                ARGS validate ${valid} --set fluids.99999999999999999999.density=1)

# A valid scene: the resolved scene (re-parseable YAML) and what a run would build.
fipsph_cli_test(validate_valid 0 "name: \"cli_column\".*resolution: 0.01.*time:.*end: 0.02.*# What a run would build:"
                ARGS validate ${valid} --set time.end=0.02)

# A failing run never touches an existing output directory.
fipsph_cli_test(run_bad_scene_keeps_out 1 "bad_values.yaml:6:14: field 'fluids\\[0\\].density'" MARKER
                ARGS run ${bad} --out out --quiet)
fipsph_cli_test(run_bad_set_keeps_out 1 "--set time.courant=0.9" MARKER
                ARGS run ${valid} --set time.courant=0.9 --out out --quiet)
fipsph_cli_test(run_setup_error_keeps_out 1 "no_such_model" MARKER
                ARGS run ${FIPSPH_CLI_SCENES}/unknown_model.yaml --out out --quiet)

# growth: usage errors and a measurement on the valid column (single phase, open: stable).
fipsph_cli_test(growth_needs_scene 2 "growth needs a scene file" ARGS growth)
fipsph_cli_test(growth_bad_iterations 2 "--iterations '0': must be an integer in \\[1, 100000\\]"
                ARGS growth ${valid} --iterations 0)
fipsph_cli_test(growth_bad_amplitude 2 "--amplitude '2': must be a number in \\(0, 1\\]"
                ARGS growth ${valid} --amplitude 2)
fipsph_cli_test(growth_bad_scene 1 "3 errors in scene" ARGS growth ${bad})
fipsph_cli_test(growth_single_phase_stable 0 "factor per step 0\\.9[0-9]+ .*the rest state is stable"
                ARGS growth ${valid} --iterations 20 --out growth)
fipsph_cli_test(growth_rest_positions 0 "at rest \\(velocities only, rest positions\\).*the rest state is stable"
                ARGS growth ${valid} --iterations 20 --rest-positions --out growth)

# Output folders (docs/output.md, "run folders"): a run never replaces a folder it did not make.
fipsph_cli_test(run_out_foreign_refused 1 "'[^']*/out' is not empty and is not a fipsph run folder.*--force" FOREIGN
                ARGS run ${valid} --set time.end=0.002 --out out --quiet)
fipsph_cli_test(run_out_current_folder_refused 1 "--out '\\.': '[^']*', the current folder, is never used as an output folder"
                ARGS run ${valid} --set time.end=0.002 --out . --quiet)
fipsph_cli_test(ablate_model_twice 2 "--models 'fip,plain_multiphase,fip': fip is named twice"
                ARGS ablate ${valid} --models fip,plain_multiphase,fip)

# A frame interval below time.dt_min is refused; one just above it writes one frame per step
# at most (the schedule is integer-indexed: it never loops).
fipsph_cli_test(output_every_below_dt_min 1 "--set output.every=1e-300: must be 0 \\(first and last frame only\\) or >= time.dt_min"
                ARGS validate ${valid} --set output.every=1e-300)
fipsph_cli_test(output_every_tiny_one_frame_per_step 0 "completed: ([0-9]+) steps"
                ARGS run ${valid} --set output.every=1e-9 --set time.end=0.05 --out frames_run --quiet)
set_tests_properties(cli.output_every_tiny_one_frame_per_step PROPERTIES TIMEOUT 60)

# Interrupted runs: SIGINT/SIGTERM/SIGHUP stop the run after a step with status interrupted.
foreach(sig_rc INT:130 TERM:143 HUP:129)
  string(REPLACE ":" ";" pair ${sig_rc})
  list(GET pair 0 sig)
  list(GET pair 1 rc)
  add_test(NAME cli.interrupt_${sig}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_case.sh $<TARGET_FILE:fipsph>
                   ${CMAKE_CURRENT_BINARY_DIR}/cases/interrupt_${sig} ${sig} ${rc})
  set_tests_properties(cli.interrupt_${sig} PROPERTIES LABELS unit TIMEOUT 60)
endforeach()

add_test(NAME cli.signal_outside_loop
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/signal_outside_loop.sh $<TARGET_FILE:fipsph>
                 ${CMAKE_SOURCE_DIR}/experiments/dam_break/scene.yaml ${CMAKE_CURRENT_BINARY_DIR}/cases/signal_outside_loop)
set_tests_properties(cli.signal_outside_loop PROPERTIES LABELS unit TIMEOUT 60)

# On several MPI ranks only `run`, `ablate` and `resume` run (decomposed; tests/CMakeLists.txt runs them
# under mpiexec); the others refuse (each rank would do the whole one-process work); a stop at
# time.max_steps is recorded as stopped, not completed.
add_test(NAME cli.mpi_ranks_refused
         COMMAND ${CMAKE_COMMAND} -E env OMPI_COMM_WORLD_SIZE=2 $<TARGET_FILE:fipsph> validate ${valid})
set_tests_properties(cli.mpi_ranks_refused PROPERTIES LABELS unit
                     PASS_REGULAR_EXPRESSION "fipsph validate: started on 2 MPI ranks: only 'run', 'ablate' and 'resume' run on several ranks")
fipsph_cli_test(max_steps_is_stopped 0 "stopped at time.max_steps: 2 steps"
                ARGS run ${valid} --set time.end=1 --set time.max_steps=2 --out stopped --quiet)

# Checkpoints and resume (docs/output.md): a run continued from its checkpoint is
# bit-identical to the run that did not stop (diagnostics, frames, series), whether it was
# extended to a later time.end, interrupted by SIGINT or killed with SIGKILL (resumed from
# its staging folder); for one treatment and solver set-up each: single phase with a kept
# MueLu hierarchy and reordering (dam break), FIP with its extra unknowns (drop), a closed
# domain with its gauge and second solve (Rayleigh-Taylor), and bubbles with FIP.
set(resume_cases
    "extend_dam_break@extend@${CMAKE_SOURCE_DIR}/experiments/dam_break/scene.yaml@0.1@0.2"
    "extend_drop_fip@extend@${CMAKE_SOURCE_DIR}/experiments/oscillating_drop/scene.yaml@0.05@0.1"
    "interrupt_rayleigh_taylor_closed@interrupt@${CMAKE_SOURCE_DIR}/experiments/rayleigh_taylor/closed.yaml@0.5@1.0@--set@resolution=0.04"
    "kill_rising_bubbles@kill@${CMAKE_SOURCE_DIR}/experiments/rising_bubbles/ci.yaml@0.1@0.2"
    "extend_dam_break_ilut_rp@extend@${CMAKE_SOURCE_DIR}/experiments/dam_break/scene.yaml@0.05@0.1@--set@solver.preconditioner=ilut@--set@time.max_displacement=0.05")
foreach(c ${resume_cases})
  string(REPLACE "@" ";" parts "${c}")
  list(GET parts 0 name)
  list(REMOVE_AT parts 0)
  add_test(NAME cli.resume_${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/resume_case.sh $<TARGET_FILE:fipsph>
                   ${CMAKE_SOURCE_DIR}/tests/tools/same_diagnostics.py ${CMAKE_CURRENT_BINARY_DIR}/cases/resume_${name}
                   ${parts})
  set_tests_properties(cli.resume_${name} PROPERTIES LABELS unit TIMEOUT 240)
endforeach()
add_test(NAME cli.resume_refusals
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/resume_refusals.sh $<TARGET_FILE:fipsph> ${valid}
                 ${CMAKE_CURRENT_BINARY_DIR}/cases/resume_refusals)
set_tests_properties(cli.resume_refusals PROPERTIES LABELS unit TIMEOUT 120)
add_test(NAME cli.output_folder_cases
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/output_folder_cases.sh $<TARGET_FILE:fipsph> ${valid}
                 ${CMAKE_CURRENT_BINARY_DIR}/cases/output_folder_cases)
set_tests_properties(cli.output_folder_cases PROPERTIES LABELS unit TIMEOUT 180)
add_test(NAME cli.ablate_resume
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/ablate_resume_case.sh $<TARGET_FILE:fipsph>
                 ${CMAKE_SOURCE_DIR}/tests/tools/same_diagnostics.py
                 ${CMAKE_SOURCE_DIR}/experiments/hydrostatic_column/scene.yaml ${CMAKE_CURRENT_BINARY_DIR}/cases/ablate_resume)
set_tests_properties(cli.ablate_resume PROPERTIES LABELS unit TIMEOUT 240)
# The output folder's state machine under random sequences of run, interrupt, kill, resume,
# second writers and the user's files (seeded: a failure prints its sequence).
add_test(NAME cli.output_folder_fuzz
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/output_folder_fuzz.py $<TARGET_FILE:fipsph> ${valid}
                 ${CMAKE_CURRENT_BINARY_DIR}/cases/output_folder_fuzz --seed 1 --ops 40)
set_tests_properties(cli.output_folder_fuzz PROPERTIES LABELS unit TIMEOUT 300)
fipsph_cli_test(resume_help 0 "Usage: fipsph resume DIR.*bit-identical" ARGS resume --help)
fipsph_cli_test(resume_needs_folder 2 "resume needs one run folder" ARGS resume)
fipsph_cli_test(resume_no_out 2 "unknown option '--out' for 'resume'" ARGS resume somewhere --out x)
